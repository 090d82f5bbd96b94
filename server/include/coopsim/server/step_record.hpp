#pragma once
// The server's transport-free ingestion API: one StepRecord per simulation step, plain
// structs only. The DDS adapter (comm/ topics coopsim_world + coopsim_perception) and
// the HTTP POST endpoint both convert into these; the scorer never sees a transport.
//
// Frames: every box of a CavStep (gt and predicted) is in THAT CAV's ego lidar frame
// (x forward, y left), the frame DetectionAccumulator matches in. The world-frame pose
// of the CAV is carried only for the BEV picture and distance checks.
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "coopsim/common/bev_box.hpp"
#include "coopsim/common/geometry.hpp"
#include "coopsim/server/ap_accumulator.hpp"

namespace coopsim::server {

// Where a step lies relative to the scheduled outage window of its run.
enum class OutageWindow { kNone = 0, kBefore = 1, kDuring = 2, kAfter = 3 };
const char* outage_window_name(OutageWindow w);
OutageWindow parse_outage_window(const std::string& name);  // Error on unknown names

// The connectivity a CAV experienced in one step.
struct ConnectivityCondition {
  int partners_heard = 0;                // partners whose features arrived this step
  double loss_rate_configured = 0.0;     // [0, 1]
  double loss_rate_observed = 0.0;       // [0, 1], lost / expected messages
  int latency_steps = 0;                 // configured delivery delay
  double mean_partner_distance_m = 0.0;  // 0 when no partner was heard
  OutageWindow outage = OutageWindow::kNone;
};

// Segmentation as counts (the agent keeps its masks): |pred AND gt| and |pred OR gt|
// per class in SegClass order (vehicle, road, lane).
struct SegCounts {
  std::array<std::uint64_t, 3> intersection_px{}, union_px{};
};

// One message as sent on the wire to partner `to` (the link is "<cav_id>-><to>").
struct WireMessage {
  std::string to;
  std::uint64_t bytes = 0;
};

struct CavStep {
  std::string cav_id;
  Pose pose;                  // world frame
  std::vector<GtBox> gt;      // ego frame
  std::vector<BevBox> boxes;  // ego frame, with scores
  bool has_seg = false;
  SegCounts seg;
  std::vector<std::string> partners_used;
  ConnectivityCondition condition;
  std::uint64_t bytes_in = 0, bytes_out = 0;
  std::vector<WireMessage> sent;               // each message this CAV sent this step
  std::map<std::string, std::uint64_t> drops;  // reason -> messages dropped this step
  std::map<std::string, double> timings_ms;    // stage -> ms this step
};

struct SafetyStep {
  int collisions = 0;
  double min_ttc_s = std::numeric_limits<double>::infinity();  // inf: no conflict
  int hard_brakes = 0;
};

struct StepRecord {
  std::int64_t step = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;  // wall seconds this step took (real-time factor = step_s / this)
  double step_s = 0.1;
  std::vector<CavStep> cavs;
  SafetyStep safety;
};

// JSON text <-> StepRecord (the HTTP ingestion format and the store's replay log).
// from_json throws coopsim::Error naming `where` and the offending key.
std::string step_record_to_json(const StepRecord& r);
StepRecord step_record_from_json(const std::string& text, const std::string& where);

}  // namespace coopsim::server
