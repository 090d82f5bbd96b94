#pragma once
// The HTTP API and dashboard over a LiveRuns core (cpp-httplib kept out of this header).
//
//   GET  /                              the dashboard (HTML+JS+CSS in the binary)
//   GET  /api/runs                      {"runs": [run, ...]} newest first
//   GET  /api/runs/<id>                 run: scenario, method, status, steps, totals, and
//                                       ap50/ap70 (+ _defined, num_gt) of its all/all row
//   GET  /api/runs/<id>/metrics?from=&to=   {"run_id", "metrics": [step rows]}
//   GET  /api/runs/<id>/buckets         {"run_id", "buckets": {dimension: [rows]}}
//   GET  /api/runs/<id>/frame.png       the latest BEV frame (GT vs predicted, first CAV)
//   GET  /api/bench                     {"benchmark_tables", "matrices": [...]}
//   GET  /api/bench/<matrix>?machine=FP the matrix's nights and per (metric, cell) trend
//                                       series (bench_history.hpp); 404 without nights
//   GET  /bench[?matrix=M&machine=FP]   benchmark nights page: matrices, trend SVG plots
// only with allow_writes (otherwise 403):
//   POST /api/runs                      {scenario, method, config, git_commit} -> 201 {"id"}
//                                       (http_run_fields.hpp: known methods, bounded names)
//   POST /api/runs/<id>/resume          -> {"id", "last_step"} (empty body)
//   POST /api/runs/<id>/steps           a StepRecord (step_record.hpp JSON) -> step row
//   POST /api/runs/<id>/finish          {"status": "done"|"failed"|"interrupted"} (optional)
// Every POST must carry Content-Length (else 400 at once, instead of reading until the
// read timeout); a body over max_body_bytes is 413 before it is read. A connection still
// open request_deadline_s after it was accepted is closed.
// Errors are {"error": "..."} with 400 (malformed id, query or body), 403 (writes off),
// 404 (unknown run or path), 409 (run not live / step not increasing), 413 (body too
// large), 500 (store). Reads open their own store connection per request (WAL: they
// never block a write).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "coopsim/server/live_scorer_runs.hpp"

namespace coopsim::server {

struct HttpOptions {
  std::string host = "127.0.0.1";  // loopback unless asked otherwise
  int port = 8080;                 // 0 picks a free port (tests)
  bool allow_writes = false;
  // A connection that sends nothing for this long (idle, half-open, a partial request)
  // is closed, so it holds a worker for at most this long (whole seconds: httplib's
  // wait for a request's first byte counts in seconds).
  int read_timeout_s = 5;
  // The longest a connection (one request: receiving, handling, answering) may take in
  // all, however steadily it trickles bytes; then it is closed (http_deadline.hpp).
  double request_deadline_s = 10.0;
  // Connections served at once; more wait in the accept queue. Above the dashboard's
  // and a few clients' needs, so some idle sockets do not starve the API.
  int workers = 16;
  std::size_t max_body_bytes = std::size_t(1) << 20;  // POST bodies above: 413
};

// "HOST:PORT" (PORT 0..65535) -> options; UsageError naming `where` otherwise.
HttpOptions parse_http_address(const std::string& text, const std::string& where);

class HttpServer {
 public:
  HttpServer(LiveRuns& runs, HttpOptions options);
  ~HttpServer();  // stops and joins
  HttpServer(const HttpServer&) = delete;
  HttpServer& operator=(const HttpServer&) = delete;

  // Binds the socket exclusively (a port another process listens on is an Error naming
  // host:port, never a shared port) and returns the port.
  int bind();
  void serve();             // blocks until stop()
  void start_background();  // serve() on a thread
  void stop();
  int port() const { return port_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int port_ = -1;
  std::thread thread_;
};

}  // namespace coopsim::server
