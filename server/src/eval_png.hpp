#pragma once
// The BEV picture of one evaluated frame.
#include <string>

#include "coopsim/server/eval_method.hpp"

namespace coopsim::server {

void write_eval_png(const std::string& path, const EvalFrame& frame, const MethodOutput& output);

}  // namespace coopsim::server
