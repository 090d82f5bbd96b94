#pragma once
// Writes frames in the OPV2V layout (layout.hpp), each atomically: files go to
// `*.tmp`, are renamed, and the yaml (the completion marker) is renamed last. A
// resumed run asks is_frame_complete() and skips what is already whole.
#include <string>

#include "coopsim/dataset/frame_record.hpp"
#include "coopsim/dataset/protocol.hpp"

namespace coopsim::dataset {

class DatasetWriter {
 public:
  explicit DatasetWriter(std::string root);

  const std::string& root() const { return root_; }

  // data_protocol.yaml of a scenario (creates the folders).
  void write_protocol(const std::string& split, const ScenarioProtocol& protocol);

  // One CAV's frame; masks with width 0 are not written. An empty cloud or a
  // non-finite value is an Error (nothing of the frame is left behind).
  void write_frame(const std::string& split, const std::string& scenario, const FrameRecord& record,
                   const FrameMasks& masks = {});

  bool is_frame_complete(const std::string& split, const std::string& scenario, std::int64_t cav_id,
                         int frame) const;

 private:
  std::string root_;
};

// The frame yaml text (exposed for tests and tools).
std::string frame_yaml_text(const FrameRecord& record);

}  // namespace coopsim::dataset
