// `coopsim gen-data <scenario> --out DIR`: the OPV2V-layout training/evaluation dataset
// of a scenario (jobs/data_generation.hpp does the work; this is options and a table).
#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "coopsim/jobs/data_generation.hpp"
#include "sumo_options.hpp"

namespace coopsim::cli {

namespace {

void print_stats(const jobs::GenDataStats& s) {
  const double fps = s.wall_s > 0.0 ? s.cast_frames / s.wall_s : 0.0;
  std::printf(
      "gen-data: %lld steps, %lld sampled frames (%lld cast, cav-frames %lld written, %lld "
      "already complete), %lld points, %.2f s, %.2f frames/s\n",
      static_cast<long long>(s.steps), static_cast<long long>(s.sampled_frames),
      static_cast<long long>(s.cast_frames), static_cast<long long>(s.cav_frames_written),
      static_cast<long long>(s.cav_frames_skipped), static_cast<long long>(s.points), s.wall_s,
      fps);
  std::printf("gen-data stages (s): traci %.2f, scene %.3f, raycast %.2f, masks %.2f, write %.2f\n",
              s.traci_s, s.scene_s, s.raycast_s, s.masks_s, s.write_s);
  std::fflush(stdout);
}

}  // namespace

void add_gen_data_command(CLI::App& app) {
  auto c = std::make_shared<jobs::GenDataConfig>();
  auto* sub = app.add_subcommand("gen-data", torch_command_description("gen-data"));
  sub->add_option("scenario", c->scenario_path, "scenario manifest (.yaml) or SUMO config")
      ->required();
  sub->add_option("--out", c->out_dir, "dataset root directory")->required();
  sub->add_option("--frames", c->max_frames, "sampled frames to produce (0 = to the end)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--every", c->every_steps, "sample every K simulation steps")
      ->check(CLI::Range(1, jobs::GenDataConfig::Limits::kMaxEvery))
      ->capture_default_str();
  sub->add_option("--seed", c->seed, "SUMO and lidar noise seed (default: the manifest's)");
  sub->add_option("--split", c->split_override,
                  "write every step of the manifest's splits to this split (held-out seeds)");
  add_sumo_options(sub, c->sumo);
  sub->add_option("--cav-rate", c->cav_rate,
                  "CAV penetration rate in (0, 1], overrides the manifest's CAV list");
  sub->add_option("--gt-range", c->gt_range_m, "ground-truth radius around each CAV, m")
      ->check(CLI::Range(1e-3, jobs::GenDataConfig::Limits::kMaxRangeM))
      ->capture_default_str();
  sub->add_option("--mask-extent", c->mask_extent_m, "BEV mask square side, m")
      ->check(CLI::Range(1e-3, jobs::GenDataConfig::Limits::kMaxMaskExtentM))
      ->capture_default_str();
  sub->add_option("--mask-size", c->mask_size_px, "BEV mask cells per side")
      ->check(CLI::Range(1, jobs::GenDataConfig::Limits::kMaxMaskPx))
      ->capture_default_str();
  sub->add_option("--vehicle-shape", c->vehicle_shape, "what the lidar sees of a vehicle: box, car")
      ->check(CLI::IsMember({"box", "car"}))
      ->capture_default_str();
  sub->callback([c] {
    c->generator_version = COOPSIM_VERSION;
    print_stats(jobs::generate_dataset(*c));
  });
}

}  // namespace coopsim::cli
