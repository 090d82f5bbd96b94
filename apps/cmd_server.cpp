// `coopsim server`: the scoring server on its own: run store + HTTP API + dashboard.
// Runs until SIGINT/SIGTERM. Ingestion is over POST /api/... when --allow-writes is
// given (the DDS adapter is wired by `coopsim run` / a later --domain option).
#include <signal.h>

#include <atomic>
#include <chrono>
#include <csignal>

#include <cstdio>
#include <thread>

#include "commands.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/server/http_server.hpp"
#include "coopsim/server/live_scorer_runs.hpp"

namespace coopsim::cli {

namespace {

struct ServerArgs {
  std::string http = "127.0.0.1:8080";
  std::string db = "coopsim_runs.db";
  bool allow_writes = false;
  int ap_every_steps =
      50;  // bench_server_live: a refresh after 3000 steps of 7 CAVs costs ~1.6 s CPU
};

volatile std::sig_atomic_t g_stop_signal = 0;

void run_server(const ServerArgs& a) {
  server::HttpOptions options = server::parse_http_address(a.http, "--http");
  options.allow_writes = a.allow_writes;
  // Stop signals only set a flag: a signal handler may not call into the HTTP server,
  // and sigwait() is not enough because libraries linked into this binary (torch's
  // thread pools) start threads before main() that would take the signal instead.
  g_stop_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = [](int sig) { g_stop_signal = sig; };
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  server::LiveRuns runs(a.db, a.ap_every_steps);
  server::HttpServer http(runs, options);
  const int port = http.bind();
  std::printf("coopsim server: http://%s:%d/ (db %s, writes %s)\n", options.host.c_str(), port,
              a.db.c_str(), a.allow_writes ? "allowed" : "off");
  std::fflush(stdout);
  std::atomic<bool> served{false};
  std::thread waiter([&] {
    while (g_stop_signal == 0 && !served.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    http.stop();
  });
  http.serve();
  served = true;  // serve() also returns if the listener fails: let the waiter finish
  waiter.join();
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
  sub->add_option("--ap-every", args->ap_every_steps,
                  "Refresh the live AP/bucket rows every N steps (AP re-sorts all predictions "
                  "so far; finish and resume are always exact)")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  sub->callback([args] { run_server(*args); });
}

}  // namespace coopsim::cli
