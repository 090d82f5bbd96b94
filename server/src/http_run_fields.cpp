#include "http_run_fields.hpp"

#include <algorithm>
#include <array>

#include "coopsim/common/method_names.hpp"

namespace coopsim::server {

namespace {

constexpr std::array<const char*, 3> kFinishStatuses = {"done", "failed", "interrupted"};

// "" when `text` has min..max characters, all alphanumeric or in `extra`.
std::string charset_problem(const std::string& text, std::size_t min, std::size_t max,
                            const std::string& extra) {
  if (text.size() < min || text.size() > max)
    return "must have " + std::to_string(min) + ".." + std::to_string(max) + " characters, has " +
           std::to_string(text.size());
  for (const char c : text) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!alnum && extra.find(c) == std::string::npos)
      return "may only hold letters, digits and '" + extra + "'";
  }
  return "";
}

}  // namespace

bool is_known_method(const std::string& name) {
  return is_method_name(name);
}

std::string known_methods_list() {
  std::string out;
  for (const std::string_view m : kModelMethodNames)
    out += (out.empty() ? "" : ", ") + std::string(m);
  for (const std::string_view m : kGtMethodNames) out += ", " + std::string(m);
  return out;
}

std::string scenario_problem(const std::string& scenario) {
  return charset_problem(scenario, 1, 128, "._/-");
}

std::string git_commit_problem(const std::string& commit) {
  return charset_problem(commit, 0, 64, "._+-");
}

bool is_finish_status(const std::string& status) {
  return std::find(kFinishStatuses.begin(), kFinishStatuses.end(), status) != kFinishStatuses.end();
}

}  // namespace coopsim::server
