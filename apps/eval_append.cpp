#include "eval_append.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "coopsim/common/error.hpp"

namespace coopsim::cli {

namespace {

nlohmann::json ap_at(const std::vector<server::ApResult>& ap, const std::vector<double>& thresholds,
                     double t) {
  for (std::size_t k = 0; k < thresholds.size() && k < ap.size(); ++k)
    if (std::abs(thresholds[k] - t) < 1e-9)
      return ap[k].defined ? nlohmann::json(ap[k].value) : nlohmann::json(nullptr);
  throw Error("eval --append-to", "IoU threshold " + std::to_string(t) + " was not scored");
}

nlohmann::json iou_of(const server::EvalSummary& s, server::SegClass c) {
  const auto& r = s.seg[static_cast<std::size_t>(c)];
  return r.defined ? nlohmann::json(r.iou) : nlohmann::json(nullptr);
}

}  // namespace

void append_eval_summary(const std::string& path, const server::EvalSummary& s,
                         const std::vector<double>& thresholds, const AppendInfo& info) {
  nlohmann::json all = nlohmann::json::object();
  if (std::filesystem::exists(path)) {
    std::ifstream in(path);
    try {
      all = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw Error(path, std::string("--append-to: not valid JSON: ") + e.what());
    }
    if (!all.is_object()) throw Error(path, "--append-to: not a JSON object");
  }
  nlohmann::json m;
  m["ap50"] = ap_at(s.ap, thresholds, 0.5);
  m["ap70"] = ap_at(s.ap, thresholds, 0.7);
  // The same frames split by partners heard, so fusion is judged where it can act.
  for (const auto& [bucket, b] : s.by_partners) {
    m["by_partners"][bucket] = {{"frames", b.frames},
                                {"ap50", ap_at(b.ap, thresholds, 0.5)},
                                {"ap70", ap_at(b.ap, thresholds, 0.7)}};
  }
  m["iou_vehicle"] = iou_of(s, server::SegClass::kVehicle);
  m["iou_road"] = iou_of(s, server::SegClass::kRoad);
  m["iou_lane"] = iou_of(s, server::SegClass::kLane);
  m["kb_per_message"] = s.bytes_per_message ? s.bytes_per_message->mean / 1024.0 : 0.0;
  m["messages"] = s.bytes_per_message ? s.bytes_per_message->count : 0;
  m["frames"] = s.frames;
  m["data"] = info.data;
  m["split"] = info.split;
  m["eval_json"] = info.full_eval_json;
  nlohmann::json settings = nlohmann::json::parse(info.settings_json);
  settings.erase("config");  // the full config stays in the per-run eval.json
  m["settings"] = settings;
  all[info.key] = m;

  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw Error(path, "--append-to: cannot open for writing");
    out << all.dump(2) << "\n";
    if (!out) throw Error(path, "--append-to: write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error(path, "--append-to: cannot rename into place: " + ec.message());
}

}  // namespace coopsim::cli
