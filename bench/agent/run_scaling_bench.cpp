// Real-time factor and per-stage timings of the embedded run for 1, 2, 4, 8, 16 CAVs on
// the default scenario (core, two threads), side by side in one run:
//   bench_run_scaling [--steps N] [--scenario FILE] [--cavs 1,2,4,8,16] [--azimuth-steps N]
//                     [--weights FILE]
// The manifest names 5 CAV ids; RunConfig::cavs ("first N departing vehicles", as
// `coopsim run --cavs N`) overrides that, and urban_grid departs 20 vehicles within
// its first 2.1 s, so 16 CAVs are all present from step ~21. The `seen` column says how
// many CAVs the run really had. Stage columns are means per agent and step (ms); the
// first ~20 steps (CAVs departing) are part of every run alike. Wall time on a shared
// machine is noisy: compare the rows of one invocation, not across days.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "coopsim/jobs/run.hpp"

int main(int argc, char** argv) {
  coopsim::agent::RunConfig base;
  base.scenario = std::string(COOPSIM_SOURCE_DIR) + "/scenarios/urban_grid/scenario.yaml";
  base.steps = 60;
  base.threads = 2;
  base.png_frames = 0;
  base.progress = false;
  base.domain_id = 160;
  base.domain_tag = "coopsim-agent-bench";
  std::vector<int> cav_counts = {1, 2, 4, 8, 16};
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--steps")
      base.steps = std::atoi(v.c_str());
    else if (k == "--scenario")
      base.scenario = v;
    else if (k == "--azimuth-steps")
      base.azimuth_steps = std::atoi(v.c_str());
    else if (k == "--weights")
      base.weights = v;
    else if (k == "--threads")
      base.threads = std::atoi(v.c_str());
    else if (k == "--cavs") {
      cav_counts.clear();
      std::stringstream ss(v);
      for (std::string t; std::getline(ss, t, ',');) cav_counts.push_back(std::atoi(t.c_str()));
    } else {
      std::fprintf(stderr, "unknown option %s\n", k.c_str());
      return 2;
    }
  }
  std::printf("%5s %5s %6s %8s %9s %9s %9s %9s %9s %9s %9s %9s %8s\n", "cavs", "seen", "steps",
              "rtf", "step_ms", "raycast", "bev", "encode", "compress", "gather", "fuse", "heads",
              "KB/msg");
  for (int n : cav_counts) {
    coopsim::agent::RunConfig c = base;
    c.cavs = n;
    c.out_dir = "/tmp/coopsim_bench_run_" + std::to_string(n);
    const nlohmann::json s = coopsim::jobs::run_embedded(c);
    const auto& st = s["mean_agent_stage_ms"];
    auto g = [&](const char* k) { return st.contains(k) ? st[k].get<double>() : 0.0; };
    std::printf("%5d %5u %6d %8.3f %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %9.1f %8.1f\n", n,
                s["cavs_seen"].get<unsigned>(), s["steps"].get<int>(),
                s["real_time_factor"].get<double>(), s["mean_step_ms"].get<double>(),
                s["mean_raycast_all_ms"].get<double>(), g("bev_ms"), g("encode_ms"),
                g("compress_ms"), g("gather_ms"), g("fuse_ms") + g("decompress_warp_ms"),
                g("heads_ms") + g("nms_ms"),
                s["messages"]["bytes_per_message_mean"].get<double>() / 1024.0);
    std::fflush(stdout);
  }
  return 0;
}
