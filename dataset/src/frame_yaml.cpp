// The frame yaml: OPV2V keys (lidar_pose, true_ego_pos, ego_speed, vehicles) in
// coopsim's right-handed world, degrees and km/h (FRAMES.md), plus coopsim extras.
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "coopsim/common/error.hpp"
#include "coopsim/dataset/dataset_reader.hpp"
#include "coopsim/dataset/dataset_writer.hpp"

namespace coopsim::dataset {

namespace {

constexpr double kKmhPerMps = 3.6;

void emit_seq(YAML::Emitter& e, std::initializer_list<double> v) {
  e << YAML::Flow << YAML::BeginSeq;
  for (const double x : v) e << x;
  e << YAML::EndSeq;
}

// OPV2V pose order: [x, y, z, roll, yaw, pitch], angles in degrees.
void emit_pose(YAML::Emitter& e, const Pose& p) {
  emit_seq(e, {p.x_m, p.y_m, p.z_m, rad_to_deg(p.roll_rad), rad_to_deg(p.yaw_rad),
               rad_to_deg(p.pitch_rad)});
}

[[noreturn]] void fail(const std::string& origin, const std::string& key, const std::string& what) {
  throw Error(origin + ": " + key, what);
}

YAML::Node need(const YAML::Node& parent, const std::string& key, const std::string& origin,
                const std::string& path) {
  if (!parent.IsMap() || !parent[key].IsDefined()) fail(origin, path, "missing required key");
  return parent[key];
}

double as_double(const YAML::Node& n, const std::string& origin, const std::string& path) {
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) fail(origin, path, "non-finite value");
    return v;
  } catch (const YAML::Exception&) {
    fail(origin, path, "expected a number");
  }
}

std::vector<double> as_vec(const YAML::Node& n, std::size_t size, const std::string& origin,
                           const std::string& path) {
  if (!n.IsSequence() || n.size() != size)
    fail(origin, path, "expected a list of " + std::to_string(size) + " numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < size; ++i)
    v.push_back(as_double(n[i], origin, path + "[" + std::to_string(i) + "]"));
  return v;
}

Pose as_pose(const YAML::Node& n, const std::string& origin, const std::string& path) {
  const auto v = as_vec(n, 6, origin, path);
  Pose p;
  p.x_m = v[0];
  p.y_m = v[1];
  p.z_m = v[2];
  p.roll_rad = deg_to_rad(v[3]);
  p.yaw_rad = deg_to_rad(v[4]);
  p.pitch_rad = deg_to_rad(v[5]);
  return p;
}

}  // namespace

std::string frame_yaml_text(const FrameRecord& r) {
  YAML::Emitter e;
  e.SetDoublePrecision(17);  // round-trips every double
  e << YAML::BeginMap;
  e << YAML::Key << "lidar_pose" << YAML::Value;
  emit_pose(e, r.lidar_pose);
  e << YAML::Key << "true_ego_pos" << YAML::Value;
  emit_pose(e, r.ego_pose);
  e << YAML::Key << "ego_speed" << YAML::Value << r.ego_speed_mps * kKmhPerMps;
  e << YAML::Key << "vehicles" << YAML::Value << YAML::BeginMap;
  for (const auto& o : r.objects) {
    const auto& b = o.box;
    e << YAML::Key << o.id << YAML::Value << YAML::BeginMap;
    e << YAML::Key << "location" << YAML::Value;
    emit_seq(e, {b.pose.x_m, b.pose.y_m, b.pose.z_m});
    e << YAML::Key << "center" << YAML::Value;
    emit_seq(e, {0.0, 0.0, 0.5 * b.height_m});
    e << YAML::Key << "angle" << YAML::Value;
    emit_seq(
        e, {rad_to_deg(b.pose.roll_rad), rad_to_deg(b.pose.yaw_rad), rad_to_deg(b.pose.pitch_rad)});
    e << YAML::Key << "extent" << YAML::Value;
    emit_seq(e, {0.5 * b.length_m, 0.5 * b.width_m, 0.5 * b.height_m});
    e << YAML::Key << "speed" << YAML::Value << o.speed_mps * kKmhPerMps;
    e << YAML::Key << "visible_points" << YAML::Value << o.visible_points;
    e << YAML::Key << "sumo_id" << YAML::Value << o.sumo_id;
    e << YAML::EndMap;
  }
  e << YAML::EndMap;
  // coopsim extras (OpenCOOD ignores unknown keys).
  e << YAML::Key << "sumo_id" << YAML::Value << r.cav_sumo_id;
  e << YAML::Key << "timestamp_s" << YAML::Value << r.time_s;
  e << YAML::Key << "coordinate_frame" << YAML::Value << "coopsim_right_handed";
  e << YAML::EndMap;
  if (!e.good()) throw Error("frame yaml", std::string("emitter error: ") + e.GetLastError());
  return std::string(e.c_str()) + "\n";
}

void parse_frame_yaml(const std::string& text, const std::string& origin, FrameRecord& r) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(origin, std::string("YAML syntax error: ") + e.what());
  }
  if (!root.IsMap()) throw Error(origin, "expected a YAML mapping at the top level");
  r.lidar_pose = as_pose(need(root, "lidar_pose", origin, "lidar_pose"), origin, "lidar_pose");
  r.ego_pose = as_pose(need(root, "true_ego_pos", origin, "true_ego_pos"), origin, "true_ego_pos");
  r.ego_speed_mps =
      as_double(need(root, "ego_speed", origin, "ego_speed"), origin, "ego_speed") / kKmhPerMps;
  if (root["sumo_id"]) {
    if (!root["sumo_id"].IsScalar()) fail(origin, "sumo_id", "expected a string");
    r.cav_sumo_id = root["sumo_id"].Scalar();
  }
  if (root["timestamp_s"]) r.time_s = as_double(root["timestamp_s"], origin, "timestamp_s");
  const YAML::Node vehicles = need(root, "vehicles", origin, "vehicles");
  if (!vehicles.IsMap() && !vehicles.IsNull()) fail(origin, "vehicles", "expected a mapping");
  r.objects.clear();
  for (const auto& kv : vehicles) {
    ObjectRecord o;
    if (!kv.first.IsScalar()) fail(origin, "vehicles", "a vehicle id must be a plain integer");
    const std::string key_text = kv.first.Scalar();
    const std::string at = "vehicles." + key_text;
    try {
      o.id = kv.first.as<std::int64_t>();
    } catch (const YAML::Exception&) {
      fail(origin, at, "vehicle id is not an integer");
    }
    const YAML::Node& v = kv.second;
    const auto loc =
        as_vec(need(v, "location", origin, at + ".location"), 3, origin, at + ".location");
    const auto ctr = as_vec(need(v, "center", origin, at + ".center"), 3, origin, at + ".center");
    const auto ang = as_vec(need(v, "angle", origin, at + ".angle"), 3, origin, at + ".angle");
    const auto ext = as_vec(need(v, "extent", origin, at + ".extent"), 3, origin, at + ".extent");
    if (ext[0] <= 0 || ext[1] <= 0 || ext[2] <= 0)
      fail(origin, at + ".extent", "non-positive size");
    o.speed_mps =
        as_double(need(v, "speed", origin, at + ".speed"), origin, at + ".speed") / kKmhPerMps;
    o.box.pose.roll_rad = deg_to_rad(ang[0]);
    o.box.pose.yaw_rad = deg_to_rad(ang[1]);
    o.box.pose.pitch_rad = deg_to_rad(ang[2]);
    // Box centre = location + R(yaw) * center; coopsim keeps the ground under it.
    const double c = std::cos(o.box.pose.yaw_rad), s = std::sin(o.box.pose.yaw_rad);
    o.box.pose.x_m = loc[0] + c * ctr[0] - s * ctr[1];
    o.box.pose.y_m = loc[1] + s * ctr[0] + c * ctr[1];
    o.box.pose.z_m = loc[2] + (ctr[2] - ext[2]);  // exact when center = extent height
    o.box.length_m = 2 * ext[0];
    o.box.width_m = 2 * ext[1];
    o.box.height_m = 2 * ext[2];
    o.visible_points = v["visible_points"] ? v["visible_points"].as<std::int64_t>() : -1;
    if (v["sumo_id"]) o.sumo_id = v["sumo_id"].as<std::string>();
    r.objects.push_back(o);
  }
}

}  // namespace coopsim::dataset
