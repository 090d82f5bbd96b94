#pragma once
// The BEV picture of one evaluated frame.
#include <string>

#include "coopsim/server/eval_method.hpp"

namespace coopsim::server {

// Predictions below min_score_draw are not drawn (the AP score floor keeps many weak
// boxes that the method would not report at its operating threshold).
void write_eval_png(const std::string& path, const EvalFrame& frame, const MethodOutput& output,
                    double min_score_draw = 0.0);

}  // namespace coopsim::server
