#pragma once
// The robustness plots of scripts/robustness_sweep.sh (the CORE paper's pose-error and
// latency study): AP@0.7 per method against partner pose noise and against latency,
// from the rows `coopsim eval --append-to` wrote (each row names its method and its
// perturbation). A row with no noise and no latency is the first point of both curves.
#include <string>
#include <vector>

namespace coopsim::server {

// Reads `sweep_json` (an object of eval rows), writes robustness_noise.png and
// robustness_latency.png, and the same as .svg (legible text, a colour per method), into
// out_dir and returns their paths. Error naming the file
// when it is not such an object, or a row lacks "method", "ap70" or "perturbation";
// a curve with an undefined AP skips that point.
std::vector<std::string> write_robustness_plots(const std::string& sweep_json,
                                                const std::string& out_dir);

}  // namespace coopsim::server
