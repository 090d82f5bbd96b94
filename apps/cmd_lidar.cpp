// `coopsim lidar <scenario> --step N [--vehicle ID] --out DIR [--seed S]`: options of
// jobs::run_lidar_snapshot (jobs/lidar_snapshot.hpp says what it writes).
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>

#include "commands.hpp"
#include "coopsim/jobs/lidar_snapshot.hpp"
#include "sumo_options.hpp"

namespace coopsim::cli {

void add_lidar_command(CLI::App& app) {
  auto a = std::make_shared<jobs::LidarSnapshotConfig>();
  auto* sub = app.add_subcommand("lidar", torch_command_description("lidar"));
  sub->add_option("scenario", a->scenario, "scenario manifest (.yaml) or SUMO config")->required();
  sub->add_option("--step", a->step, "simulation step to stop at (>= 1)")->required();
  sub->add_option("--vehicle", a->vehicle, "one vehicle id (default: every CAV)");
  sub->add_option("--out", a->out_dir, "output directory")->required();
  sub->add_option("--seed", a->seed, "SUMO and lidar noise seed (default: the manifest's)");
  add_sumo_options(sub, a->sumo);
  sub->add_option("--vehicle-shape", a->vehicle_shape, "what the lidar sees of a vehicle: box, car")
      ->check(CLI::IsMember({"box", "car"}))
      ->capture_default_str();
  sub->callback([a] {
    const nlohmann::json j = jobs::run_lidar_snapshot(*a);
    std::printf("lidar: step %d, %zu vehicle(s), raycast %.3f s -> %s\n", a->step,
                j["vehicles"].size(), j["timings_s"]["raycast"].get<double>(), a->out_dir.c_str());
  });
}

}  // namespace coopsim::cli
