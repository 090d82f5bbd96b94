// Lidar throughput on a procedurally generated town, printed as tables with ratios:
//   1. one 64 x 2048 sweep, 1 thread: bare rtcIntersect16 loop vs the full pipeline
//      (self-mask, noise, drop-off, labels, compacted output) over the same rays, for
//      each CPU path the machine has (portable, avx2, avx512) side by side;
//   2. per-step vehicle update (transforms + top-level commit);
//   3. 1..64 CAVs in one pass with 1 and 2 TBB threads.
// Usage: bench_raycast [--quick | --sweep | --png FILE]  (--png: one CAV's BEV picture)
#include <tbb/global_control.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <vector>

#include "coopsim/common/cpu_isa.hpp"
#include "coopsim/raycast/cloud_io.hpp"
#include "coopsim/raycast/lidar_caster.hpp"
#include "coopsim/raycast/lidar_scene.hpp"
#include "town.hpp"

using namespace coopsim;
using namespace coopsim::raycast;

namespace {

double seconds(const std::function<void()>& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// CPU time of the calling thread: with TBB limited to one thread the work runs here,
// so this is the per-core cost even while other jobs share the machine.
double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double cpu_seconds(const std::function<void()>& f) {
  const double t0 = thread_cpu_s();
  f();
  return thread_cpu_s() - t0;
}

std::vector<SensorRequest> cav_sensors(const std::vector<VehicleInstance>& vehicles, int n,
                                       std::int64_t step) {
  std::vector<SensorRequest> s;
  for (int i = 0; i < n; ++i) {
    s.push_back({vehicles[static_cast<std::size_t>(i)].box, sweep_seed(42, i, step)});
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const bool sweep_only = argc > 1 && std::strcmp(argv[1], "--sweep") == 0;  // for profiling
  const char* png = argc > 2 && std::strcmp(argv[1], "--png") == 0 ? argv[2] : nullptr;
  const bench::TownSpec spec;
  const int n_vehicles = 150;
  StaticWorld world;
  const double t_town = seconds([&] { world = bench::make_town(spec); });
  std::unique_ptr<LidarScene> scene_ptr;
  const double t_build = seconds([&] { scene_ptr = std::make_unique<LidarScene>(world); });
  LidarScene& scene = *scene_ptr;
  std::vector<VehicleInstance> vehicles = bench::town_vehicles(spec, n_vehicles, 0.0);
  scene.set_vehicles(vehicles);
  std::printf(
      "town: %zu buildings, %zu static triangles, %d vehicles; generate %.1f ms, "
      "static build %.1f ms\n",
      world.buildings.size(), scene.stats().triangles, n_vehicles, t_town * 1e3, t_build * 1e3);

  const LidarCaster caster{LidarConfig{}};  // hdl64: 64 x 2048
  if (png) {
    std::vector<PointCloud> clouds;
    caster.cast(scene, cav_sensors(vehicles, 1, 0), clouds);
    save_bev_png(png, clouds[0], BevGrid::square(160.0, 800));
    std::printf("wrote %s (%zu points)\n", png, clouds[0].size());
    return 0;
  }
  const double rays = static_cast<double>(caster.config().rays_per_sweep());
  const int reps = quick ? 3 : (sweep_only ? 200 : 15);

  // 1. One sweep, one thread, for every CPU path this machine has (the caster's pass
  // and Embree's kernels capped at the same level), side by side: the paths are
  // interleaved rep by rep so that all see the same machine load.
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const std::vector<SensorRequest> s = cav_sensors(vehicles, 1, 0);
    struct PathRun {
      CpuIsa isa;
      std::unique_ptr<LidarScene> scene;
      std::unique_ptr<LidarCaster> caster;
      std::vector<PointCloud> clouds;
      std::uint64_t hits = 0;
      double t_bare = 1e30, t_full = 1e30;
    };
    std::vector<PathRun> paths;
    for (CpuIsa isa : {CpuIsa::kPortable, CpuIsa::kAvx2, CpuIsa::kAvx512}) {
      if (!cpu_has_isa(isa)) continue;
      PathRun p;
      p.isa = isa;
      p.scene = std::make_unique<LidarScene>(world, embree_isa_config(isa));
      p.scene->set_vehicles(vehicles);
      p.caster = std::make_unique<LidarCaster>(LidarConfig{}, isa);
      p.caster->cast(*p.scene, s, p.clouds);  // warm-up: allocates the output once
      paths.push_back(std::move(p));
    }
    for (int i = 0; i < reps; ++i) {
      for (PathRun& p : paths) {
        p.t_bare =
            std::min(p.t_bare, cpu_seconds([&] { p.hits = p.caster->cast_bare(*p.scene, s); }));
        p.t_full = std::min(p.t_full, cpu_seconds([&] { p.caster->cast(*p.scene, s, p.clouds); }));
      }
    }
    std::printf(
        "\n1 sweep 64 x 2048, 1 thread (best of %d, CPU time), per CPU path (%s)\n"
        "  path       bare Mrays/s  ms/sweep | full Mrays/s  ms/sweep  points | full/bare  "
        "full vs %s\n",
        reps, cpu_model_name().c_str(), cpu_isa_name(paths.back().isa));
    const double best_full = paths.back().t_full;
    for (const PathRun& p : paths) {
      std::printf("  %-9s  %12.2f  %8.2f | %12.2f  %8.2f  %6zu | %9.3f  %8.3f\n",
                  cpu_isa_name(p.isa), rays / p.t_bare / 1e6, p.t_bare * 1e3, rays / p.t_full / 1e6,
                  p.t_full * 1e3, p.clouds[0].size(), p.t_bare / p.t_full, best_full / p.t_full);
      // Embree's kernels round differently per level (tests/raycast: the caster's own
      // passes are bit-identical over one Embree level): show how many points moved.
      const PointCloud &a = paths.front().clouds[0], &b = p.clouds[0];
      const bool same_count = a.size() == b.size();
      std::size_t moved = same_count ? 0 : std::max(a.size(), b.size());
      for (std::size_t i = 0; same_count && i < a.size(); ++i) {
        if (std::abs(a.x[i] - b.x[i]) > 1e-4f || std::abs(a.y[i] - b.y[i]) > 1e-4f ||
            std::abs(a.z[i] - b.z[i]) > 1e-4f)
          ++moved;
      }
      if (&p != &paths.front()) {
        std::printf("             vs %s: %zu points moved > 0.1 mm, %s\n",
                    cpu_isa_name(paths.front().isa), moved,
                    a.x == b.x ? "x bit-identical" : "last bits differ (Embree rounding)");
      }
    }
    std::printf("  (%.1f%% of the rays hit; target full/bare >= 0.8)\n",
                100.0 * static_cast<double>(paths.back().hits) / rays);
  }

  // 1b. The same bare loop with Embree's robust (watertight) mode on the static part.
  if (!quick) {
    StaticWorld robust_world = world;
    robust_world.watertight = true;
    LidarScene robust(robust_world);
    robust.set_vehicles(vehicles);
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    const std::vector<SensorRequest> s = cav_sensors(vehicles, 1, 0);
    double t_fast = 1e30, t_robust = 1e30;
    for (int i = 0; i < reps; ++i) {
      t_fast = std::min(t_fast, cpu_seconds([&] { caster.cast_bare(scene, s); }));
      t_robust = std::min(t_robust, cpu_seconds([&] { caster.cast_bare(robust, s); }));
    }
    std::printf("  bare loop, watertight static scene     %8.2f   (%.3f of the default)\n",
                rays / t_robust / 1e6, t_fast / t_robust);
  }

  if (sweep_only) return 0;

  // 2. Vehicle update: every vehicle moves, transforms rewritten, top level committed.
  {
    const int steps = quick ? 50 : 300;
    std::vector<std::vector<VehicleInstance>> frames;
    for (int k = 0; k < steps; ++k)
      frames.push_back(bench::town_vehicles(spec, n_vehicles, 1.4 * k));
    std::vector<double> t(static_cast<std::size_t>(steps));
    for (int k = 0; k < steps; ++k) {
      t[static_cast<std::size_t>(k)] =
          seconds([&] { scene.set_vehicles(frames[static_cast<std::size_t>(k)]); });
    }
    std::sort(t.begin(), t.end());
    std::printf(
        "\nvehicle update, %d instances (%d steps)  median %.3f ms, p95 %.3f ms, max %.3f ms\n",
        n_vehicles, steps, t[t.size() / 2] * 1e3, t[t.size() * 95 / 100] * 1e3, t.back() * 1e3);
    scene.set_vehicles(vehicles);
  }

  // 3. Scaling over CAVs and threads (full pipeline, one pass per step). Wall time
  // for both thread counts (the speed-up), plus CPU time: on a machine shared with
  // other jobs the wall ratio shows the load, rays per CPU-second show the efficiency.
  {
    std::printf(
        "\nCAVs  rays/step  | 1 thread: Mrays/s wall  Mrays/CPU-s | 2 threads: Mrays/s wall"
        "  Mrays/CPU-s | speed-up 2t/1t (wall)\n");
    const std::vector<int> cavs =
        quick ? std::vector<int>{1, 8, 64} : std::vector<int>{1, 2, 4, 8, 16, 32, 64};
    for (int n : cavs) {
      const std::vector<SensorRequest> s = cav_sensors(vehicles, n, 1);
      std::vector<PointCloud> clouds;
      caster.cast(scene, s, clouds);
      const int r = n >= 32 ? (quick ? 1 : 3) : (quick ? 2 : 7);
      double wall[2] = {1e30, 1e30}, cpu[2] = {1e30, 1e30};
      for (int rep = 0; rep < r; ++rep) {
        for (int threads = 1; threads <= 2; ++threads) {
          tbb::global_control c(tbb::global_control::max_allowed_parallelism,
                                static_cast<std::size_t>(threads));
          const double c0 = process_cpu_s();
          wall[threads - 1] =
              std::min(wall[threads - 1], seconds([&] { caster.cast(scene, s, clouds); }));
          cpu[threads - 1] = std::min(cpu[threads - 1], process_cpu_s() - c0);
        }
      }
      const double total = rays * n / 1e6;
      std::printf("%4d  %9.0f  | %22.2f  %11.2f | %23.2f  %11.2f | %5.2f\n", n, total * 1e6,
                  total / wall[0], total / cpu[0], total / wall[1], total / cpu[1],
                  wall[0] / wall[1]);
    }
    std::printf("(a 10 Hz 64 x 2048 lidar needs 1.31 Mrays/s; load average now: see `uptime`)\n");
  }
  return 0;
}
