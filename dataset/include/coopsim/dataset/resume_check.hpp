#pragma once
// A generator resumes into an existing dataset root by keeping the frames on disk; that
// is only sound when they were made with the same settings. check_same_generation
// compares what the root records with the new run's settings and throws before
// anything is written:
//  - every <split>/<scenario>/ folder must be of this scenario (one scenario a root),
//  - its data_protocol.yaml (written before the first frame, so a killed run has it)
//    must equal `protocol`: seed, step, lidar, mask grid, visibility rule,
//  - manifest.json's "config" (when a run finished) must equal `config_json`, key by
//    key, except `ignored_keys` (settings that choose how much, not what, is made).
// The Error names the root and each differing key with the value on disk and the new one.
#include <string>
#include <vector>

#include "coopsim/dataset/protocol.hpp"

namespace coopsim::dataset {

void check_same_generation(const std::string& root, const ScenarioProtocol& protocol,
                           const std::string& config_json,
                           const std::vector<std::string>& ignored_keys);

}  // namespace coopsim::dataset
