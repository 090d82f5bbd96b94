#include "http_json.hpp"

#include "coopsim/server/live_scorer_runs.hpp"

namespace coopsim::server {

using nlohmann::json;

json to_json(const StepMetrics& m) {
  return {{"step", m.step},
          {"sim_time_s", m.sim_time_s},
          {"rtf", m.rtf},
          {"ap50", m.ap50},
          {"ap70", m.ap70},
          {"iou_vehicle", m.iou_vehicle},
          {"iou_road", m.iou_road},
          {"iou_lane", m.iou_lane},
          {"kb_per_message", m.kb_per_message},
          {"partners_mean", m.partners_mean},
          {"messages", m.messages},
          {"bytes_out", m.bytes_out},
          {"drops", m.drops},
          {"collisions", m.collisions},
          {"hard_brakes", m.hard_brakes},
          {"min_ttc_s", m.min_ttc_s < 0 ? json() : json(m.min_ttc_s)}};
}

json to_json(const BucketMetrics& b) {
  return {{"dimension", b.key.dimension},
          {"label", b.key.label},
          {"cav_steps", b.cav_steps},
          {"ap50", b.ap50_defined ? json(b.ap50) : json()},
          {"ap70", b.ap70_defined ? json(b.ap70) : json()},
          {"num_gt", b.num_gt},
          {"iou_vehicle", b.iou_vehicle},
          {"iou_road", b.iou_road},
          {"iou_lane", b.iou_lane},
          {"bytes_per_message", b.bytes_per_message},
          {"partners_mean", b.partners_mean},
          {"messages", b.messages},
          {"drops", b.drops}};
}

json to_json(const RunInfo& r) {
  auto parse = [](const std::string& s) {
    json j = json::parse(s, nullptr, false);
    return j.is_discarded() ? json::object() : j;
  };
  return {{"id", r.id},
          {"scenario", r.scenario},
          {"method", r.method},
          {"config", parse(r.config_json)},
          {"git_commit", r.git_commit},
          // The recording machine (machine_json.hpp); null for runs stored before.
          {"machine", r.machine_json.empty() ? json() : parse(r.machine_json)},
          {"machine_fingerprint", r.machine_fingerprint},
          {"started_at", r.started_at},
          {"ended_at", r.ended_at},
          {"status", r.status},
          {"last_step", r.last_step},
          {"steps", r.steps},
          {"totals", parse(r.totals_json)}};
}

json to_json(const RunTotals& t) {
  return {{"steps", t.steps},
          {"cav_steps", t.cav_steps},
          {"messages", t.messages},
          {"bytes_out", t.bytes_out},
          {"bytes_per_message_mean", t.bytes_per_message_mean},
          {"bytes_per_message_p95", t.bytes_per_message_p95},
          {"bytes_per_link", t.bytes_per_link},
          {"drops", t.drops},
          {"timing_mean_ms", t.timing_mean_ms},
          {"partners_mean", t.partners_mean},
          {"rtf_mean", t.rtf_mean},
          {"collisions", t.collisions},
          {"hard_brakes", t.hard_brakes},
          {"min_ttc_s", t.min_ttc_s < 0 ? json() : json(t.min_ttc_s)}};
}

std::string run_totals_to_json(const RunTotals& t) {
  return to_json(t).dump();
}

}  // namespace coopsim::server
