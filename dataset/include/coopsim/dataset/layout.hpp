#pragma once
// Paths of the OPV2V layout and the frame completion rule.
//
//   DIR/manifest.json
//   DIR/<split>/<scenario>/data_protocol.yaml
//   DIR/<split>/<scenario>/<cav_id>/<frame:06d>.pcd
//   DIR/<split>/<scenario>/<cav_id>/<frame:06d>.yaml
//   DIR/<split>/<scenario>/<cav_id>/<frame:06d>_road.png | _lane.png | _vehicle.png
//
// <split> and <scenario> are safe_file_component() of the names given (common/
// safe_name.hpp): the manifest's name is anybody's string, and "../../x" must stay a
// folder inside DIR. data_protocol.yaml keeps the name as given.
//
// Completion: a frame's files are written under `<name>.tmp` and renamed; the yaml is
// renamed LAST, so it is the completion marker. A frame is complete when its yaml and
// pcd exist. A killed writer leaves at most a pcd / png / *.tmp without a yaml, which
// every reader treats as absent (OpenCOOD, which lists `*.yaml`, does the same).
#include <cstdint>
#include <string>

namespace coopsim::dataset {

std::string frame_stem(int frame);  // "000042"
std::string scenario_dir(const std::string& root, const std::string& split,
                         const std::string& scenario);
std::string cav_dir(const std::string& root, const std::string& split, const std::string& scenario,
                    std::int64_t cav_id);
// <cav_dir>/<frame:06d><suffix>, e.g. suffix ".yaml" or "_road.png".
std::string frame_file(const std::string& root, const std::string& split,
                       const std::string& scenario, std::int64_t cav_id, int frame,
                       const std::string& suffix);

bool is_frame_complete(const std::string& root, const std::string& split,
                       const std::string& scenario, std::int64_t cav_id, int frame);

}  // namespace coopsim::dataset
