#pragma once
// THE table of method names. The fusion methods in core_model::Method's order (index =
// enum value: none = 0 ... where2comm = 9), then the eval-only ground-truth methods
// (server/eval_gt_methods.hpp). core_model maps its enum onto the first table; the
// server's run fields accept exactly the names of both, so the two cannot drift.
#include <array>
#include <string>
#include <string_view>

namespace coopsim {

inline constexpr std::array<std::string_view, 10> kModelMethodNames = {
    "none",         "early",   "late",   "fcooper",  "core",
    "core_norecon", "attfuse", "v2vnet", "disconet", "where2comm"};
inline constexpr std::array<std::string_view, 2> kGtMethodNames = {"gt", "gt-perturbed"};

// Position of a model method in the table (its colour in every figure), -1 if none.
constexpr int model_method_index(std::string_view name) {
  for (std::size_t i = 0; i < kModelMethodNames.size(); ++i)
    if (kModelMethodNames[i] == name) return static_cast<int>(i);
  return -1;
}

// True for a name of either table.
constexpr bool is_method_name(std::string_view name) {
  for (const std::string_view m : kModelMethodNames)
    if (m == name) return true;
  for (const std::string_view m : kGtMethodNames)
    if (m == name) return true;
  return false;
}

// "gt, gt-perturbed, none, early, ..." for help texts and errors (gt ones first when asked).
inline std::string method_name_list(bool with_gt) {
  std::string out;
  const auto add = [&out](std::string_view m) {
    if (!out.empty()) out += ", ";
    out += m;
  };
  if (with_gt)
    for (const std::string_view m : kGtMethodNames) add(m);
  for (const std::string_view m : kModelMethodNames) add(m);
  return out;
}

}  // namespace coopsim
