#include "coopsim/dataset/dataset_reader.hpp"

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>

#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/common/file_size_cap.hpp"
#include "coopsim/dataset/layout.hpp"
#include "coopsim/dataset/pcd_io.hpp"

namespace coopsim::dataset {

namespace fs = std::filesystem;

namespace {

// The cap on a frame's yaml, read whole: a frame lists its vehicles at about 300 bytes
// each, so this is some 50,000 vehicles around one CAV; a dataset is outside input.
constexpr std::uintmax_t kMaxFrameYamlBytes = 16 * kMiB;

std::vector<std::string> subdirs(const std::string& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir, "not a folder");
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_directory()) out.push_back(e.path().filename().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Frame numbers of files named <6 digits><suffix> in a CAV folder.
std::set<int> frames_with(const std::string& dir, const std::regex& pattern) {
  std::set<int> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir, "not a folder");
  std::smatch m;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (std::regex_match(name, m, pattern)) out.insert(std::stoi(m[1].str()));
  }
  return out;
}

}  // namespace

DatasetReader::DatasetReader(std::string root) : root_(std::move(root)) {
  std::error_code ec;
  if (!fs::is_directory(root_, ec)) throw Error(root_, "dataset folder not found");
}

std::vector<std::string> DatasetReader::splits() const {
  return subdirs(root_);
}

std::vector<std::string> DatasetReader::scenarios(const std::string& split) const {
  return subdirs((fs::path(root_) / split).string());
}

std::vector<std::int64_t> DatasetReader::cavs(const std::string& split,
                                              const std::string& scenario) const {
  std::vector<std::int64_t> out;
  static const std::regex kInt("-?[0-9]+");
  for (const auto& name : subdirs(scenario_dir(root_, split, scenario))) {
    if (std::regex_match(name, kInt)) out.push_back(std::stoll(name));
  }
  // OpenCOOD sorts names and takes the first as ego; RSUs (negative) must not be first.
  std::sort(out.begin(), out.end(), [](std::int64_t a, std::int64_t b) {
    if ((a < 0) != (b < 0)) return a >= 0;
    return a < b;
  });
  return out;
}

std::vector<int> DatasetReader::frames(const std::string& split, const std::string& scenario,
                                       std::int64_t cav_id) const {
  const std::string dir = cav_dir(root_, split, scenario, cav_id);
  static const std::regex kYaml("([0-9]{6})\\.yaml");
  static const std::regex kPcd("([0-9]{6})\\.pcd");
  const auto yaml = frames_with(dir, kYaml), pcd = frames_with(dir, kPcd);
  std::vector<int> out;
  std::set_intersection(yaml.begin(), yaml.end(), pcd.begin(), pcd.end(), std::back_inserter(out));
  return out;
}

std::vector<int> DatasetReader::incomplete_frames(const std::string& split,
                                                  const std::string& scenario,
                                                  std::int64_t cav_id) const {
  const std::string dir = cav_dir(root_, split, scenario, cav_id);
  static const std::regex kAny(
      "([0-9]{6})(\\.pcd|\\.yaml|_road\\.png|_lane\\.png|_vehicle\\.png)(\\.tmp)?");
  const auto any = frames_with(dir, kAny);
  const auto done = frames(split, scenario, cav_id);
  std::vector<int> out;
  std::set_difference(any.begin(), any.end(), done.begin(), done.end(), std::back_inserter(out));
  return out;
}

ScenarioProtocol DatasetReader::protocol(const std::string& split,
                                         const std::string& scenario) const {
  return read_protocol(
      (fs::path(scenario_dir(root_, split, scenario)) / "data_protocol.yaml").string());
}

FrameRecord DatasetReader::load_frame(const std::string& split, const std::string& scenario,
                                      std::int64_t cav_id, int frame, bool with_cloud) const {
  const std::string yaml = frame_file(root_, split, scenario, cav_id, frame, ".yaml");
  const std::string pcd = frame_file(root_, split, scenario, cav_id, frame, ".pcd");
  std::error_code ec;
  const bool have_yaml = fs::is_regular_file(yaml, ec), have_pcd = fs::is_regular_file(pcd, ec);
  if (!have_yaml && !have_pcd) throw Error(yaml, "frame not found");
  if (!have_yaml) throw Error(yaml, "incomplete frame: cloud present but no yaml (half-written)");
  if (!have_pcd) throw Error(pcd, "incomplete frame: yaml present but no point cloud");
  FrameRecord r;
  r.cav_id = cav_id;
  r.frame = frame;
  check_file_size(yaml, kMaxFrameYamlBytes, "frame YAML");
  parse_frame_yaml(read_text_file(yaml), yaml, r);
  if (with_cloud) r.cloud = read_pcd(pcd);
  return r;
}

FrameMasks DatasetReader::load_masks(const std::string& split, const std::string& scenario,
                                     std::int64_t cav_id, int frame) const {
  FrameMasks m;
  const std::pair<Image*, const char*> pngs[] = {
      {&m.road, "_road.png"}, {&m.lane, "_lane.png"}, {&m.vehicle, "_vehicle.png"}};
  for (const auto& [img, suffix] : pngs) {
    const std::string path = frame_file(root_, split, scenario, cav_id, frame, suffix);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw Error(path, "mask not found");
    *img = read_png(path);
    if (img->channels != 1) throw Error(path, "mask must be a single-channel PNG");
  }
  return m;
}

}  // namespace coopsim::dataset
