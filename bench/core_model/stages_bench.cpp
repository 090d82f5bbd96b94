// ms per agent per frame for each CORE stage with the default (lite) config, at 1 and
// 2 threads side by side, plus BEV voxelization of a 130k-point cloud.
//   bench_core_model [frames=20] [partners=2] [method=core] [weights dir] [sweeps dir]
// method "all": every method that sends features (and none) side by side at 1 thread
// in one run, so the columns compare on the same machine state; with a weights dir each
// loads <dir>/<method>.pt (Where2comm's bytes depend on its trained confidences).
// sweeps dir: real sweeps written by `coopsim lidar <scenario> --step N --out DIR`
// (cav0 the ego, cav1... its partners, their lidar poses); without it, synthetic clouds
// whose every cell near the ego has points (real sweeps of the main job fill ~22% of the
// grid, which is what the sparse fusion path's cost depends on).
//   bench_core_model check [frames] [partners] [method] [weights dir] [sweeps dir]
// runs the sparse fusion path and the dense formulation (COOPSIM_DENSE_FUSION=1) frame by
// frame alternately on the same inputs: per-stage ms of each at 1 thread, and the
// largest difference of their outputs (box scores and parameters, segmentation labels).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "coopsim/agent/agent_wire.hpp"
#include "coopsim/comm/validation.hpp"
#include "coopsim/core_model/model.hpp"
#include "coopsim/dataset/pcd_io.hpp"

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

// CPU time of the calling thread: a stage's own cost, whatever else the machine runs.
double thread_cpu_ms() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Row {
  double fuse_cpu = 0;  // check: CPU of fuse() (decompress+warp, fuse, heads, nms)
  double bev = 0, encode = 0, compress = 0, dw = 0, fuse = 0, heads = 0, nms = 0, total = 0,
         cpu = 0;
  size_t bytes = 0, boxes = 0;
};

// The ego (index 0) and its partners: real sweeps from a `coopsim lidar` folder, or
// synthetic clouds 15 m apart.
struct Scene {
  std::vector<PointCloud> clouds;
  std::vector<Pose> poses;
};

Scene load_scene(int partners, const std::string& sweeps) {
  Scene s;
  if (sweeps.empty()) {
    for (int j = 0; j <= partners; ++j) s.clouds.push_back(lidar_like_cloud(j + 1));
    s.poses.resize(partners + 1);
    for (int j = 1; j <= partners; ++j) s.poses[j].x_m = 15.0 * j, s.poses[j].yaw_rad = 0.3 * j;
    return s;
  }
  std::ifstream in(sweeps + "/lidar.json");
  const nlohmann::json meta = nlohmann::json::parse(in);
  for (const auto& v : meta.at("vehicles")) {
    if (static_cast<int>(s.clouds.size()) > partners) break;
    if (!v.value("is_cav", false)) continue;
    const auto& lp = v.at("lidar_pose");
    Pose p;
    p.x_m = lp.at("x_m").get<double>(), p.y_m = lp.at("y_m").get<double>();
    p.z_m = lp.at("z_m").get<double>();
    p.yaw_rad = lp.at("yaw_deg").get<double>() * kPi / 180.0;
    s.poses.push_back(p);
    s.clouds.push_back(dataset::read_pcd(sweeps + "/" + v.at("pcd").get<std::string>()));
  }
  if (s.clouds.empty()) {
    std::fprintf(stderr, "%s: no CAV sweeps\n", sweeps.c_str());
    std::exit(1);
  }
  return s;
}

Row run(int threads, int frames, int partners, Method method, const std::string& weights = "",
        const std::string& sweeps = "") {
  CoreConfig c;
  c.method = method;
  c.threads = threads;
  CoreModel model(c);
  if (!weights.empty()) model.load(weights + "/" + method_name(method) + ".pt");
  const Scene scene = load_scene(partners, sweeps);
  const std::vector<PointCloud>& clouds = scene.clouds;
  const std::vector<Pose>& poses = scene.poses;
  partners = static_cast<int>(clouds.size()) - 1;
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

// The sparse fusion path against the dense formulation on the same inputs, alternating
// frame by frame so that both see the same machine state.
int check(int frames, int partners, Method method, const std::string& weights,
          const std::string& sweeps) {
  CoreConfig c;
  c.method = method;
  CoreModel sparse(c);
  setenv("COOPSIM_DENSE_FUSION", "1", 1);  // read when a model is constructed
  CoreModel dense(c);
  unsetenv("COOPSIM_DENSE_FUSION");
  if (!weights.empty()) {
    sparse.load(weights + "/" + method_name(method) + ".pt");
    dense.load(weights + "/" + method_name(method) + ".pt");
  }
  const Scene scene = load_scene(partners, sweeps);
  partners = static_cast<int>(scene.clouds.size()) - 1;
  std::vector<SparseMessage> msgs;
  for (int j = 1; j <= partners; ++j)
    msgs.push_back(sparse.encode(scene.clouds[j], scene.poses[j], j, 0).message);
  Row rows[2];
  double max_score = 0, max_box = 0;
  std::size_t label_diff = 0, box_count_diff = 0, boxes = 0;
  for (int f = -2; f < frames; ++f) {
    Perception out[2];
    for (int k = 0; k < 2; ++k) {
      CoreModel& m = k == 0 ? dense : sparse;
      const double c0 = cpu_ms();
      const Encoded e = m.encode(scene.clouds[0], scene.poses[0], 0, f);
      const double c1 = thread_cpu_ms();
      out[k] = m.fuse(e, msgs);
      if (f < 0) continue;
      Row& r = rows[k];
      r.fuse_cpu += thread_cpu_ms() - c1;
      r.cpu += cpu_ms() - c0;
      const StageTimings& t = out[k].timings;
      r.dw += t.decompress_warp_ms, r.fuse += t.fuse_ms, r.heads += t.heads_ms;
      r.total += t.total_ms();
    }
    boxes = out[1].boxes.size();
    if (out[0].boxes.size() != out[1].boxes.size()) ++box_count_diff;
    for (std::size_t b = 0; b < std::min(out[0].boxes.size(), out[1].boxes.size()); ++b) {
      const BevBox &x = out[0].boxes[b], &y = out[1].boxes[b];
      max_score = std::max(max_score, std::abs(x.score - y.score));
      for (double d : {x.x_m - y.x_m, x.y_m - y.y_m, x.z_m - y.z_m, x.length_m - y.length_m,
                       x.width_m - y.width_m, x.height_m - y.height_m, x.yaw_rad - y.yaw_rad})
        max_box = std::max(max_box, std::abs(d));
    }
    for (std::size_t i = 0; i < out[0].seg_labels.size(); ++i)
      label_diff += out[0].seg_labels[i] != out[1].seg_labels[i];
  }
  std::printf("%s, %d partners (%s), %d frames, 1 thread, ms per frame\n%-22s %10s %10s\n",
              method_name(method).c_str(), partners,
              sweeps.empty() ? "synthetic clouds" : sweeps.c_str(), frames, "stage", "dense",
              "sparse");
  const auto line = [&](const char* name, double Row::*field) {
    std::printf("%-22s %10.2f %10.2f\n", name, rows[0].*field / frames, rows[1].*field / frames);
  };
  line("decompress+warp", &Row::dw);
  line("fuse", &Row::fuse);
  line("heads", &Row::heads);
  line("total (wall)", &Row::total);
  line("total (process cpu)", &Row::cpu);
  line("fuse() (thread cpu)", &Row::fuse_cpu);
  std::printf(
      "outputs: %zu boxes, box count differs in %zu frames, max |score diff| %.3g, max |box "
      "diff| %.3g (m, rad), seg labels differing %zu\n",
      boxes, box_count_diff, max_score, max_box, label_diff);
  return 0;
}

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "check") {
    const int frames = argc > 2 ? std::max(1, std::atoi(argv[2])) : 10;
    const int partners = argc > 3 ? std::max(0, std::atoi(argv[3])) : 4;
    const Method method = method_from_name(argc > 4 ? argv[4] : "core");
    return check(frames, partners, method, argc > 5 ? argv[5] : "", argc > 6 ? argv[6] : "");
  }
  const int frames = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20;
  const int partners = argc > 2 ? std::max(0, std::atoi(argv[2])) : 2;
  const std::string method_arg = argc > 3 ? argv[3] : "core";
  const std::string weights = argc > 4 ? argv[4] : "";
  const std::string sweeps = argc > 5 ? argv[5] : "";
  if (method_arg == "all") return all_methods(frames, partners, weights);
  const Method method = method_from_name(method_arg);
  const Row a = run(1, frames, partners, method, weights, sweeps),
            b = run(2, frames, partners, method, weights, sweeps);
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
