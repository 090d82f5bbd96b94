#include "coopsim/core_model/dataset_source.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>

#include "coopsim/common/error.hpp"
#include "coopsim/core_model/config.hpp"
#include "coopsim/dataset/dataset_reader.hpp"
#include "coopsim/dataset/layout.hpp"
#include "coopsim/dataset/pcd_io.hpp"
#include "coopsim/dataset/scene_ground_truth.hpp"

namespace coopsim::core_model {

namespace fs = std::filesystem;

std::vector<std::uint8_t> seg_labels_from_masks(const Image& road, const Image& lane,
                                                const Image& vehicle, const BevGrid& mask_grid,
                                                const BevGrid& bev_grid) {
  const int mrows = mask_grid.rows(), mcols = mask_grid.cols();
  for (const Image* m : {&road, &lane, &vehicle}) {
    if (m->width != mcols || m->height != mrows || m->channels != 1)
      throw Error("seg_labels_from_masks", "mask is " + std::to_string(m->width) + "x" +
                                               std::to_string(m->height) +
                                               " but the mask grid is " + std::to_string(mcols) +
                                               "x" + std::to_string(mrows));
  }
  const int rows = bev_grid.rows(), cols = bev_grid.cols();
  std::vector<std::uint8_t> labels(static_cast<std::size_t>(rows) * cols, kSegBackground);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const Vec2 p = bev_grid.cell_centre(r, c);
      int mr = 0, mc = 0;
      if (!mask_grid.cell_of(p.x, p.y, mr, mc)) continue;
      const int px = mc, py = mrows - 1 - mr;  // PNG row of grid row mr
      std::uint8_t& out = labels[static_cast<std::size_t>(r) * cols + c];
      if (*vehicle.at(px, py))
        out = kSegVehicle;
      else if (*lane.at(px, py))
        out = kSegLane;
      else if (*road.at(px, py))
        out = kSegRoad;
    }
  }
  return labels;
}

DatasetSampleSource::DatasetSampleSource(const DatasetSourceConfig& config, const BevGrid& bev_grid)
    : config_(config), bev_grid_(bev_grid) {
  if (config.roots.empty()) throw Error("dataset source", "no dataset folder given");
  check_partner_rule(config.comm_range_m, config.max_partners, "dataset source");
  std::vector<Item> all;
  for (std::size_t r = 0; r < config.roots.size(); ++r) {
    const dataset::DatasetReader reader(config.roots[r]);
    const fs::path split_dir = fs::path(config.roots[r]) / config.split;
    if (!fs::is_directory(split_dir))
      throw Error(split_dir.string(), "split '" + config.split + "' not found in the dataset");
    for (const std::string& scenario : reader.scenarios(config.split)) {
      const BevGrid mask_grid = reader.protocol(config.split, scenario).mask_grid;
      const auto cavs = reader.cavs(config.split, scenario);
      // frame -> CAVs with it complete, so each sample knows its candidate partners.
      std::map<int, std::vector<std::int64_t>> by_frame;
      for (const auto cav : cavs)
        for (const int f : reader.frames(config.split, scenario, cav)) by_frame[f].push_back(cav);
      for (const auto& [frame, present] : by_frame) {
        for (const auto ego : present) {
          Item it{r, scenario, ego, frame, {}, mask_grid};
          for (const auto o : present)
            if (o != ego) it.others.push_back(o);
          all.push_back(std::move(it));
        }
      }
    }
  }
  if (all.empty())
    throw Error(config.roots.front(), "no complete frames in split '" + config.split + "'");
  if (config.max_samples == 0 || config.max_samples >= all.size()) {
    items_ = std::move(all);
  } else {
    for (std::size_t i = 0; i < config.max_samples; ++i)
      items_.push_back(all[i * all.size() / config.max_samples]);
  }
}

std::string DatasetSampleSource::describe(std::size_t index) const {
  const Item& it = items_.at(index);
  return config_.roots[it.root] + "/" + config_.split + "/" + it.scenario + "/" +
         std::to_string(it.ego) + "/" + dataset::frame_stem(it.frame);
}

TrainingSample DatasetSampleSource::sample(std::size_t index) const {
  const Item& it = items_.at(index);
  const std::string& root = config_.roots[it.root];
  const std::string& split = config_.split;
  const dataset::DatasetReader reader(root);
  dataset::FrameRecord ego = reader.load_frame(split, it.scenario, it.ego, it.frame, true);
  std::vector<dataset::FrameRecord> others;
  std::vector<Pose> other_poses;
  for (const auto cav : it.others) {
    others.push_back(reader.load_frame(split, it.scenario, cav, it.frame, false));
    other_poses.push_back(others.back().lidar_pose);
  }

  TrainingSample s;
  s.ego_pose = ego.lidar_pose;
  const std::vector<std::size_t> partners =
      select_partners(s.ego_pose, other_poses, config_.comm_range_m, config_.max_partners);
  for (const std::size_t k : partners) {
    s.partner_clouds.push_back(dataset::read_pcd(
        dataset::frame_file(root, split, it.scenario, it.others[k], it.frame, ".pcd")));
    s.partner_poses.push_back(other_poses[k]);
  }

  // GT: the scene rule (dataset/scene_ground_truth.hpp, the scorer's): vehicles the
  // ego's or a used partner's lidar hit, restricted to the BEV grid.
  std::vector<const dataset::FrameRecord*> used;
  for (const std::size_t k : partners) used.push_back(&others[k]);
  for (const dataset::SceneTarget& t : dataset::scene_ground_truth(ego, used)) {
    int row = 0, col = 0;
    if (t.visible && bev_grid_.cell_of(t.box.x_m, t.box.y_m, row, col))
      s.gt_boxes.push_back(t.box);
  }

  bool has_masks = true;
  for (const char* suffix : {"_road.png", "_lane.png", "_vehicle.png"})
    has_masks = has_masks && fs::is_regular_file(dataset::frame_file(root, split, it.scenario,
                                                                     it.ego, it.frame, suffix));
  if (has_masks) {
    const dataset::FrameMasks m = reader.load_masks(split, it.scenario, it.ego, it.frame);
    s.seg_labels = seg_labels_from_masks(m.road, m.lane, m.vehicle, it.mask_grid, bev_grid_);
  }
  s.ego_cloud = std::move(ego.cloud);
  return s;
}

}  // namespace coopsim::core_model
