#pragma once
// The AP-vs-bytes curve of a message sweep (scripts/protocol_eval.sh's ratio sweep): the
// same weights scored at several spatial ratios and wire value types, each row one
// `coopsim eval --append-to` result. One series per AP threshold and value type, x the
// mean KB per message, so "how much AP does a KB buy" reads off the slope.
#include <string>

namespace coopsim::server {

// Reads `sweep_json` (an object of eval rows with "kb_per_message", "ap50", "ap70" and
// "settings"."wire_values", "int8" when absent), writes ap_vs_kb.png into out_dir and
// returns its path. Error naming the file for a non-object, a row without those numbers,
// or a file with no defined AP.
std::string write_sweep_plot(const std::string& sweep_json, const std::string& out_dir);

}  // namespace coopsim::server
