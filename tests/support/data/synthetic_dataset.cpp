#include "coopsim/test_support/synthetic_dataset.hpp"

#include <map>
#include <random>
#include <sstream>

#include "coopsim/common/error.hpp"
#include "coopsim/dataset/bev_masks.hpp"
#include "coopsim/dataset/dataset_writer.hpp"

namespace coopsim::dataset {

namespace {

struct Slot {
  std::int64_t id;
  double x0_m, y_m, yaw_deg, length_m, width_m, height_m;
  bool parked;
};

// Vehicles placed around CAV 0 (which starts at x = 0, y = -1.75).
const Slot kOthers[] = {
    {100, 10, -1.75, 0, 4.5, 1.8, 1.5, false},  {101, 25, -1.75, 0, 4.0, 1.8, 1.5, false},
    {102, 8, 1.75, 0, 4.8, 2.0, 1.6, false},    {103, -30, 1.75, 0, 4.5, 1.8, 1.5, false},
    {104, 20, 1.75, 10, 4.5, 1.8, 1.5, false},  {105, 38, -1.75, 0, 12.0, 2.5, 3.2, false},
    {106, -40, -1.75, 0, 4.5, 1.8, 1.5, false}, {107, 45, 1.75, 0, 4.5, 1.8, 1.5, false},
};
constexpr std::int64_t kHiddenId = 900, kFarId = 901;
constexpr double kMountHeightM = 1.9;

struct Actor {
  Slot slot;
  std::string sumo_id;
  Pose at(double t_s, double speed_mps) const {
    Pose p;
    p.x_m = slot.x0_m + (slot.parked ? 0.0 : speed_mps * t_s);
    p.y_m = slot.y_m;
    p.yaw_rad = deg_to_rad(slot.yaw_deg);
    return p;
  }
};

void add_roof_points(PointCloud& cloud, const Pose& lidar, const ObjectRecord& o) {
  const double c = std::cos(o.box.pose.yaw_rad), s = std::sin(o.box.pose.yaw_rad);
  for (const double fu : {-0.375, -0.125, 0.125, 0.375}) {
    for (const double fv : {-0.33, 0.0, 0.33}) {
      const double u = fu * o.box.length_m, v = fv * o.box.width_m;
      const Vec2 e =
          world_to_ego(lidar, o.box.pose.x_m + c * u - s * v, o.box.pose.y_m + s * u + c * v);
      cloud.push_back(static_cast<float>(e.x), static_cast<float>(e.y),
                      static_cast<float>(o.box.height_m - lidar.z_m), 0.5f, SemanticLabel::kVehicle,
                      static_cast<std::int32_t>(o.id),
                      static_cast<std::uint16_t>(cloud.size() % 64));
    }
  }
}

void add_road_points(PointCloud& cloud, const Pose& lidar) {
  for (int i = 0; i <= 10; ++i) {
    const double x = lidar.x_m - 40.0 + 8.0 * i;
    for (const double y : {-3.0, -1.0, 0.0, 1.0, 3.0}) {
      const Vec2 e = world_to_ego(lidar, x, y);
      cloud.push_back(static_cast<float>(e.x), static_cast<float>(e.y),
                      static_cast<float>(-lidar.z_m), 0.8f,
                      y == 0.0 ? SemanticLabel::kLaneMarking : SemanticLabel::kRoad, kNoInstance,
                      static_cast<std::uint16_t>(63 - cloud.size() % 64));
    }
  }
}

FrameMasks render_masks(const BevGrid& grid, const Pose& lidar,
                        const std::vector<ObjectRecord>& objs) {
  FrameMasks m{empty_mask(grid), empty_mask(grid), empty_mask(grid)};
  std::vector<Vec2> road;
  for (const auto& [x, y] : {std::pair{-1e3, -3.5}, {1e3, -3.5}, {1e3, 3.5}, {-1e3, 3.5}})
    road.push_back(world_to_ego(lidar, lidar.x_m + x, y));
  fill_ego_polygon(m.road, grid, road);
  const Vec2 a = world_to_ego(lidar, lidar.x_m - 1e3, 0.0),
             b = world_to_ego(lidar, lidar.x_m + 1e3, 0.0);
  draw_line(m.lane, ego_to_png_px(grid, a.x, a.y), ego_to_png_px(grid, b.x, b.y), 1.5,
            {255, 255, 255});
  fill_boxes(m.vehicle, grid, objects_in_ego(objs, lidar));
  return m;
}

}  // namespace

std::vector<SyntheticFrame> make_synthetic_frames(const SyntheticSpec& spec) {
  if (spec.num_cavs < 1 || spec.num_cavs > 4)
    throw Error("synthetic dataset", "num_cavs outside [1, 4]");
  if (spec.num_vehicles < 0 || spec.num_vehicles > 8)
    throw Error("synthetic dataset", "num_vehicles outside [0, 8]");
  if (spec.num_frames < 1) throw Error("synthetic dataset", "num_frames < 1");
  std::mt19937_64 rng(spec.seed);
  std::uniform_real_distribution<double> jitter(-0.5, 0.5);
  std::vector<Actor> actors;
  for (int k = 0; k < spec.num_cavs; ++k)
    actors.push_back({{k, -15.0 * k, k % 2 ? 1.75 : -1.75, 0, 4.5, 1.8, 1.5, false},
                      "cav_" + std::to_string(k)});
  for (int i = 0; i < spec.num_vehicles; ++i) {
    Slot s = kOthers[i];
    s.x0_m += jitter(rng);  // the seed moves vehicles, never across lanes
    actors.push_back({s, "veh_" + std::to_string(s.id)});
  }
  actors.push_back({{kHiddenId, 30, 30, 90, 4.5, 1.8, 1.5, true}, "parked_900"});
  actors.push_back({{kFarId, 80, -1.75, 0, 4.5, 1.8, 1.5, false}, "veh_901"});

  std::vector<SyntheticFrame> out;
  for (int f = 0; f < spec.num_frames; ++f) {
    const double t = f * spec.step_s;
    std::vector<ObjectRecord> all;
    for (const auto& a : actors) {
      ObjectRecord o;
      o.id = a.slot.id;
      o.sumo_id = a.sumo_id;
      o.box.pose = a.at(t, spec.speed_mps);
      o.box.length_m = a.slot.length_m;
      o.box.width_m = a.slot.width_m;
      o.box.height_m = a.slot.height_m;
      o.speed_mps = a.slot.parked ? 0.0 : spec.speed_mps;
      all.push_back(o);
    }
    std::vector<SyntheticFrame> frame_cavs;
    for (int k = 0; k < spec.num_cavs; ++k) {
      SyntheticFrame sf;
      FrameRecord& r = sf.record;
      r.cav_id = k;
      r.cav_sumo_id = actors[k].sumo_id;
      r.frame = f;
      r.time_s = t;
      r.ego_pose = all[k].box.pose;
      r.ego_speed_mps = all[k].speed_mps;
      r.lidar_pose = r.ego_pose;
      r.lidar_pose.z_m = kMountHeightM;
      add_road_points(r.cloud, r.lidar_pose);
      for (const auto& o : all) {
        if (o.id == k) continue;
        r.objects.push_back(o);
        r.objects.back().visible_points = 0;
        const double d =
            std::hypot(o.box.pose.x_m - r.lidar_pose.x_m, o.box.pose.y_m - r.lidar_pose.y_m);
        if (o.id == kHiddenId || d > spec.cloud_range_m) continue;
        add_roof_points(r.cloud, r.lidar_pose, o);
        r.objects.back().visible_points = 12;  // this CAV's own points on it
      }
      sf.masks = render_masks(spec.mask_grid, r.lidar_pose, r.objects);
      frame_cavs.push_back(std::move(sf));
    }
    for (auto& sf : frame_cavs) out.push_back(std::move(sf));
  }
  return out;
}

std::vector<SyntheticFrame> write_synthetic_dataset(const std::string& root,
                                                    const SyntheticSpec& spec) {
  auto frames = make_synthetic_frames(spec);
  DatasetWriter writer(root);
  ScenarioProtocol protocol;
  protocol.scenario = spec.scenario;
  protocol.sumo_config = "synthetic";
  protocol.seed = spec.seed;
  protocol.step_s = spec.step_s;
  protocol.lidar.mount_height_m = kMountHeightM;
  protocol.mask_grid = spec.mask_grid;
  writer.write_protocol(spec.split, protocol);
  for (const auto& sf : frames) writer.write_frame(spec.split, spec.scenario, sf.record, sf.masks);
  std::ostringstream cfg;
  cfg << "{\"synthetic\": {\"num_cavs\": " << spec.num_cavs
      << ", \"num_frames\": " << spec.num_frames << ", \"num_vehicles\": " << spec.num_vehicles
      << ", \"speed_mps\": " << spec.speed_mps << "}}";
  write_manifest(root, ManifestInfo{"coopsim synthetic", "0.1.0", {spec.seed}, cfg.str()});
  return frames;
}

}  // namespace coopsim::dataset
