// Benchmark-night routes (bench_history.hpp), read-only like every GET:
//   GET /api/bench                       {"benchmark_tables", "matrices": [...]}
//   GET /api/bench/<matrix>?machine=FP   the trend: nights and per (metric, cell) series;
//                                        404 when the matrix has no night (or the store
//                                        no bench tables), 400 for a malformed FP
//   GET /bench[?matrix=M[&machine=FP]]   the page: matrices, or one matrix's trend plots
#include <nlohmann/json.hpp>

#include "bench_page.hpp"
#include "coopsim/server/bench_history.hpp"
#include "http_routes.hpp"

namespace coopsim::server {

namespace {

using nlohmann::json;

// The machine= parameter: empty or hex digits; false (400 sent) otherwise.
bool machine_param(const httplib::Request& req, httplib::Response& res, std::string& out) {
  out = req.has_param("machine") ? req.get_param_value("machine") : "";
  if (out.size() <= 64 && out.find_first_not_of("0123456789abcdef") == std::string::npos)
    return true;
  send_error(res, 400, "query parameter 'machine' must be a machine fingerprint (hex digits)");
  return false;
}

json to_json(const BenchNightInfo& n) {
  const json machine = json::parse(n.machine_json, nullptr, false);
  return {{"id", n.id},
          {"matrix", n.matrix},
          {"matrix_hash", n.matrix_hash},
          {"git_commit", n.git_commit},
          {"machine_fingerprint", n.machine_fingerprint},
          {"machine", machine.is_discarded() ? json() : machine},
          {"shard", n.shard},
          {"started_at", n.started_at},
          {"ended_at", n.ended_at},
          {"status", n.status},
          {"cells_done", n.cells_done},
          {"cells_failed", n.cells_failed}};
}

json to_json(const BenchTrend& t) {
  json nights = json::array(), series = json::array();
  for (const BenchNightInfo& n : t.nights) nights.push_back(to_json(n));
  for (const BenchSeries& s : t.series) {
    json points = json::array();
    for (const BenchPoint& p : s.points)
      points.push_back({{"night_id", p.night_id},
                        {"value", p.value},
                        {"lo", p.lo},
                        {"hi", p.hi},
                        {"reps", p.reps}});
    series.push_back({{"cell_key", s.cell_key}, {"metric", s.metric}, {"points", points}});
  }
  return {{"matrix", t.matrix},
          {"machine_fingerprint", t.machine_fingerprint},
          {"nights", nights},
          {"metrics", t.metrics()},
          {"series", series}};
}

}  // namespace

void install_bench_routes(httplib::Server& http, LiveRuns& runs) {
  http.Get("/api/bench", [&runs](const httplib::Request&, httplib::Response& res) {
    const BenchHistory h(runs.db_path());
    json list = json::array();
    for (const BenchMatrixInfo& m : h.matrices())
      list.push_back({{"matrix", m.matrix},
                      {"nights", m.nights},
                      {"machine_fingerprints", m.machine_fingerprints},
                      {"last_started_at", m.last_started_at}});
    send_json(res, 200, json{{"benchmark_tables", h.has_tables()}, {"matrices", list}}.dump());
  });
  http.Get(R"(/api/bench/([^/]+))", [&runs](const httplib::Request& req, httplib::Response& res) {
    std::string machine;
    if (!machine_param(req, res, machine)) return;
    const BenchHistory h(runs.db_path());
    const std::string matrix = req.matches[1];
    const BenchTrend t = h.trend(matrix, machine);
    if (t.nights.empty())
      return send_error(res, 404,
                        h.has_tables() ? "no benchmark night of matrix '" + matrix + "'" +
                                             (machine.empty() ? "" : " on machine " + machine)
                                       : "no benchmark nights in this store");
    send_json(res, 200, to_json(t).dump());
  });
  http.Get("/bench", [&runs](const httplib::Request& req, httplib::Response& res) {
    std::string machine;
    if (!machine_param(req, res, machine)) return;
    const std::string matrix = req.has_param("matrix") ? req.get_param_value("matrix") : "";
    res.set_content(bench_page_html(BenchHistory(runs.db_path()), matrix, machine),
                    "text/html; charset=utf-8");
  });
}

}  // namespace coopsim::server
