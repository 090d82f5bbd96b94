// `coopsim world render`: pictures of a scenario's static world (whole net) and, with
// a pose, the three segmentation masks the scorer uses, to check a scenario by eye.
#include <filesystem>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/image.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/sim_bridge/seg_masks.hpp"
#include "coopsim/sim_bridge/seg_vehicles_file.hpp"
#include "coopsim/sim_bridge/static_world.hpp"
#include "coopsim/sim_bridge/static_world_render.hpp"

namespace fs = std::filesystem;

namespace coopsim::cli {

namespace {

std::vector<double> parse_numbers(const std::string& text, const std::string& where, size_t min_n,
                                  size_t max_n) {
  std::string t = text;
  for (char& c : t) {
    if (c == ',') c = ' ';
  }
  std::istringstream in(t);
  std::vector<double> out;
  std::string tok;
  while (in >> tok) {
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(tok, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != tok.size() || !std::isfinite(v))
      throw UsageError(where, "not a number: '" + tok + "'");
    out.push_back(v);
  }
  if (out.size() < min_n || out.size() > max_n) {
    throw UsageError(where, "expected " + std::to_string(min_n) +
                                (max_n > min_n ? " to " + std::to_string(max_n) : std::string()) +
                                " numbers, got " + std::to_string(out.size()));
  }
  return out;
}

struct RenderArgs {
  std::string net, scenario, out, pose, vehicles;
  std::vector<std::string> polys;
  sim_bridge::SegConfig seg;
  double m_per_px = 0.25;
};

void run_render(const RenderArgs& a) {
  // Usage is checked before any work, so a bad option leaves no half-written output.
  if (!a.vehicles.empty() && a.pose.empty())
    throw UsageError("world render", "--vehicles needs --pose");
  Pose ego;
  if (!a.pose.empty()) {
    const auto p = parse_numbers(a.pose, "--pose", 3, 3);
    ego.x_m = p[0];
    ego.y_m = p[1];
    ego.yaw_rad = deg_to_rad(p[2]);
  }
  try {
    a.seg.validate();
  } catch (const Error& e) {
    throw UsageError("", e.what());
  }
  if (!(a.m_per_px > 0.0)) throw UsageError("--m-per-px", "must be > 0");
  if (a.net.empty() == a.scenario.empty()) {
    throw UsageError("world render", "give either --net (with --poly) or --scenario");
  }
  if (!a.scenario.empty() && !a.polys.empty())
    throw UsageError("world render", "--poly goes with --net");
  sim_bridge::StaticWorld world = a.scenario.empty()
                                      ? sim_bridge::load_static_world(a.net, a.polys)
                                      : sim_bridge::static_world_from_sumocfg(
                                            sim_bridge::load_scenario(a.scenario).sumocfg_path);
  for (const auto& w : world.warnings) std::cerr << "coopsim: warning: " << w << "\n";
  create_output_dir(a.out);
  sim_bridge::WorldRenderConfig wc;
  wc.m_per_px = a.m_per_px;
  const std::string world_png = (fs::path(a.out) / "world.png").string();
  write_png(world_png, sim_bridge::render_world(world, wc));
  std::cout << "lanes " << world.net.lanes.size() << " (internal "
            << world.net.internal_lane_count() << "), edges " << world.net.normal_edge_count()
            << ", junctions " << world.net.junctions.size() << ", buildings "
            << world.buildings.size() << ", ignored polygons " << world.ignored_polygons
            << ", warnings " << world.warnings.size() << "\n"
            << "wrote " << world_png << "\n";
  if (a.pose.empty()) return;
  const auto vehicles =
      a.vehicles.empty() ? std::vector<VehicleBox>{} : sim_bridge::read_vehicle_boxes(a.vehicles);
  const auto masks = sim_bridge::render_seg_masks(world, ego, vehicles, a.seg);
  const std::pair<const char*, const sim_bridge::BevMask*> files[] = {
      {"road.png", &masks.road}, {"lane.png", &masks.lane}, {"vehicle.png", &masks.vehicle}};
  for (const auto& [name, mask] : files) {
    const std::string path = (fs::path(a.out) / name).string();
    write_png(path, mask->to_image());
    std::cout << "wrote " << path << " (" << mask->count() << " cells set)\n";
  }
  const std::string ov = (fs::path(a.out) / "overlay.png").string();
  write_png(ov, sim_bridge::render_seg_overlay(world, ego, masks));
  std::cout << "wrote " << ov << "\n";
}

}  // namespace

void add_world_command(CLI::App& app) {
  auto* world = app.add_subcommand("world", "Inspect a scenario's static world");
  world->require_subcommand(1);
  auto* render =
      world->add_subcommand("render", "Render the net as a PNG and, with --pose, the BEV masks");
  auto a = std::make_shared<RenderArgs>();
  render->add_option("--net", a->net, ".net.xml or .net.xml.gz");
  render->add_option(
      "--scenario", a->scenario,
      "instead of --net/--poly: a scenario.yaml or .sumocfg (its net and additional files)");
  render->add_option("--poly", a->polys, "polygon file(s) with buildings");
  render->add_option("--out", a->out, "output folder")->required();
  render->add_option("--pose", a->pose, "ego pose X,Y,YAW_DEG (world frame, yaw CCW from east)");
  render->add_option("--vehicles", a->vehicles,
                     "file: x_m y_m yaw_deg length_m width_m [height_m] per line");
  render->add_option("--extent-m", a->seg.extent_m, "mask side in metres")->capture_default_str();
  render->add_option("--size-px", a->seg.size_px, "mask cells per side")->capture_default_str();
  render->add_option("--lane-width-m", a->seg.lane_width_m, "lane marking width in the mask")
      ->capture_default_str();
  render->add_option("--m-per-px", a->m_per_px, "world.png resolution")->capture_default_str();
  render->callback([a] { run_render(*a); });
}

}  // namespace coopsim::cli
