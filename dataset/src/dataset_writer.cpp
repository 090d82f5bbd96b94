#include "coopsim/dataset/dataset_writer.hpp"

#include <cmath>
#include <filesystem>

#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/dataset/layout.hpp"
#include "coopsim/dataset/pcd_io.hpp"

namespace coopsim::dataset {

namespace fs = std::filesystem;

namespace {

void make_dirs(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir, "cannot create folder: " + ec.message());
}

bool finite_pose(const Pose& p) {
  return std::isfinite(p.x_m) && std::isfinite(p.y_m) && std::isfinite(p.z_m) &&
         std::isfinite(p.yaw_rad) && std::isfinite(p.pitch_rad) && std::isfinite(p.roll_rad);
}

void check_record(const FrameRecord& r, const std::string& where) {
  if (r.frame < 0 || r.frame > 999999) throw Error(where, "frame number outside [0, 999999]");
  if (r.cloud.size() == 0) throw Error(where, "empty point cloud");
  if (!finite_pose(r.lidar_pose) || !finite_pose(r.ego_pose) || !std::isfinite(r.ego_speed_mps))
    throw Error(where, "non-finite ego pose or speed");
  for (const auto& o : r.objects) {
    const auto& b = o.box;
    if (!finite_pose(b.pose) || !std::isfinite(o.speed_mps) || !(b.length_m > 0) ||
        !(b.width_m > 0) || !(b.height_m > 0)) {
      throw Error(where,
                  "vehicle " + std::to_string(o.id) + " has a non-finite pose or a bad size");
    }
    if (o.id == r.cav_id) throw Error(where, "the CAV itself is listed among its vehicles");
  }
}

}  // namespace

DatasetWriter::DatasetWriter(std::string root) : root_(std::move(root)) {
  make_dirs(root_);
}

void DatasetWriter::write_protocol(const std::string& split, const ScenarioProtocol& protocol) {
  const std::string dir = scenario_dir(root_, split, protocol.scenario);
  make_dirs(dir);
  dataset::write_protocol((fs::path(dir) / "data_protocol.yaml").string(), protocol);
}

void DatasetWriter::write_frame(const std::string& split, const std::string& scenario,
                                const FrameRecord& r, const FrameMasks& masks) {
  const std::string yaml = frame_file(root_, split, scenario, r.cav_id, r.frame, ".yaml");
  check_record(r, yaml);
  make_dirs(cav_dir(root_, split, scenario, r.cav_id));
  // A rewrite of a complete frame first withdraws its marker, so a crash in between
  // leaves an incomplete frame, never a yaml paired with a half-replaced cloud.
  std::error_code ec;
  fs::remove(yaml, ec);
  const std::string yaml_text =
      frame_yaml_text(r);  // before any file: emitter errors leave nothing
  for (const Image* m : {&masks.road, &masks.lane, &masks.vehicle}) {
    if (m->width != 0 && m->channels != 1) throw Error(yaml, "masks must be single-channel");
  }

  const std::string pcd = frame_file(root_, split, scenario, r.cav_id, r.frame, ".pcd");
  write_pcd(pcd + ".tmp", r.cloud);
  rename_into_place(pcd + ".tmp", pcd);
  const std::pair<const Image*, const char*> pngs[] = {
      {&masks.road, "_road.png"}, {&masks.lane, "_lane.png"}, {&masks.vehicle, "_vehicle.png"}};
  for (const auto& [img, suffix] : pngs) {
    if (img->width == 0) continue;
    const std::string png = frame_file(root_, split, scenario, r.cav_id, r.frame, suffix);
    write_png(png, *img);  // itself write-then-rename
  }
  write_file_atomic(yaml, yaml_text);  // the completion marker, last
}

bool DatasetWriter::is_frame_complete(const std::string& split, const std::string& scenario,
                                      std::int64_t cav_id, int frame) const {
  return dataset::is_frame_complete(root_, split, scenario, cav_id, frame);
}

}  // namespace coopsim::dataset
