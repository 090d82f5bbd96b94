// gen-data throughput: the real pipeline (SUMO over TraCI, Embree lidar of every CAV
// in one pass, sim_bridge masks, dataset writer) on urban_grid, 5 CAVs, hdl64.
//
//   bench_gen_data [--frames N] [--every K] [--out DIR] [--scenario PATH]
//
// Runs twice into DIR: a fresh run (everything cast and written) and a resume of the
// finished run (every frame complete: only SUMO replays), and prints one table with
// seconds and milliseconds per frame per stage, and each stage's share of the wall
// time, side by side. Wall time includes start-up (static world, scene build, SUMO).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "coopsim/jobs/data_generation.hpp"

namespace {

void row(const char* name, double s, double frames, double wall_s) {
  std::printf("  %-14s %9.3f s %9.2f ms/frame %6.1f %%\n", name, s,
              frames > 0 ? 1e3 * s / frames : 0.0, wall_s > 0 ? 100.0 * s / wall_s : 0.0);
}

void table(const char* title, const coopsim::jobs::GenDataStats& s) {
  // Per frame: per cast frame, or per sampled frame when nothing was cast (resume).
  const double f = static_cast<double>(s.cast_frames > 0 ? s.cast_frames : s.sampled_frames);
  std::printf(
      "%s: %lld steps, %lld frames cast (%lld CAV frames written, %lld skipped), "
      "%.2f frames/s, %.1f CAV frames/s, %.2f Mpoints/s\n",
      title, static_cast<long long>(s.steps), static_cast<long long>(s.cast_frames),
      static_cast<long long>(s.cav_frames_written), static_cast<long long>(s.cav_frames_skipped),
      s.wall_s > 0 ? f / s.wall_s : 0.0, s.wall_s > 0 ? s.cav_frames_written / s.wall_s : 0.0,
      s.wall_s > 0 ? 1e-6 * s.points / s.wall_s : 0.0);
  row("traci step", s.traci_s, f, s.wall_s);
  row("scene update", s.scene_s, f, s.wall_s);
  row("raycast", s.raycast_s, f, s.wall_s);
  row("masks", s.masks_s, f, s.wall_s);
  row("writing", s.write_s, f, s.wall_s);
  const double rest = s.wall_s - s.traci_s - s.scene_s - s.raycast_s - s.masks_s - s.write_s;
  row("other+startup", rest, f, s.wall_s);
  row("wall", s.wall_s, f, s.wall_s);
}

}  // namespace

int main(int argc, char** argv) {
  coopsim::jobs::GenDataConfig c;
  c.scenario_path = std::string(COOPSIM_SOURCE_DIR) + "/scenarios/urban_grid/scenario.yaml";
  c.out_dir = (std::filesystem::temp_directory_path() / "coopsim_bench_gen_data").string();
  c.max_frames = 40;
  c.every_steps = 5;
  c.progress = false;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--frames")
      c.max_frames = std::atoi(v.c_str());
    else if (k == "--every")
      c.every_steps = std::atoi(v.c_str());
    else if (k == "--out")
      c.out_dir = v;
    else if (k == "--scenario")
      c.scenario_path = v;
    else {
      std::fprintf(stderr, "bench_gen_data: unknown option %s\n", k.c_str());
      return 2;
    }
  }
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
  std::filesystem::remove_all(c.out_dir);
  try {
    const auto fresh = coopsim::jobs::generate_dataset(c);
    const auto resume = coopsim::jobs::generate_dataset(c);
    std::printf("bench_gen_data: %s, %d frames every %d steps, hdl64 (64 x 2048)\n",
                c.scenario_path.c_str(), c.max_frames, c.every_steps);
    table("fresh run", fresh);
    table("resume (all complete)", resume);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_gen_data: %s\n", e.what());
    return 1;
  }
  std::filesystem::remove_all(c.out_dir);
  return 0;
}
