// Does Debian's Cyclone DDS shared memory (iceoryx) lower the cost of ~450 KB messages
// between two processes on one host? A writer process sends `--count` 450 KB (then 32 KB) samples
// of a fixed-size type (shm_blob.idl) at `--hz` to a reader process, once over UDP
// loopback and once with <SharedMemory> on (loaned samples, iox-roudi running: started
// here unless one runs already). Prints, per mode, the CPU time per message of each
// side (getrusage, whole process) and the latency from the writer's source timestamp to
// the reader's take, p50 / p99, and whether Cyclone used shared memory for the writer.
//
//   bench_comm_shm [--count N] [--hz R] [--domain D]
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <dds/dds.h>
#include <dds/ddsc/dds_loan_api.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "shm_blob.h"

namespace {

double cpu_s() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return ru.ru_utime.tv_sec + ru.ru_stime.tv_sec +
         (ru.ru_utime.tv_usec + ru.ru_stime.tv_usec) * 1e-6;
}

std::string config(bool shm) {
  std::string x =
      "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\" "
      "multicast=\"true\"/></Interfaces><MaxMessageSize>65500B</MaxMessageSize>"
      "<FragmentSize>65000B</FragmentSize></General><Discovery><Tag>coopsim-shm-bench</Tag>"
      "</Discovery><Internal><SocketReceiveBufferSize min=\"default\" max=\"8MB\"/>"
      "<SocketSendBufferSize min=\"default\" max=\"8MB\"/></Internal>";
  if (shm) x += "<SharedMemory><Enable>true</Enable><LogLevel>warn</LogLevel></SharedMemory>";
  return x + "</Domain></CycloneDDS>";
}

struct Side {
  dds_entity_t participant = 0, topic = 0;
  Side(uint32_t domain, bool shm, const dds_topic_descriptor_t* desc) {
    const std::string xml = config(shm);
    if (dds_create_domain(domain, xml.c_str()) < 0) std::exit(3);
    participant = dds_create_participant(domain, nullptr, nullptr);
    topic = dds_create_topic(participant, desc, "coopsim_bench_blob", nullptr, nullptr);
    if (participant < 0 || topic < 0) std::exit(3);
  }
  dds_qos_t* qos() const {  // what the shared-memory path accepts
    dds_qos_t* q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 16);
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
    return q;
  }
};

// The reader process: takes `count` samples, writes "cpu_s p50_us p99_us got" to fd.
template <class Blob>
int reader_main(uint32_t domain, bool shm, int count, int fd, const dds_topic_descriptor_t* desc) {
  Side s(domain, shm, desc);
  dds_qos_t* q = s.qos();
  const dds_entity_t r = dds_create_reader(s.participant, s.topic, q, nullptr);
  dds_delete_qos(q);
  const dds_entity_t ws = dds_create_waitset(s.participant);
  const dds_entity_t rc = dds_create_readcondition(r, DDS_ANY_STATE);
  dds_waitset_attach(ws, rc, 0);
  std::vector<double> lat_us;
  double cpu0 = -1;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (static_cast<int>(lat_us.size()) < count && std::chrono::steady_clock::now() < deadline) {
    dds_waitset_wait(ws, nullptr, 0, DDS_MSECS(500));
    void* samples[8] = {nullptr};
    dds_sample_info_t infos[8];
    const int n = dds_take(r, samples, infos, 8, 8);
    const dds_time_t now = dds_time();
    for (int i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* b = static_cast<const Blob*>(samples[i]);
      volatile unsigned sum = b->data[0] + b->data[sizeof b->data - 1];  // touch it
      (void)sum;
      if (cpu0 < 0) cpu0 = cpu_s();  // from the first sample: discovery stays out
      lat_us.push_back((now - infos[i].source_timestamp) / 1e3);
    }
    if (n > 0) dds_return_loan(r, samples, n);
  }
  const double cpu = cpu_s() - cpu0;
  std::sort(lat_us.begin(), lat_us.end());
  const auto pct = [&](double p) {
    return lat_us.empty() ? 0.0 : lat_us[static_cast<size_t>(p * (lat_us.size() - 1))];
  };
  char line[160];
  const int len = std::snprintf(line, sizeof line, "%f %f %f %zu %d\n", cpu, pct(0.5), pct(0.99),
                                lat_us.size(), dds_is_shared_memory_available(r) ? 1 : 0);
  if (write(fd, line, static_cast<size_t>(len)) != len) return 4;
  dds_delete(s.participant);
  return 0;
}

struct Result {
  double writer_cpu_ms = 0, reader_cpu_ms = 0, p50_us = 0, p99_us = 0;
  size_t got = 0;
  bool writer_shm = false, reader_shm = false;
};

// The writer process: sends `count` samples at `hz`, writes "cpu_ms_per_msg shm" to fd.
template <class Blob>
int writer_main(uint32_t domain, bool shm, int count, double hz, int fd,
                const dds_topic_descriptor_t* desc) {
  Side s(domain, shm, desc);
  dds_qos_t* q = s.qos();
  const dds_entity_t w = dds_create_writer(s.participant, s.topic, q, nullptr);
  dds_delete_qos(q);
  for (int i = 0; i < 200; ++i) {  // wait for the reader to match
    dds_publication_matched_status_t st{};
    dds_get_publication_matched_status(w, &st);
    if (st.current_count > 0) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const bool use_shm = dds_is_shared_memory_available(w);
  auto* local = new Blob();
  const double cpu0 = cpu_s();
  const auto period = std::chrono::duration<double>(1.0 / hz);
  auto next = std::chrono::steady_clock::now();
  for (int i = 0; i < count; ++i) {
    Blob* b = local;
    void* loaned = nullptr;
    if (use_shm && dds_loan_sample(w, &loaned) == DDS_RETCODE_OK) b = static_cast<Blob*>(loaned);
    b->seq = i;
    std::memset(b->data, i & 0xff, sizeof b->data);  // the producer fills it either way
    dds_write(w, b);
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  char line[96];
  const int len =
      std::snprintf(line, sizeof line, "%f %d\n", (cpu_s() - cpu0) * 1e3 / count, use_shm ? 1 : 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let the last samples land
  delete local;
  dds_delete(s.participant);
  return write(fd, line, static_cast<size_t>(len)) == len ? 0 : 4;
}

// Both sides in child processes: the parent never starts DDS (or iceoryx's per-process
// runtime, which a forked child must not inherit).
template <class Blob>
Result run_mode(uint32_t domain, bool shm, int count, double hz,
                const dds_topic_descriptor_t* desc) {
  int rp[2], wp[2];
  if (pipe(rp) != 0 || pipe(wp) != 0) std::exit(5);
  const pid_t reader = fork();
  if (reader == 0) _exit(reader_main<Blob>(domain, shm, count, rp[1], desc));
  const pid_t writer = fork();
  if (writer == 0) _exit(writer_main<Blob>(domain, shm, count, hz, wp[1], desc));
  close(rp[1]);
  close(wp[1]);
  char rl[160] = {0}, wl[96] = {0};
  const ssize_t rn = read(rp[0], rl, sizeof rl - 1);
  const ssize_t wn = read(wp[0], wl, sizeof wl - 1);
  waitpid(reader, nullptr, 0);
  waitpid(writer, nullptr, 0);
  close(rp[0]);
  close(wp[0]);
  Result r;
  double rcpu = 0;
  int rshm = 0, wshm = 0;
  if (rn > 0) std::sscanf(rl, "%lf %lf %lf %zu %d", &rcpu, &r.p50_us, &r.p99_us, &r.got, &rshm);
  if (wn > 0) std::sscanf(wl, "%lf %d", &r.writer_cpu_ms, &wshm);
  r.reader_cpu_ms = r.got ? rcpu * 1e3 / static_cast<double>(r.got) : 0;
  r.reader_shm = rshm != 0;
  r.writer_shm = wshm != 0;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int count = 300;
  double hz = 50;
  uint32_t domain = 153;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--count")
      count = std::atoi(argv[i + 1]);
    else if (a == "--hz")
      hz = std::atof(argv[i + 1]);
    else if (a == "--domain")
      domain = static_cast<uint32_t>(std::atoi(argv[i + 1]));
    else {
      std::fprintf(stderr, "usage: bench_comm_shm [--count N] [--hz R] [--domain D]\n");
      return 2;
    }
  }
  pid_t roudi = -1;
  if (std::system("pgrep -x iox-roudi >/dev/null") != 0) {
    roudi = fork();
    if (roudi == 0) {
      execlp("iox-roudi", "iox-roudi", "-l", "warning", static_cast<char*>(nullptr));
      _exit(127);
    }
    std::this_thread::sleep_for(std::chrono::seconds(2));
  }
  std::printf("%d samples at %.0f Hz, writer -> reader process on one host\n", count, hz);
  std::printf(
      "| sample | mode | SHM used (writer/reader) | writer CPU ms/msg | reader CPU ms/msg | "
      "latency p50 us | p99 us | received |\n|---|---|---|---|---|---|---|---|\n");
  uint32_t d = domain;
  for (bool large : {true, false})
    for (bool shm : {false, true}) {
      const Result r =
          large ? run_mode<coopsim_bench_Blob450>(d++, shm, count, hz, &coopsim_bench_Blob450_desc)
                : run_mode<coopsim_bench_Blob32>(d++, shm, count, hz, &coopsim_bench_Blob32_desc);
      std::printf("| %zu B | %s | %s/%s | %.3f | %.3f | %.0f | %.0f | %zu of %d |\n",
                  large ? sizeof(coopsim_bench_Blob450) : sizeof(coopsim_bench_Blob32),
                  shm ? "SharedMemory on" : "UDP loopback", r.writer_shm ? "yes" : "no",
                  r.reader_shm ? "yes" : "no", r.writer_cpu_ms, r.reader_cpu_ms, r.p50_us, r.p99_us,
                  r.got, count);
      std::fflush(stdout);
    }
  if (roudi > 0) {
    kill(roudi, SIGTERM);
    waitpid(roudi, nullptr, 0);
  }
  return 0;
}
