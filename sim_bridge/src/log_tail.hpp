#pragma once
// Private, header-only (the libsumo module shares it without linking sim_bridge): the
// last lines of SUMO's log, for error messages.
#include <deque>
#include <fstream>
#include <string>

namespace coopsim::sim_bridge::detail {

// The last `lines` non-empty lines of the file at `path`, joined with " | ".
inline std::string log_tail(const std::string& path, int lines) {
  std::ifstream in(path);
  std::deque<std::string> tail;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    tail.push_back(line);
    if (static_cast<int>(tail.size()) > lines) tail.pop_front();
  }
  if (tail.empty()) return "(empty log)";
  std::string out;
  for (const auto& l : tail) out += (out.empty() ? "" : " | ") + l;
  return out;
}

}  // namespace coopsim::sim_bridge::detail
