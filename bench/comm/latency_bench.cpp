// One-way latency of a coopsim_features message through comm's Writer/Reader (ping-pong
// between two processes on loopback, one-way = round trip / 2) against Cyclone's own
// `ddsperf ping/pong` at the same payload size and the same Cyclone config, in one run.
//
//   bench_comm_latency [--bytes N] [--seconds S] [--domain D] [--no-security]
// With openssl present it also runs the ping/pong secured (DDS Security with a PKI made
// by pki_init in a temporary folder: identities ping and pong, their writers in their
// own partitions, every submessage encrypted) and prints secured / plain side by side.
// The wrapper's extra cost over ddsperf is the plain-struct copy in and out (ddsperf
// echoes the loaned sample as is) and our readers also receiving their own samples.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "coopsim/comm/cell_mask.hpp"
#include "coopsim/comm/endpoint.hpp"
#include "coopsim/comm/pki.hpp"
#include "coopsim/comm/validation.hpp"

extern char** environ;
using namespace coopsim::comm;
using namespace std::chrono_literals;

namespace {

// Keeps the benchmark apart from anything else on the machine using the same domain ids.
constexpr const char* kBenchTag = "coopsim-comm-bench";

struct Stats {
  double mean_us = 0, median_us = 0, p90_us = 0, p99_us = 0;
  size_t count = 0;
};

Stats summarize(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean_us = sum / v.size();
  s.median_us = v[v.size() / 2];
  s.p90_us = v[std::min(v.size() - 1, v.size() * 9 / 10)];
  s.p99_us = v[std::min(v.size() - 1, v.size() * 99 / 100)];
  s.count = v.size();
  return s;
}

// A feature message whose wire size is close to `bytes`: 16 fp16 channels, 32 B a cell
// plus the 8 KB cell mask of the 256 x 256 grid.
FeatureMsg message_of(size_t bytes, const std::string& sender) {
  FeatureMsg m;
  m.sender = sender;
  m.rows = m.cols = 256;
  m.cell_m = 0.4;
  m.channels = 16;
  m.sampling_ratio = 0.81f;
  m.scales.assign(16, 1.0f);
  m.cell_mask.assign(cell_mask_bytes(256 * 256), 0);
  const size_t fixed = wire_bytes(m);
  const size_t cells = std::min<size_t>(bytes > fixed ? (bytes - fixed) / 32 : 0, 256 * 256);
  std::vector<uint32_t> idx;
  for (size_t k = 0; k < cells; ++k) idx.push_back(uint32_t(k));
  m.cell_mask = encode_cell_mask(idx, 256 * 256);
  m.values.assign(cells * 32, 0x3C);
  return m;
}

pid_t spawn(const std::vector<std::string>& args, bool quiet) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (quiet) posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) {
    std::fprintf(stderr, "cannot start %s: %s\n", argv[0], std::strerror(rc));
    std::exit(1);
  }
  return pid;
}

int run_pong(uint32_t domain, int seconds, bool ignore_own, const std::string& pki) {
  ParticipantConfig cfg;
  cfg.domain_id = domain;
  cfg.domain_tag = kBenchTag;
  cfg.ignore_own_samples = ignore_own;
  if (!pki.empty()) cfg.security = {pki, "pong"};
  Participant p(cfg);
  Reader<FeatureMsg> reader(p);
  Writer<FeatureMsg> writer(p, "pong");
  const auto deadline = Clock::now() + std::chrono::seconds(seconds);
  std::vector<FeatureMsg> got;
  while (Clock::now() < deadline) {
    reader.wait(100ms);
    got.clear();
    reader.take_all(got);
    for (auto& m : got) {
      if (m.sender != "ping") continue;
      if (m.step < 0) return 0;
      m.sender = "pong";
      writer.write(m);
    }
  }
  return 1;
}

Stats run_ping(uint32_t domain, size_t bytes, double seconds, const std::string& self,
               bool ignore_own, const std::string& pki = "") {
  std::vector<std::string> pong_args{self, "--pong", std::to_string(domain),
                                     std::to_string(int(seconds) + 20), ignore_own ? "1" : "0"};
  if (!pki.empty()) pong_args.push_back(pki);
  const pid_t pong = spawn(pong_args, false);
  ParticipantConfig cfg;
  cfg.domain_id = domain;
  cfg.domain_tag = kBenchTag;
  cfg.ignore_own_samples = ignore_own;
  if (!pki.empty()) cfg.security = {pki, "ping"};
  // Without ignore_own_samples our own reader and writer match as well.
  const uint32_t matches = ignore_own ? 1 : 2;
  Participant p(cfg);
  Reader<FeatureMsg> reader(p);
  Writer<FeatureMsg> writer(p, "ping");
  if (!writer.wait_for_readers(matches, 10s) || !reader.wait_for_writers(matches, 10s)) {
    std::fprintf(stderr, "pong process did not match\n");
    std::exit(1);
  }
  FeatureMsg msg = message_of(bytes, "ping");
  std::vector<double> one_way_us;
  std::vector<FeatureMsg> got;
  const auto end = Clock::now() + std::chrono::duration<double>(seconds);
  for (int64_t i = 0; Clock::now() < end; ++i) {
    msg.step = i;
    const auto t0 = Clock::now();
    writer.write(msg);
    bool back = false;
    while (!back) {
      if (!reader.wait(2000ms)) {
        std::fprintf(stderr, "pong timed out at round trip %lld\n", (long long)i);
        std::exit(1);
      }
      got.clear();
      reader.take_all(got);
      for (const auto& g : got) back = back || (g.sender == "pong" && g.step == i);
    }
    const double rtt_us = std::chrono::duration<double, std::micro>(Clock::now() - t0).count();
    if (i >= 50) one_way_us.push_back(rtt_us / 2);  // skip the warm-up
  }
  msg.step = -1;  // tells the pong process to stop
  msg.cell_mask.assign(cell_mask_bytes(256 * 256), 0);
  msg.values.clear();
  writer.write(msg);
  int status = 0;
  waitpid(pong, &status, 0);
  return summarize(one_way_us);
}

// Runs ddsperf ping + pong and averages its per-second lines (skipping the first,
// which includes discovery). ddsperf also reports round trip / 2.
Stats run_ddsperf(uint32_t domain, size_t bytes, double seconds) {
  ParticipantConfig cfg;  // the wrapper's config, tag included, for ddsperf too
  cfg.domain_tag = kBenchTag;
  setenv("CYCLONEDDS_URI", cyclone_config_xml(cfg).c_str(), 1);
  const std::string dom = std::to_string(domain), dur = std::to_string(int(seconds) + 1);
  const pid_t pong = spawn(
      {"ddsperf", "-i", dom, "-D", std::to_string(int(seconds) + 3), "pong", "waitset"}, true);
  const std::string cmd =
      "ddsperf -i " + dom + " -D " + dur + " ping size " + std::to_string(bytes) + " waitset";
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) {
    std::fprintf(stderr, "cannot run ddsperf\n");
    std::exit(1);
  }
  char line[1024];
  std::vector<Stats> secs;
  while (std::fgets(line, sizeof line, f)) {
    const char* at = std::strstr(line, " mean ");
    if (!at || !std::strstr(line, " cnt ")) continue;
    Stats s;
    double min_us = 0;
    unsigned long cnt = 0;
    if (std::sscanf(at, " mean %lfus min %lfus 50%% %lfus 90%% %lfus 99%% %lfus max %*fus cnt %lu",
                    &s.mean_us, &min_us, &s.median_us, &s.p90_us, &s.p99_us, &cnt) == 6) {
      s.count = cnt;
      secs.push_back(s);
    }
  }
  pclose(f);
  kill(pong, SIGTERM);
  int status = 0;
  waitpid(pong, &status, 0);
  unsetenv("CYCLONEDDS_URI");
  if (secs.size() > 1) secs.erase(secs.begin());
  Stats total;
  for (const auto& s : secs) {
    total.mean_us += s.mean_us * s.count;
    total.median_us += s.median_us / secs.size();
    total.p90_us += s.p90_us / secs.size();
    total.p99_us += s.p99_us / secs.size();
    total.count += s.count;
  }
  if (total.count) total.mean_us /= total.count;
  return total;
}

void print(const char* name, const Stats& s) {
  std::printf("  %-26s mean %8.1f us  median %8.1f us  p90 %8.1f us  p99 %8.1f us  (%zu)\n", name,
              s.mean_us, s.median_us, s.p90_us, s.p99_us, s.count);
}

}  // namespace

int main(int argc, char** argv) {
  if ((argc == 5 || argc == 6) && std::string(argv[1]) == "--pong") {
    return run_pong(uint32_t(std::atoi(argv[2])), std::atoi(argv[3]), argv[4][0] == '1',
                    argc == 6 ? argv[5] : "");
  }
  bool secured = std::system("command -v openssl >/dev/null 2>&1") == 0;
  size_t bytes = 106172;
  double seconds = 3;
  uint32_t domain = 150;
  for (int i = 1; i < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--no-security") {
      secured = false;
      --i;
    } else if (i + 1 >= argc) {
      std::fprintf(stderr, "bench_comm_latency: %s needs a value\n", a.c_str());
      return 2;
    } else if (a == "--bytes")
      bytes = std::strtoull(argv[i + 1], nullptr, 10);
    else if (a == "--seconds")
      seconds = std::atof(argv[i + 1]);
    else if (a == "--domain")
      domain = uint32_t(std::atoi(argv[i + 1]));
    else {
      std::fprintf(stderr,
                   "usage: bench_comm_latency [--bytes N] [--seconds S] [--domain D] "
                   "[--no-security]\n");
      return 2;
    }
  }
  const FeatureMsg probe = message_of(bytes, "ping");
  const size_t wire = wire_bytes(probe);
  std::printf(
      "one-way latency, coopsim_features of %zu wire bytes (%zu cells x 16 ch fp16), "
      "loopback, 2 processes, %.0f s each\n",
      wire,
      probe.values.size() /
          std::max<size_t>(1, probe.channels * bytes_per_value(probe.quantization)),
      seconds);
  const Stats shared = run_ping(domain, bytes, seconds, "/proc/self/exe", false);
  const Stats own = run_ping(domain + 1, bytes, seconds, "/proc/self/exe", true);
  const Stats ref = run_ddsperf(domain + 2, wire, seconds);
  print("comm, own samples heard", shared);
  print("comm, ignore_own_samples", own);
  print("ddsperf ping/pong (KS)", ref);
  if (ref.mean_us > 0 && ref.median_us > 0) {
    // ddsperf ignores its own participant's samples: the like-for-like row is the second.
    std::printf("  ratio comm(ignore_own_samples)/ddsperf: mean %.2f  median %.2f  p90 %.2f\n",
                own.mean_us / ref.mean_us, own.median_us / ref.median_us, own.p90_us / ref.p90_us);
    std::printf("  ratio comm(own samples heard)/ddsperf:  mean %.2f  median %.2f  p90 %.2f\n",
                shared.mean_us / ref.mean_us, shared.median_us / ref.median_us,
                shared.p90_us / ref.p90_us);
  }
  if (secured) {
    // Cross-process delivery is where security costs: submessage encryption, the
    // decryption and the MAC check (one process's participants match without it).
    char tmpl[] = "/tmp/coopsim-bench-pki-XXXXXX";
    if (!mkdtemp(tmpl)) {
      std::fprintf(stderr, "cannot make a temporary folder\n");
      return 1;
    }
    const std::string pki = std::string(tmpl) + "/pki";
    pki_init(PkiConfig{pki, {"ping", "pong"}});
    const Stats sec = run_ping(domain + 3, bytes, seconds, "/proc/self/exe", true, pki);
    print("comm, secured (ignore_own)", sec);
    if (own.mean_us > 0 && own.median_us > 0)
      std::printf("  ratio secured/plain (ignore_own_samples): mean %.2f  median %.2f  p90 %.2f\n",
                  sec.mean_us / own.mean_us, sec.median_us / own.median_us,
                  sec.p90_us / own.p90_us);
    std::system(("rm -rf " + std::string(tmpl)).c_str());
  }
  return 0;
}
