#include "coopsim/raycast/lidar_scene.hpp"

#include <cmath>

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

LabelledMesh unit_box() {
  LabelledMesh m;
  for (int k = 0; k < 8; ++k) {
    m.add_vertex((k & 1) ? 0.5 : -0.5, (k & 2) ? 0.5 : -0.5, (k & 4) ? 1.0 : 0.0);
  }
  // Two triangles per face: -x, +x, -y, +y, bottom, top.
  const std::uint32_t f[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                 {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
  for (const auto& q : f) {
    m.add_triangle(q[0], q[1], q[2], SemanticLabel::kVehicle);
    m.add_triangle(q[0], q[2], q[3], SemanticLabel::kVehicle);
  }
  return m;
}

void check_vehicle(const VehicleInstance& v, std::size_t i) {
  const auto& b = v.box;
  const std::string where =
      "vehicles[" + std::to_string(i) + "] (instance " + std::to_string(v.instance_id) + ")";
  if (v.instance_id < 0) throw Error(where, "instance_id must be >= 0");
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
  if (box_scene) rtcReleaseScene(box_scene);
  if (static_scene) rtcReleaseScene(static_scene);
}

LidarScene::LidarScene(const StaticWorld& world, const std::string& embree_config)
    : impl_(std::make_unique<Impl>(embree_config)) {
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

  s.box_scene = rtcNewScene(dev);
  attach_mesh(dev, s.box_scene, unit_box());
  rtcCommitScene(s.box_scene);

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
    rtcSetGeometryInstancedScene(g, s.box_scene);
    const unsigned id = rtcAttachGeometry(s.top_scene, g);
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
