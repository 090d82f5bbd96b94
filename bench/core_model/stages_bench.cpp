// ms per agent per frame for each CORE stage with the default (lite) config, at 1 and
// 2 threads side by side, plus BEV voxelization of a 130k-point cloud.
//   bench_core_model [frames=20] [partners=2] [method=core] [weights dir]
// method "all": every method that sends features (and none) side by side at 1 thread
// in one run, so the columns compare on the same machine state; with a weights dir each
// loads <dir>/<method>.pt (Where2comm's bytes depend on its trained confidences).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "coopsim/agent/agent_wire.hpp"
#include "coopsim/comm/validation.hpp"
#include "coopsim/core_model/model.hpp"

using namespace coopsim;
using namespace coopsim::core_model;

namespace {

// 130k points like one 64 x 2048 sweep: a ground ring plus 20 car-sized clusters.
PointCloud lidar_like_cloud(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PointCloud pc;
  pc.reserve(131072);
  for (int i = 0; i < 100000; ++i) {
    const double r = 3.0 + 60.0 * u(rng) * u(rng), a = 2 * kPi * u(rng);
    pc.push_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)), -1.9f,
                 0.5f, SemanticLabel::kRoad, kNoInstance, 0);
  }
  for (int i = 0; i < 31072; ++i) {
    const int k = i % 20;
    const double cx = -40 + 4.0 * k, cy = (k % 2 ? 6 : -6);
    pc.push_back(static_cast<float>(cx + 3.9 * (u(rng) - 0.5)),
                 static_cast<float>(cy + 1.6 * (u(rng) - 0.5)),
                 static_cast<float>(-1.9 + 1.56 * u(rng)), 0.5f, SemanticLabel::kVehicle, k, 0);
  }
  return pc;
}

// Process CPU time: on a shared 2-core machine wall time also counts other jobs.
double cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Row {
  double bev = 0, encode = 0, compress = 0, dw = 0, fuse = 0, heads = 0, nms = 0, total = 0,
         cpu = 0;
  size_t bytes = 0, boxes = 0;
};

Row run(int threads, int frames, int partners, Method method, const std::string& weights = "") {
  CoreConfig c;
  c.method = method;
  c.threads = threads;
  CoreModel model(c);
  if (!weights.empty()) model.load(weights + "/" + method_name(method) + ".pt");
  std::vector<PointCloud> clouds;
  for (int j = 0; j <= partners; ++j) clouds.push_back(lidar_like_cloud(j + 1));
  std::vector<Pose> poses(partners + 1);
  for (int j = 1; j <= partners; ++j) poses[j].x_m = 15.0 * j, poses[j].yaw_rad = 0.3 * j;
  // Partners' messages are encoded once (their cost is their own agent's encode).
  std::vector<SparseMessage> msgs;
  for (int j = 1; j <= partners; ++j)
    msgs.push_back(model.encode(clouds[j], poses[j], j, 0).message);
  Row sum;
  for (int f = -2; f < frames; ++f) {  // two warm-up frames
    const double c0 = cpu_ms();
    const Encoded e = model.encode(clouds[0], poses[0], 0, f);
    const Perception p = model.fuse(e, msgs);
    if (f < 0) continue;
    sum.cpu += cpu_ms() - c0;
    const StageTimings& t = p.timings;
    sum.bev += t.bev_ms, sum.encode += t.encode_ms, sum.compress += t.compress_ms;
    sum.dw += t.decompress_warp_ms, sum.fuse += t.fuse_ms, sum.heads += t.heads_ms,
        sum.nms += t.nms_ms;
    sum.total += t.total_ms();
    sum.bytes = comm::wire_bytes(agent::to_feature_msg(e.message, "cav_0"));  // as sent
    sum.boxes = p.boxes.size();
  }
  for (double* v : {&sum.bev, &sum.encode, &sum.compress, &sum.dw, &sum.fuse, &sum.heads, &sum.nms,
                    &sum.total, &sum.cpu})
    *v /= frames;
  return sum;
}

}  // namespace

int all_methods(int frames, int partners, const std::string& weights) {
  std::vector<Method> methods;
  std::vector<Row> rows;
  for (const std::string& name : method_names()) {
    const Method m = method_from_name(name);
    if (m != Method::kNone && !sends_features(m)) continue;  // early / late: other paths
    methods.push_back(m);
    rows.push_back(run(1, frames, partners, m, weights));
  }
  std::printf(
      "Stages per method, lite config, 1 thread, %d partners, mean of %d frames, ms per agent "
      "per frame (%s weights)\n%-18s",
      partners, frames, weights.empty() ? "untrained" : weights.c_str(), "stage");
  for (Method m : methods) std::printf(" %12s", method_name(m).c_str());
  std::printf("\n");
  const auto line = [&](const char* name, double Row::*field) {
    std::printf("%-18s", name);
    for (const Row& r : rows) std::printf(" %12.2f", r.*field);
    std::printf("\n");
  };
  line("bev", &Row::bev);
  line("encode", &Row::encode);
  line("compress", &Row::compress);
  line("decompress+warp", &Row::dw);
  line("fuse", &Row::fuse);
  line("heads", &Row::heads);
  line("nms", &Row::nms);
  line("total (wall)", &Row::total);
  line("total (cpu)", &Row::cpu);
  // Process CPU is the ratio's measure: on a shared machine wall time also counts others.
  std::printf("%-18s", "cpu ratio to core");
  double core_cpu = 0;
  for (std::size_t i = 0; i < methods.size(); ++i)
    if (methods[i] == Method::kCore) core_cpu = rows[i].cpu;
  for (const Row& r : rows) std::printf(" %12.2f", core_cpu > 0 ? r.cpu / core_cpu : 0.0);
  std::printf("\n%-18s", "message bytes");
  for (const Row& r : rows) std::printf(" %12zu", r.bytes);
  std::printf("\n");
  return 0;
}

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
  const int partners = argc > 2 ? std::max(0, std::atoi(argv[2])) : 2;
  const std::string method_arg = argc > 3 ? argv[3] : "core";
  const std::string weights = argc > 4 ? argv[4] : "";
  if (method_arg == "all") return all_methods(frames, partners, weights);
  const Method method = method_from_name(method_arg);
  const Row a = run(1, frames, partners, method, weights),
            b = run(2, frames, partners, method, weights);
  std::printf(
      "CORE stages, lite config (256x256x11 BEV, C=32, C'=16, message stride %d), method %s,\n"
      "%d partners, mean of %d frames, ms per agent per frame\n",
      CoreConfig{}.net.compressor_stride, method_name(method).c_str(), partners, frames);
  std::printf("%-22s %10s %10s %8s\n", "stage", "1 thread", "2 threads", "ratio");
  auto line = [](const char* name, double x, double y) {
    std::printf("%-22s %10.2f %10.2f %8.2f\n", name, x, y, y > 0 ? x / y : 0.0);
  };
  line("bev (130k points)", a.bev, b.bev);
  line("encode", a.encode, b.encode);
  line("compress", a.compress, b.compress);
  line("decompress+warp", a.dw, b.dw);
  line("fuse", a.fuse, b.fuse);
  line("heads", a.heads, b.heads);
  line("nms", a.nms, b.nms);
  line("total (wall)", a.total, b.total);
  line("total (process cpu)", a.cpu, b.cpu);
  std::printf("message bytes %zu, boxes %zu (untrained weights)\n", a.bytes, a.boxes);
  return 0;
}
