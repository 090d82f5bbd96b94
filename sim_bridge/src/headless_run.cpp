#include "coopsim/sim_bridge/headless_run.hpp"

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "coopsim/common/error.hpp"
#include "coopsim/common/output_dir.hpp"
#include "coopsim/common/progress.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "coopsim/sim_bridge/sim_bridge.hpp"
#include "coopsim/sim_bridge/trace_writer.hpp"
#include "coopsim/sim_bridge/traci_error.hpp"

namespace coopsim::sim_bridge {

namespace {

// CPU seconds (user + sys) of this process, or of its reaped children (SUMO).
double cpu_s(int who) {
  rusage u{};
  getrusage(who, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void write_summary(const std::string& out_dir, const nlohmann::json& summary) {
  if (out_dir.empty()) return;
  const std::string path = (std::filesystem::path(out_dir) / "summary.json").string();
  std::ofstream f(path);
  f << summary.dump(2) << "\n";
  if (!f) throw Error(path, "cannot write the summary");
}

SimBridgeOptions bridge_options(const BridgeOnlyConfig& c, const std::atomic<bool>* stop) {
  SimBridgeOptions o;
  o.set_connection(c.sumo);
  o.stop = stop;  // a stop also ends a wait on a SUMO that does not answer
  o.seed = c.seed;
  o.step_length_s = c.step_length_s;
  o.cav_count = c.cavs;
  o.cav_rate = c.cav_rate;
  o.client_order = c.client_order;
  o.closed_loop = c.closed_loop;
  o.static_attributes_once = !c.subscribe_static;
  if (!c.out_dir.empty()) o.log_path = (std::filesystem::path(c.out_dir) / "sumo.log").string();
  return o;
}

}  // namespace

nlohmann::json run_bridge_only(const BridgeOnlyConfig& c, const std::atomic<bool>* stop) {
  const ScenarioManifest manifest = load_scenario(c.scenario);
  const int steps = c.steps.value_or(manifest.duration_steps);
  if (steps <= 0) throw UsageError("--steps", "must be > 0");
  if (!c.out_dir.empty()) create_output_dir(c.out_dir);
  SimBridge bridge(manifest, bridge_options(c, stop));
  std::unique_ptr<TraceWriter> trace;
  if (!c.trace.empty()) trace = std::make_unique<TraceWriter>(c.trace);

  ProgressLine progress("bridge", static_cast<std::uint64_t>(steps), "steps");
  std::string error;
  int done = 0;
  try {
    while (done < steps && !(stop && stop->load())) {
      const WorldState& w = bridge.step();
      if (bridge.ended()) break;
      ++done;
      if (trace) trace->write(w);
      char extra[96];
      std::snprintf(extra, sizeof extra, "t=%.1fs vehicles=%zu", w.sim_time_s, w.vehicles.size());
      if (c.progress) progress.update(static_cast<std::uint64_t>(done), extra);
    }
  } catch (const Interrupted&) {
    // A stop signal while SUMO had not answered: interrupted (below), not failed.
  } catch (const Error& e) {
    error = e.what();
  }
  const double wall_s = progress.elapsed_s();
  if (c.progress) progress.finish();
  const BridgeStats s = bridge.stats();
  nlohmann::json summary = {
      {"scenario", manifest.name},
      {"steps", done},
      {"sim_time_s", bridge.world().sim_time_s},
      {"vehicles_seen", s.vehicles_seen},
      {"max_concurrent", s.max_concurrent},
      {"collisions", s.collisions},
      {"cavs", s.cavs},
      {"wall_s", wall_s},
      {"steps_per_s", wall_s > 0.0 ? done / wall_s : 0.0},
      {"traci_time_s", s.traci_time_s},
      {"ended_by_sumo", bridge.ended()},
      {"interrupted", stop && stop->load()},
      {"sumo_log", bridge.log_path()},
      {"sumo_transport", to_string(bridge.transport())},
  };
  if (!error.empty()) summary["error"] = error;
  bridge.close();  // reaps SUMO, so its CPU time is counted below
  // Where the time goes: our client versus SUMO (which includes its server work).
  summary["coopsim_cpu_s"] = cpu_s(RUSAGE_SELF);
  summary["sumo_cpu_s"] = cpu_s(RUSAGE_CHILDREN);
  write_summary(c.out_dir, summary);
  if (!error.empty()) throw Error("", error);
  return summary;
}

}  // namespace coopsim::sim_bridge
