#pragma once
// The AP-vs-bytes curve of a message sweep (scripts/protocol_eval.sh's ratio sweep): the
// same weights scored at several spatial ratios and wire value types, each row one
// `coopsim eval --append-to` result. One series per AP threshold and value type, x the
// mean KB per message, so "how much AP does a KB buy" reads off the slope.
#include <string>
#include <vector>

namespace coopsim::server {

// Reads `sweep_json` (an object of eval rows with "kb_per_message", "ap50", "ap70" and
// "settings"."wire_values", "int8" when absent), writes ap_vs_kb.png into out_dir and
// returns its path. Error naming the file for a non-object, a row without those numbers,
// or a file with no defined AP.
std::string write_sweep_plot(const std::string& sweep_json, const std::string& out_dir);

}  // namespace coopsim::server

namespace coopsim::server {

// AP@0.7 against KB per message for every method (issue 17's figure), as SVG with a log
// x axis: each row of `eval_json` whose key ends in `key_suffix` ("" = the trained
// scenarios' held-out seeds, "@osm_town" = the unseen map) as a point; the int8 rows of
// each sweep file (core's spatial ratios, where2comm's confidence thresholds) as one
// curve per method, each point labelled with its ratio or threshold; a method sending
// nothing (0 KB) as a dashed line. Writes ap70_vs_kb_methods.svg into out_dir, returns
// its path; Error naming the file for a row without kb_per_message / ap70.
std::string write_methods_bytes_plot(const std::string& eval_json,
                                     const std::vector<std::string>& sweep_jsons,
                                     const std::string& out_dir,
                                     const std::string& key_suffix = "");

}  // namespace coopsim::server
