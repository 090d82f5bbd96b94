#include "report_folder_data.hpp"

#include <filesystem>
#include <fstream>

#include "coopsim/common/error.hpp"

namespace coopsim::server {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

double number(const json& j, const char* key, double fallback = 0) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : fallback;
}

std::string text(const json& j, const char* key, const std::string& fallback) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : fallback;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Calls `each` with every line of a .jsonl file as an object; false when it is missing.
template <typename F>
bool for_lines(const fs::path& file, long& count, F each) {
  std::ifstream in(file);
  if (!in) return false;
  std::string line;
  long n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const json j = json::parse(line, nullptr, false);
    if (!j.is_object()) throw Error(file.string() + ":" + std::to_string(n), "not a JSON object");
    each(j);
    ++count;
  }
  return true;
}

}  // namespace

FolderRun load_folder_run(const std::string& dir) {
  FolderRun r;
  r.dir = dir;
  const fs::path d(dir), summary = d / "summary.json";
  std::ifstream in(summary);
  if (!in) throw Error(summary.string(), "no summary.json: not a `coopsim run` output folder");
  r.summary = json::parse(in, nullptr, false);
  if (!r.summary.is_object()) throw Error(summary.string(), "not a JSON object");
  std::string name = fs::weakly_canonical(d).filename().string();
  r.label = name + " (" + text(r.summary, "method", "?") + ")";

  std::map<std::string, long> stage_n;
  std::map<double, double> agent_ms_sum;
  if (!for_lines(d / "timings.jsonl", r.timing_lines, [&](const json& j) {
        FolderStep& s = r.steps[number(j, "step")];
        s.step = number(j, "step");
        ++s.agents;
        double sum = 0;
        for (const auto& [k, v] : j.items()) {
          if (!v.is_number() || !ends_with(k, "_ms")) continue;
          r.stage_mean_ms[k] += v.get<double>();
          ++stage_n[k];
          if (k == "raycast_all_ms")
            s.raycast_ms = v.get<double>();
          else
            sum += v.get<double>();
        }
        agent_ms_sum[s.step] += sum;
      }))
    r.missing.push_back("timings.jsonl");
  for (auto& [k, total] : r.stage_mean_ms) total /= static_cast<double>(stage_n[k]);
  for (auto& [step, s] : r.steps)
    if (s.agents > 0) s.agent_ms = agent_ms_sum[step] / s.agents;

  std::map<double, double> kb_sum, partners_sum;
  if (!for_lines(d / "perception.jsonl", r.perception_lines, [&](const json& j) {
        FolderStep& s = r.steps[number(j, "step")];
        s.step = number(j, "step");
        ++s.perceptions;
        const double bytes = number(j, "bytes_out");
        if (bytes > 0) kb_sum[s.step] += bytes / 1000.0, ++s.senders;
        const auto p = j.find("partners_used");
        if (p != j.end() && p->is_array()) partners_sum[s.step] += static_cast<double>(p->size());
        s.tp50 += static_cast<long>(number(j, "tp50"));
        s.fp50 += static_cast<long>(number(j, "fp50"));
        s.gt_visible += static_cast<long>(number(j, "gt_visible"));
      }))
    r.missing.push_back("perception.jsonl");
  for (auto& [step, s] : r.steps) {
    if (s.senders > 0) s.kb_out = kb_sum[step] / s.senders;
    if (s.perceptions > 0) s.partners = partners_sum[step] / s.perceptions;
  }

  if (!for_lines(d / "connectivity.jsonl", r.connectivity_lines, [&](const json& j) {
        FolderStep& s = r.steps[number(j, "step")];
        s.step = number(j, "step");
        const auto links = j.find("links");
        if (links == j.end() || !links->is_array()) return;
        for (const json& l : *links) {
          const std::string outcome = l.is_object() ? text(l, "outcome", "?") : "?";
          ++r.link_outcomes[outcome];
          ++s.links;
          s.delivered += outcome == "delivered";
        }
      }))
    r.missing.push_back("connectivity.jsonl");
  return r;
}

}  // namespace coopsim::server
