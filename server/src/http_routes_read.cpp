// GET routes: they read the store through their own connection per request.
#include <nlohmann/json.hpp>

#include <limits>

#include "coopsim/server/run_store.hpp"
#include "dashboard.hpp"
#include "http_json.hpp"
#include "http_routes.hpp"
#include "live_scorer_png.hpp"

namespace coopsim::server {

namespace {

using nlohmann::json;

// A query parameter as a non-negative integer; absent -> fallback. False: 400 sent.
bool query_step(const httplib::Request& req, httplib::Response& res, const char* key,
                std::int64_t fallback, std::int64_t& out) {
  if (!req.has_param(key)) {
    out = fallback;
    return true;
  }
  const std::string v = req.get_param_value(key);
  if (v.empty() || v.size() > 18 || v.find_first_not_of("0123456789") != std::string::npos) {
    send_error(res, 400,
               std::string("query parameter '") + key +
                   "' must be a non-negative integer step, got '" + v + "'");
    return false;
  }
  out = std::stoll(v);
  return true;
}

// Opens a read connection and checks the run exists; false: 404 sent.
bool find_run(LiveRuns& runs, std::int64_t id, httplib::Response& res,
              std::unique_ptr<RunStore>& store) {
  store = std::make_unique<RunStore>(runs.db_path());
  if (store->run(id)) return true;
  send_error(res, 404, "unknown run id " + std::to_string(id));
  return false;
}

}  // namespace

void install_read_routes(httplib::Server& http, LiveRuns& runs) {
  http.Get("/", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(dashboard_html(), "text/html; charset=utf-8");
  });
  http.Get("/api/runs", [&runs](const httplib::Request&, httplib::Response& res) {
    RunStore store(runs.db_path());
    json list = json::array();
    for (const RunInfo& r : store.runs()) {
      json j = to_json(r);
      j["live"] = runs.is_live(r.id);
      list.push_back(j);
    }
    send_json(res, 200, json{{"runs", list}}.dump());
  });
  http.Get(R"(/api/runs/([^/]+))", [&runs](const httplib::Request& req, httplib::Response& res) {
    std::int64_t id = 0;
    std::unique_ptr<RunStore> store;
    if (!parse_run_id(req.matches[1], res, id) || !find_run(runs, id, res, store)) return;
    json j = to_json(*store->run(id));
    j["live"] = runs.is_live(id);
    // The run's headline scores: its all/all bucket row (as of the last refresh).
    for (const BucketMetrics& b : store->buckets(id)) {
      if (b.key.dimension != "all") continue;
      j["ap50"] = b.ap50, j["ap70"] = b.ap70;
      j["ap50_defined"] = b.ap50_defined, j["ap70_defined"] = b.ap70_defined;
      j["num_gt"] = b.num_gt;
      j["cav_steps"] = b.cav_steps;
    }
    send_json(res, 200, j.dump());
  });
  http.Get(R"(/api/runs/([^/]+)/metrics)",
           [&runs](const httplib::Request& req, httplib::Response& res) {
             std::int64_t id = 0, from = 0, to = 0;
             if (!parse_run_id(req.matches[1], res, id)) return;
             if (!query_step(req, res, "from", 0, from)) return;
             if (!query_step(req, res, "to", std::numeric_limits<std::int64_t>::max(), to)) return;
             if (from > to) return send_error(res, 400, "query parameter 'from' is after 'to'");
             std::unique_ptr<RunStore> store;
             if (!find_run(runs, id, res, store)) return;
             json rows = json::array();
             for (const StepMetrics& m : store->metrics(id, from, to)) rows.push_back(to_json(m));
             send_json(res, 200, json{{"run_id", id}, {"metrics", rows}}.dump());
           });
  http.Get(R"(/api/runs/([^/]+)/buckets)",
           [&runs](const httplib::Request& req, httplib::Response& res) {
             std::int64_t id = 0;
             std::unique_ptr<RunStore> store;
             if (!parse_run_id(req.matches[1], res, id) || !find_run(runs, id, res, store)) return;
             json tables = json::object();
             for (const BucketMetrics& b : store->buckets(id))
               tables[b.key.dimension].push_back(to_json(b));
             send_json(res, 200, json{{"run_id", id}, {"buckets", tables}}.dump());
           });
  http.Get(R"(/api/runs/([^/]+)/frame\.png)",
           [&runs](const httplib::Request& req, httplib::Response& res) {
             std::int64_t id = 0;
             std::unique_ptr<RunStore> store;
             if (!parse_run_id(req.matches[1], res, id) || !find_run(runs, id, res, store)) return;
             std::string png = runs.latest_frame_png(id);
             if (png.empty()) png = render_stored_frame_png(*store, id);
             if (png.empty())
               return send_error(res, 404, "run " + std::to_string(id) + " has no step yet");
             res.set_header("Cache-Control", "no-store");
             res.set_content(png, "image/png");
           });
}

}  // namespace coopsim::server
