#pragma once
// Route installation for HttpServer: read routes (GET) and write routes (POST).
#include <httplib.h>

#include "coopsim/server/live_scorer_runs.hpp"

namespace coopsim::server {

void install_read_routes(httplib::Server& http, LiveRuns& runs);
void install_write_routes(httplib::Server& http, LiveRuns& runs, bool allow_writes);
void install_bench_routes(httplib::Server& http, LiveRuns& runs);  // http_routes_bench.cpp

// Shared helpers of both route files.
void send_json(httplib::Response& res, int status, const std::string& body);
void send_error(httplib::Response& res, int status, const std::string& message);
// The run id of /api/runs/<id>...: false (and a 400 sent) when it is not a number.
bool parse_run_id(const std::string& text, httplib::Response& res, std::int64_t& id);

}  // namespace coopsim::server
