#pragma once
// Reads an --append-to file (an object of eval rows, key -> row) for the plots drawn
// from it; Error naming the file when it cannot be opened, parsed, or is not an object.
#include <nlohmann/json.hpp>
#include <string>

namespace coopsim::server {

nlohmann::json read_eval_rows(const std::string& path);

}  // namespace coopsim::server
