#include "eval_rows_file.hpp"

#include <fstream>

#include "coopsim/common/error.hpp"

namespace coopsim::server {

nlohmann::json read_eval_rows(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path, "cannot open");
  nlohmann::json all;
  try {
    all = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(path, std::string("not valid JSON: ") + e.what());
  }
  if (!all.is_object()) throw Error(path, "not a JSON object of eval rows");
  return all;
}

}  // namespace coopsim::server
