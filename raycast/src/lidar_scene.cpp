#include "coopsim/raycast/lidar_scene.hpp"

#include <cmath>

#include "coopsim/common/cpu_isa.hpp"
#include "coopsim/common/error.hpp"
#include "lidar_scene_impl.hpp"
#include "rotation.hpp"
#include "static_mesh.hpp"

namespace coopsim::raycast {
namespace {

// Uploads a labelled mesh as one triangle geometry; returns its geomID.
unsigned attach_mesh(RTCDevice device, RTCScene scene, const LabelledMesh& mesh) {
  RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.xyz.size() / 3));
  auto* i = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), mesh.triangles()));
  if (v && i) {
    std::copy(mesh.xyz.begin(), mesh.xyz.end(), v);
    std::copy(mesh.index.begin(), mesh.index.end(), i);
  }
  rtcCommitGeometry(geom);
  const unsigned id = rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  return id;
}

// An axis-aligned box [lo, hi] as 12 triangles.
void add_box(LabelledMesh& m, const double lo[3], const double hi[3]) {
  const std::uint32_t base = static_cast<std::uint32_t>(m.xyz.size() / 3);
  for (int k = 0; k < 8; ++k) {
    m.add_vertex((k & 1) ? hi[0] : lo[0], (k & 2) ? hi[1] : lo[1], (k & 4) ? hi[2] : lo[2]);
  }
  // Two triangles per face: -x, +x, -y, +y, bottom, top.
  const std::uint32_t f[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                 {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& q : f) {
    m.add_triangle(base + q[0], base + q[1], base + q[2], SemanticLabel::kVehicle);
    m.add_triangle(base + q[0], base + q[2], base + q[3], SemanticLabel::kVehicle);
  }
}

// Unit shapes in box coordinates: [-0.5, 0.5]^2 x [0, 1], +x = front.
LabelledMesh unit_shape(VehicleShape shape) {
  LabelledMesh m;
  if (shape == VehicleShape::kBox) {
    const double lo[3] = {-0.5, -0.5, 0.0}, hi[3] = {0.5, 0.5, 1.0};
    add_box(m, lo, hi);
  } else {  // kCar: body to 55% of the height, cabin from 30% front to 20% rear
    const double body_lo[3] = {-0.5, -0.5, 0.0}, body_hi[3] = {0.5, 0.5, 0.55};
    const double cab_lo[3] = {-0.3, -0.45, 0.55}, cab_hi[3] = {0.2, 0.45, 1.0};
    add_box(m, body_lo, body_hi);
    add_box(m, cab_lo, cab_hi);
  }
  return m;
}

void check_vehicle(const VehicleInstance& v, std::size_t i) {
  const auto& b = v.box;
  const std::string where =
      "vehicles[" + std::to_string(i) + "] (instance " + std::to_string(v.instance_id) + ")";
  if (v.instance_id < 0) throw Error(where, "instance_id must be >= 0");
  if (v.shape != VehicleShape::kBox && v.shape != VehicleShape::kCar) {
    throw Error(where, "unknown shape " + std::to_string(static_cast<int>(v.shape)));
  }
  for (double x :
       {b.pose.x_m, b.pose.y_m, b.pose.z_m, b.pose.yaw_rad, b.pose.pitch_rad, b.pose.roll_rad}) {
    if (!std::isfinite(x)) throw Error(where, "non-finite pose");
  }
  if (!(b.length_m > 0.0 && b.width_m > 0.0 && b.height_m > 0.0) || !std::isfinite(b.length_m) ||
      !std::isfinite(b.width_m) || !std::isfinite(b.height_m)) {
    throw Error(where, "box size must be finite and > 0");
  }
}

}  // namespace

LidarScene::Impl::~Impl() {
  if (top_scene) rtcReleaseScene(top_scene);
  for (RTCScene sc : shape_scene) {
    if (sc) rtcReleaseScene(sc);
  }
  if (static_scene) rtcReleaseScene(static_scene);
}

namespace {

// Embree picks its traversal kernels by the CPU, like the caster: under a
// COOPSIM_MAX_ISA cap it gets the same cap (unless the caller named an ISA itself).
std::string capped_embree_config(const std::string& config) {
  if (config.find("isa=") != std::string::npos) return config;
  const std::string cap = embree_isa_config(cpu_isa_in_use());
  if (cap.empty()) return config;
  return config.empty() ? cap : config + "," + cap;
}

}  // namespace

LidarScene::LidarScene(const StaticWorld& world, const std::string& embree_config)
    : impl_(std::make_unique<Impl>(capped_embree_config(embree_config))) {
  Impl& s = *impl_;
  const StaticMeshes meshes = build_static_meshes(world);
  s.stats = meshes.stats;
  RTCDevice dev = s.device.get();

  s.static_scene = rtcNewScene(dev);
  rtcSetSceneBuildQuality(s.static_scene, RTC_BUILD_QUALITY_HIGH);  // built once, cast often
  // Watertight (robust) traversal: no ray slips between triangles sharing an edge.
  if (world.watertight) rtcSetSceneFlags(s.static_scene, RTC_SCENE_FLAG_ROBUST);
  for (const LabelledMesh* m : {&meshes.ground, &meshes.markings, &meshes.buildings}) {
    if (m->triangles() == 0) continue;
    const unsigned id = attach_mesh(dev, s.static_scene, *m);
    if (s.static_labels.size() <= id) s.static_labels.resize(id + 1);
    s.static_labels[id] = m->label;
  }
  rtcCommitScene(s.static_scene);
  for (const auto& l : s.static_labels) s.label_ptr.push_back(l.data());
  s.device.check("lidar scene: static part");

  for (VehicleShape shape : {VehicleShape::kBox, VehicleShape::kCar}) {
    RTCScene& sc = s.shape_scene[static_cast<int>(shape)];
    sc = rtcNewScene(dev);
    attach_mesh(dev, sc, unit_shape(shape));
    rtcCommitScene(sc);
  }

  s.top_scene = rtcNewScene(dev);
  rtcSetSceneFlags(s.top_scene, RTC_SCENE_FLAG_DYNAMIC);
  rtcSetSceneBuildQuality(s.top_scene, RTC_BUILD_QUALITY_LOW);
  RTCGeometry inst = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_INSTANCE);
  rtcSetGeometryInstancedScene(inst, s.static_scene);
  const float identity[12] = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  rtcSetGeometryTransform(inst, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, identity);
  rtcCommitGeometry(inst);
  s.static_inst_id = rtcAttachGeometry(s.top_scene, inst);
  rtcReleaseGeometry(inst);
  s.instance_of_geom.assign(s.static_inst_id + 1, kNoInstance);
  rtcCommitScene(s.top_scene);
  s.device.check("lidar scene: top level");
}

LidarScene::~LidarScene() = default;
// The device (and the error callback's pointer to it) lives inside Impl on the heap,
// so moving the handle is safe.
LidarScene::LidarScene(LidarScene&&) noexcept = default;
LidarScene& LidarScene::operator=(LidarScene&&) noexcept = default;

const StaticSceneStats& LidarScene::stats() const {
  return impl_->stats;
}
std::size_t LidarScene::vehicle_count() const {
  return impl_->active;
}

void LidarScene::set_vehicles(const std::vector<VehicleInstance>& vehicles) {
  Impl& s = *impl_;
  for (std::size_t i = 0; i < vehicles.size(); ++i) check_vehicle(vehicles[i], i);
  RTCDevice dev = s.device.get();
  // Grow the pool on demand; instances beyond this step's count are disabled, not
  // detached, so geomIDs stay stable and nothing is reallocated in steady state.
  while (s.pool.size() < vehicles.size()) {
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_INSTANCE);
    rtcSetGeometryInstancedScene(g, s.shape_scene[0]);
    const unsigned id = rtcAttachGeometry(s.top_scene, g);
    s.pool_shape.push_back(VehicleShape::kBox);
    s.pool.push_back(g);  // the scene holds a reference; released with the scene
    rtcReleaseGeometry(g);
    s.pool_geom_id.push_back(id);
    if (s.instance_of_geom.size() <= id) s.instance_of_geom.resize(id + 1, kNoInstance);
  }
  for (std::size_t i = 0; i < vehicles.size(); ++i) {
    const VehicleBox& b = vehicles[i].box;
    const auto r = pose_rotation(b.pose);
    const double sx = b.length_m, sy = b.width_m, sz = b.height_m;
    // Column-major 3x4: columns are R's columns scaled by the box size, then the
    // translation to the ground point under the box centre.
    const float xfm[12] = {float(r[0] * sx),  float(r[3] * sx),  float(r[6] * sx),
                           float(r[1] * sy),  float(r[4] * sy),  float(r[7] * sy),
                           float(r[2] * sz),  float(r[5] * sz),  float(r[8] * sz),
                           float(b.pose.x_m), float(b.pose.y_m), float(b.pose.z_m)};
    RTCGeometry g = s.pool[i];
    if (s.pool_shape[i] != vehicles[i].shape) {
      rtcSetGeometryInstancedScene(g, s.shape_scene[static_cast<int>(vehicles[i].shape)]);
      s.pool_shape[i] = vehicles[i].shape;
    }
    rtcSetGeometryTransform(g, 0, RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm);
    if (i >= s.active) rtcEnableGeometry(g);
    rtcCommitGeometry(g);
    s.instance_of_geom[s.pool_geom_id[i]] = vehicles[i].instance_id;
  }
  for (std::size_t i = vehicles.size(); i < s.pool.size(); ++i) {
    if (i < s.active) rtcDisableGeometry(s.pool[i]);
    s.instance_of_geom[s.pool_geom_id[i]] = kNoInstance;
  }
  s.active = vehicles.size();
  rtcCommitScene(s.top_scene);
  s.device.check("lidar scene: vehicle update");
}

}  // namespace coopsim::raycast
