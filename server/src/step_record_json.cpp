// StepRecord <-> JSON. Strict: a missing or mistyped key is an Error naming it, so a
// malformed POST is rejected (400) rather than scored as zeros.
#include <nlohmann/json.hpp>

#include <cmath>

#include "coopsim/common/error.hpp"
#include "coopsim/server/step_record.hpp"

namespace coopsim::server {

using nlohmann::json;

const char* outage_window_name(OutageWindow w) {
  switch (w) {
    case OutageWindow::kBefore:
      return "before";
    case OutageWindow::kDuring:
      return "during";
    case OutageWindow::kAfter:
      return "after";
    default:
      return "none";
  }
}

OutageWindow parse_outage_window(const std::string& name) {
  if (name == "none") return OutageWindow::kNone;
  if (name == "before") return OutageWindow::kBefore;
  if (name == "during") return OutageWindow::kDuring;
  if (name == "after") return OutageWindow::kAfter;
  throw Error("outage", "unknown outage window '" + name + "' (none, before, during, after)");
}

namespace {

json box_json(const BevBox& b) {
  return json::array({b.x_m, b.y_m, b.z_m, b.length_m, b.width_m, b.height_m, b.yaw_rad, b.score});
}

BevBox box_from(const json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 8)
    throw Error(where, "a box is [x, y, z, l, w, h, yaw, score] (8 numbers)");
  double v[8];
  for (int i = 0; i < 8; ++i) {
    if (!j[i].is_number())
      throw Error(where, "box value " + std::to_string(i) + " is not a number");
    v[i] = j[i].get<double>();
    if (!std::isfinite(v[i])) throw Error(where, "box value is not finite");
  }
  return BevBox{v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]};
}

template <typename T>
T get(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key))
    throw Error(where, std::string("missing key '") + key + "'");
  try {
    return j.at(key).get<T>();
  } catch (const json::exception&) {
    throw Error(where, std::string("key '") + key + "' has the wrong type");
  }
}

template <typename T>
T get_or(const json& j, const char* key, T fallback, const std::string& where) {
  return j.contains(key) ? get<T>(j, key, where) : fallback;
}

}  // namespace

std::string step_record_to_json(const StepRecord& r) {
  json cavs = json::array();
  for (const auto& c : r.cavs) {
    json gt = json::array(), boxes = json::array();
    for (const auto& g : c.gt) {
      json b = box_json(g.box);
      b.push_back(g.visible);
      gt.push_back(b);
    }
    for (const auto& b : c.boxes) boxes.push_back(box_json(b));
    json sent = json::array();
    for (const auto& m : c.sent) sent.push_back(json::array({m.to, m.bytes}));
    const auto& k = c.condition;
    json jc = {{"cav_id", c.cav_id},
               {"pose", {c.pose.x_m, c.pose.y_m, c.pose.yaw_rad}},
               {"gt", gt},
               {"boxes", boxes},
               {"partners_used", c.partners_used},
               {"condition",
                {{"partners_heard", k.partners_heard},
                 {"loss_rate_configured", k.loss_rate_configured},
                 {"loss_rate_observed", k.loss_rate_observed},
                 {"latency_steps", k.latency_steps},
                 {"mean_partner_distance_m", k.mean_partner_distance_m},
                 {"outage", outage_window_name(k.outage)}}},
               {"bytes_in", c.bytes_in},
               {"bytes_out", c.bytes_out},
               {"sent", sent},
               {"drops", c.drops},
               {"timings_ms", c.timings_ms}};
    if (c.has_seg)
      jc["seg"] = {{"intersection_px", c.seg.intersection_px}, {"union_px", c.seg.union_px}};
    cavs.push_back(jc);
  }
  json j = {
      {"step", r.step},
      {"sim_time_s", r.sim_time_s},
      {"wall_time_s", r.wall_time_s},
      {"step_s", r.step_s},
      {"cavs", cavs},
      {"safety",
       {{"collisions", r.safety.collisions},
        {"hard_brakes", r.safety.hard_brakes},
        // JSON has no infinity: null means "no conflict this step".
        {"min_ttc_s", std::isfinite(r.safety.min_ttc_s) ? json(r.safety.min_ttc_s) : json()}}}};
  return j.dump();
}

StepRecord step_record_from_json(const std::string& text, const std::string& where) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    throw Error(where, std::string("not JSON: ") + e.what());
  }
  StepRecord r;
  r.step = get<std::int64_t>(j, "step", where);
  if (r.step < 0) throw Error(where, "step must be >= 0");
  r.sim_time_s = get_or<double>(j, "sim_time_s", 0.0, where);
  r.wall_time_s = get_or<double>(j, "wall_time_s", 0.0, where);
  r.step_s = get_or<double>(j, "step_s", 0.1, where);
  if (!(r.step_s > 0)) throw Error(where, "step_s must be > 0");
  const json cavs = get<json>(j, "cavs", where);
  if (!cavs.is_array()) throw Error(where, "'cavs' must be an array");
  for (std::size_t i = 0; i < cavs.size(); ++i) {
    const std::string w = where + ": cavs[" + std::to_string(i) + "]";
    const json& jc = cavs[i];
    CavStep c;
    c.cav_id = get<std::string>(jc, "cav_id", w);
    const auto pose = get_or<std::vector<double>>(jc, "pose", {0, 0, 0}, w);
    if (pose.size() != 3) throw Error(w, "pose is [x_m, y_m, yaw_rad]");
    c.pose.x_m = pose[0], c.pose.y_m = pose[1], c.pose.yaw_rad = pose[2];
    for (const auto& g : get_or<json>(jc, "gt", json::array(), w)) {
      if (!g.is_array() || g.size() != 9 || !g[8].is_boolean())
        throw Error(w + ": gt", "a gt box is [x, y, z, l, w, h, yaw, score, visible]");
      json b = g;
      b.erase(8);
      c.gt.push_back(GtBox{box_from(b, w + ": gt"), g[8].get<bool>()});
    }
    for (const auto& b : get_or<json>(jc, "boxes", json::array(), w))
      c.boxes.push_back(box_from(b, w + ": boxes"));
    c.partners_used = get_or<std::vector<std::string>>(jc, "partners_used", {}, w);
    if (jc.contains("condition")) {
      const json& k = jc["condition"];
      const std::string wk = w + ": condition";
      auto& d = c.condition;
      d.partners_heard = get_or<int>(k, "partners_heard", 0, wk);
      d.loss_rate_configured = get_or<double>(k, "loss_rate_configured", 0.0, wk);
      d.loss_rate_observed = get_or<double>(k, "loss_rate_observed", 0.0, wk);
      d.latency_steps = get_or<int>(k, "latency_steps", 0, wk);
      d.mean_partner_distance_m = get_or<double>(k, "mean_partner_distance_m", 0.0, wk);
      d.outage = parse_outage_window(get_or<std::string>(k, "outage", "none", wk));
      if (d.partners_heard < 0 || d.latency_steps < 0) throw Error(wk, "counts must be >= 0");
      for (double rate : {d.loss_rate_configured, d.loss_rate_observed})
        if (!(rate >= 0.0 && rate <= 1.0)) throw Error(wk, "loss rates must lie in [0, 1]");
    }
    c.bytes_in = get_or<std::uint64_t>(jc, "bytes_in", 0, w);
    c.bytes_out = get_or<std::uint64_t>(jc, "bytes_out", 0, w);
    for (const auto& m : get_or<json>(jc, "sent", json::array(), w)) {
      if (!m.is_array() || m.size() != 2 || !m[0].is_string() || !m[1].is_number_unsigned())
        throw Error(w + ": sent", "a sent message is [\"to\", bytes]");
      c.sent.push_back(WireMessage{m[0].get<std::string>(), m[1].get<std::uint64_t>()});
    }
    c.drops = get_or<std::map<std::string, std::uint64_t>>(jc, "drops", {}, w);
    c.timings_ms = get_or<std::map<std::string, double>>(jc, "timings_ms", {}, w);
    if (jc.contains("seg")) {
      c.has_seg = true;
      c.seg.intersection_px = get<std::array<std::uint64_t, 3>>(jc["seg"], "intersection_px", w);
      c.seg.union_px = get<std::array<std::uint64_t, 3>>(jc["seg"], "union_px", w);
    }
    r.cavs.push_back(std::move(c));
  }
  const json s = get_or<json>(j, "safety", json::object(), where);
  r.safety.collisions = get_or<int>(s, "collisions", 0, where + ": safety");
  r.safety.hard_brakes = get_or<int>(s, "hard_brakes", 0, where + ": safety");
  if (s.contains("min_ttc_s") && !s["min_ttc_s"].is_null())
    r.safety.min_ttc_s = get<double>(s, "min_ttc_s", where + ": safety");
  return r;
}

}  // namespace coopsim::server
