// POST routes: state changes, only when the server runs with --allow-writes.
#include <nlohmann/json.hpp>

#include "coopsim/common/error.hpp"
#include "coopsim/server/run_store.hpp"
#include "http_json.hpp"
#include "http_routes.hpp"
#include "http_run_fields.hpp"

namespace coopsim::server {

namespace {

using nlohmann::json;

bool writes_allowed(bool allow, httplib::Response& res) {
  if (!allow) send_error(res, 403, "writes are disabled: start the server with --allow-writes");
  return allow;
}

// The run must exist (404) and be live (409).
bool live_run(LiveRuns& runs, std::int64_t id, httplib::Response& res) {
  if (!RunStore(runs.db_path()).run(id)) {
    send_error(res, 404, "unknown run id " + std::to_string(id));
    return false;
  }
  if (!runs.is_live(id)) {
    send_error(res, 409, "run " + std::to_string(id) + " is not live (POST .../resume first)");
    return false;
  }
  return true;
}

}  // namespace

void install_write_routes(httplib::Server& http, LiveRuns& runs, bool allow) {
  http.Post("/api/runs", [&runs, allow](const httplib::Request& req, httplib::Response& res) {
    if (!writes_allowed(allow, res)) return;
    const json j = json::parse(req.body, nullptr, false);
    if (j.is_discarded() || !j.is_object())
      return send_error(res, 400, "POST /api/runs: body must be a JSON object");
    RunInfo info;
    try {
      info.scenario = j.value("scenario", std::string());
      info.method = j.value("method", std::string());
      info.git_commit = j.value("git_commit", std::string());
      info.config_json = j.value("config", json::object()).dump();
    } catch (const json::exception& e) {
      return send_error(res, 400, std::string("POST /api/runs: ") + e.what());
    }
    if (info.scenario.empty() || info.method.empty())
      return send_error(res, 400, "POST /api/runs: 'scenario' and 'method' are required");
    if (!is_known_method(info.method))
      return send_error(res, 400,
                        "POST /api/runs: unknown method (one of " + known_methods_list() + ")");
    if (const std::string why = scenario_problem(info.scenario); !why.empty())
      return send_error(res, 400, "POST /api/runs: 'scenario' " + why);
    if (const std::string why = git_commit_problem(info.git_commit); !why.empty())
      return send_error(res, 400, "POST /api/runs: 'git_commit' " + why);
    send_json(res, 201, json{{"id", runs.start(info)}}.dump());
  });
  http.Post(R"(/api/runs/([^/]+)/resume)",
            [&runs, allow](const httplib::Request& req, httplib::Response& res) {
              std::int64_t id = 0;
              if (!writes_allowed(allow, res) || !parse_run_id(req.matches[1], res, id)) return;
              if (!RunStore(runs.db_path()).run(id))
                return send_error(res, 404, "unknown run id " + std::to_string(id));
              send_json(res, 200, json{{"id", id}, {"last_step", runs.resume(id)}}.dump());
            });
  http.Post(R"(/api/runs/([^/]+)/steps)", [&runs, allow](const httplib::Request& req,
                                                         httplib::Response& res) {
    std::int64_t id = 0;
    if (!writes_allowed(allow, res) || !parse_run_id(req.matches[1], res, id)) return;
    if (!live_run(runs, id, res)) return;
    StepRecord record;
    try {
      record = step_record_from_json(req.body, "POST /api/runs/" + std::to_string(id) + "/steps");
    } catch (const Error& e) {
      return send_error(res, 400, e.what());
    }
    try {
      send_json(res, 200, to_json(runs.ingest(id, record)).dump());
    } catch (const Error& e) {
      send_error(res, 409, e.what());  // e.g. a step that does not increase
    }
  });
  http.Post(R"(/api/runs/([^/]+)/finish)", [&runs, allow](const httplib::Request& req,
                                                          httplib::Response& res) {
    std::int64_t id = 0;
    if (!writes_allowed(allow, res) || !parse_run_id(req.matches[1], res, id)) return;
    if (!live_run(runs, id, res)) return;
    std::string status = "done";
    if (!req.body.empty()) {
      const json j = json::parse(req.body, nullptr, false);
      if (j.is_discarded() || !j.is_object() || (j.contains("status") && !j["status"].is_string()))
        return send_error(res, 400, "finish: body must be {\"status\": \"...\"}");
      status = j.value("status", status);
      if (!is_finish_status(status))
        return send_error(res, 400, "finish: 'status' must be done, failed or interrupted");
    }
    runs.finish(id, status);
    send_json(res, 200, json{{"id", id}, {"status", status}}.dump());
  });
}

}  // namespace coopsim::server
