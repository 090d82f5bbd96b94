#pragma once
// Reads a dataset in the OPV2V layout. Listing functions return sorted names (CAVs
// numerically, so the first is OpenCOOD's ego); frames() lists complete frames only.
// Every error is a coopsim::Error naming the file (and the key for yaml content).
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/dataset/frame_record.hpp"
#include "coopsim/dataset/protocol.hpp"

namespace coopsim::dataset {

class DatasetReader {
 public:
  explicit DatasetReader(std::string root);  // Error when root is not a folder

  const std::string& root() const { return root_; }
  std::vector<std::string> splits() const;
  std::vector<std::string> scenarios(const std::string& split) const;
  std::vector<std::int64_t> cavs(const std::string& split, const std::string& scenario) const;
  std::vector<int> frames(const std::string& split, const std::string& scenario,
                          std::int64_t cav_id) const;
  // Frames with a pcd, png or tmp file but no yaml: what a killed writer left.
  std::vector<int> incomplete_frames(const std::string& split, const std::string& scenario,
                                     std::int64_t cav_id) const;

  ScenarioProtocol protocol(const std::string& split, const std::string& scenario) const;

  // Cloud + yaml. with_cloud = false skips the pcd (GT-only work).
  FrameRecord load_frame(const std::string& split, const std::string& scenario, std::int64_t cav_id,
                         int frame, bool with_cloud = true) const;
  FrameMasks load_masks(const std::string& split, const std::string& scenario, std::int64_t cav_id,
                        int frame) const;

 private:
  std::string root_;
};

// Parses frame yaml text into `record` (everything but the cloud); `origin` names it.
void parse_frame_yaml(const std::string& text, const std::string& origin, FrameRecord& record);

}  // namespace coopsim::dataset
