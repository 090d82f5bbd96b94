#include "eval_json.hpp"

#include <cstdio>

namespace coopsim::server {

std::string threshold_key(double t) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%g", t);
  return buf;
}

nlohmann::json to_json(const ApResult& r) {
  nlohmann::json j;
  j["value"] = r.defined ? nlohmann::json(r.value) : nlohmann::json(nullptr);
  j["defined"] = r.defined;
  if (!r.defined) j["reason"] = r.reason;
  j["num_gt"] = r.num_gt;
  j["tp"] = r.num_tp;
  j["fp"] = r.num_fp;
  j["ignored"] = r.num_ignored;
  j["frames_scored"] = r.frames_scored;
  return j;
}

nlohmann::json to_json(const SegIouResult& r) {
  nlohmann::json j;
  j["value"] = r.defined ? nlohmann::json(r.iou) : nlohmann::json(nullptr);
  j["defined"] = r.defined;
  if (!r.defined) j["reason"] = r.reason;
  j["intersection_px"] = r.intersection_px;
  j["union_px"] = r.union_px;
  j["frames"] = r.frames;
  return j;
}

nlohmann::json to_json(const StatsSummary& s) {
  return {{"count", s.count}, {"mean", s.mean}, {"p50", s.p50}, {"p95", s.p95},
          {"p99", s.p99},     {"min", s.min},   {"max", s.max}, {"total", s.total}};
}

nlohmann::json to_json(const EvalArea& a) {
  if (a.radius_m > 0.0) return {{"shape", "disc"}, {"radius_m", a.radius_m}};
  return {{"shape", "rectangle"}, {"half_x_m", a.half_x_m}, {"half_y_m", a.half_y_m}};
}

}  // namespace coopsim::server
