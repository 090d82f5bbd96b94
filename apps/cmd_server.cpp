// `coopsim server`: the scoring server on its own: run store + HTTP API + dashboard.
// Runs until SIGINT/SIGTERM. Ingestion: with --domain ID it listens to the world and
// perception topics of that DDS domain (one run per bridge run, server/dds_ingest.hpp);
// over POST /api/... when --allow-writes is given.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <csignal>

#include <cstdio>
#include <memory>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/server/dds_ingest.hpp"
#include "coopsim/server/http_server.hpp"
#include "coopsim/server/live_scorer_runs.hpp"
#include "stop_signals.hpp"

namespace coopsim::cli {

namespace {

struct ServerArgs {
  std::string http = "127.0.0.1:8080";
  std::string db = "coopsim_runs.db";
  bool allow_writes = false;
  int read_timeout_s = server::HttpOptions{}.read_timeout_s;
  double request_deadline_s = server::HttpOptions{}.request_deadline_s;
  int http_workers = server::HttpOptions{}.workers;
  std::size_t max_body_bytes = server::HttpOptions{}.max_body_bytes;
  // bench_server_live: with the incremental AP an ingest + refresh after 3000 steps of
  // 7 CAVs costs ~44 ms CPU (was ~2 s), so every step by default.
  int ap_every_steps = 1;
  std::optional<std::uint32_t> domain;  // listen to this DDS domain
  std::string domain_tag;
  std::string dds_security;  // a `coopsim pki init` folder: listen as identity `server`
  int step_deadline_ms = 3000;
  double run_idle_s = 10.0;
};

void run_server(const ServerArgs& a) {
  server::HttpOptions options = server::parse_http_address(a.http, "--http");
  options.allow_writes = a.allow_writes;
  options.read_timeout_s = a.read_timeout_s;
  options.request_deadline_s = a.request_deadline_s;
  options.workers = a.http_workers;
  options.max_body_bytes = a.max_body_bytes;
  // Stop signals only set a flag: a signal handler may not call into the HTTP server,
  // and sigwait() is not enough because libraries linked into this binary (torch's
  // thread pools) start threads before main() that would take the signal instead.
  const StopSignals signals;

  server::LiveRuns runs(a.db, a.ap_every_steps);
  server::HttpServer http(runs, options);
  const int port = http.bind();
  std::unique_ptr<server::DdsIngest> dds;
  if (a.domain) {
    server::DdsIngestOptions o;
    o.dds.domain_id = *a.domain;
    o.dds.domain_tag = a.domain_tag;
    if (!a.dds_security.empty()) o.dds.security = {a.dds_security, "server"};
    o.step_deadline_ms = a.step_deadline_ms;
    o.run_idle_s = a.run_idle_s;
    dds = std::make_unique<server::DdsIngest>(runs, o);
    dds->start();
  }
  std::printf("coopsim server: http://%s:%d/ (db %s, writes %s, dds %s)\n", options.host.c_str(),
              port, a.db.c_str(), a.allow_writes ? "allowed" : "off",
              a.domain ? ("domain " + std::to_string(*a.domain) +
                          (a.domain_tag.empty() ? "" : " tag " + a.domain_tag))
                             .c_str()
                       : "off");
  std::fflush(stdout);
  std::atomic<bool> served{false};
  std::thread waiter([&] {
    while (!signals.stopped() && !served.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    http.stop();
  });
  http.serve();
  served = true;  // serve() also returns if the listener fails: let the waiter finish
  waiter.join();
  if (dds) {
    dds->stop();  // scores what is pending and finishes the live run
    const server::DdsIngestStats st = dds->stats();
    std::printf(
        "coopsim server: dds: %llu runs, %llu steps, %llu worlds, %llu perceptions, "
        "%llu late, dropped %llu world + %llu perception samples\n",
        static_cast<unsigned long long>(st.runs), static_cast<unsigned long long>(st.steps),
        static_cast<unsigned long long>(st.worlds), static_cast<unsigned long long>(st.perceptions),
        static_cast<unsigned long long>(st.late_perceptions),
        static_cast<unsigned long long>(st.world_drops.total()),
        static_cast<unsigned long long>(st.perception_drops.total()));
  }
}

}  // namespace

void add_server_command(CLI::App& app) {
  auto args = std::make_shared<ServerArgs>();
  auto* sub = app.add_subcommand("server", "Serve the run store: HTTP JSON API and dashboard");
  sub->add_option("--http", args->http, "HOST:PORT to listen on (port 0: any free port)")
      ->capture_default_str();
  sub->add_option("--db", args->db, "SQLite run store file (created if missing)")
      ->capture_default_str();
  sub->add_flag("--allow-writes", args->allow_writes,
                "Enable the POST endpoints (create runs, ingest steps, finish, resume)");
  sub->add_option("--read-timeout-s", args->read_timeout_s,
                  "Close a connection that sends nothing for this long (idle or half-sent "
                  "requests hold a worker at most this long)")
      ->capture_default_str()
      ->check(CLI::Range(1, 3600));
  sub->add_option("--request-deadline-s", args->request_deadline_s,
                  "Close a connection still open this long after it was accepted, however "
                  "steadily it trickles bytes (one request: receive, handle, answer)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 3600.0));
  sub->add_option("--http-workers", args->http_workers,
                  "Connections served at once (more wait to be accepted)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  sub->add_option("--max-body-bytes", args->max_body_bytes,
                  "Largest POST body; a larger one is refused with 413 before it is read")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t(1024), std::size_t(1) << 30));
  sub->add_option("--ap-every", args->ap_every_steps,
                  "Refresh the live AP/bucket rows every N steps (a refresh merges the new "
                  "predictions and walks each touched bucket once; finish and resume are "
                  "always exact)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  sub->add_option("--domain", args->domain,
                  "Listen to the world and perception topics of this DDS domain (0..232): "
                  "one stored run per bridge run")
      ->check(CLI::Range(0, 232));
  sub->add_option("--domain-tag", args->domain_tag,
                  "DDS discovery tag of the run to listen to (as `coopsim run --domain-tag`)");
  sub->add_option("--dds-security", args->dds_security,
                  "DDS Security with a `coopsim pki init` folder (identity server: reads the "
                  "run's topics, publishes nothing)")
      ->needs(sub->get_option("--domain"));
  sub->add_option("--step-deadline-ms", args->step_deadline_ms,
                  "Score a step with the perceptions that came this long after its world")
      ->capture_default_str()
      ->check(CLI::Range(1, 600000));
  sub->add_option("--run-idle-s", args->run_idle_s,
                  "Finish a DDS run when no world arrived for this long")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 86400.0));
  sub->callback([args] { run_server(*args); });
}

}  // namespace coopsim::cli
