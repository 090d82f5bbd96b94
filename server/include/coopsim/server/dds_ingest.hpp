#pragma once
// The server's DDS adapter: it listens to coopsim_world and coopsim_perception of one
// domain and feeds LiveRuns one StepRecord per simulation step (`coopsim server
// --domain`). This is the one place where the server sees comm/ types (server -> comm,
// never torch or Embree).
//
//   step:   the world of step s plus the perception of every CAV of that world; a step
//           whose perceptions are not all there `step_deadline_ms` after its world is
//           scored with those that came (a dead agent cannot stall the record).
//           Perceptions of a step already scored are counted as late, not scored.
//   run:    a new world stream is a new run: the first world, a step that does not
//           increase, or other run fields (scenario, method, seed on the world topic).
//           A run with no world for `run_idle_s` is finished ("done"); stop() finishes
//           the live run too.
//   bad samples: comm's Inbox validation drops and counts them (stats()); the adapter
//           never throws on what arrives. A store failure is logged and ends that run.
//
// Ground truth is the world's vehicles in each CAV's sensor frame (PerceptionMsg::
// sensor_pose); a vehicle counts as visible when any CAV of the step reported it in
// visible_ids: the rule of the embedded run's scorer. Segmentation needs the static
// world's masks, which are not on the wire: DDS-ingested steps carry no seg counts.
#include <cstdint>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "coopsim/comm/messages.hpp"
#include "coopsim/comm/participant.hpp"
#include "coopsim/comm/validation.hpp"
#include "coopsim/server/live_scorer_runs.hpp"
#include "coopsim/server/step_record.hpp"

namespace coopsim::server {

// One step's world and its CAVs' perception -> StepRecord (no transport; the embedded
// run calls it too). CAVs in agent-id order (the order the embedded scorer adds
// frames in, so ties in AP sort alike). Each CAV's GT is the scene rule
// (ground_truth.hpp scene_visible_ids over the messages' visible_ids and
// partners_used). Perceptions of agents that are not in the world are skipped.
// step_s / wall_time_s are the caller's (0.1 / 0 here).
StepRecord assemble_step(const comm::WorldMsg& world,
                         const std::vector<comm::PerceptionMsg>& perceptions);

// The run fields of a world sample as a RunInfo (config_json carries the seed).
RunInfo run_info_of(const comm::WorldMsg& world, const std::string& source);

struct DdsIngestOptions {
  comm::ParticipantConfig dds;
  int step_deadline_ms = 3000;
  double run_idle_s = 10.0;
};

struct DdsIngestStats {
  std::uint64_t worlds = 0, perceptions = 0, steps = 0, runs = 0;
  std::uint64_t late_perceptions = 0;  // for a step already scored
  comm::DropCounters world_drops, perception_drops;
  std::int64_t run_id = -1;  // the live run, -1 when none
};

class DdsIngest {
 public:
  DdsIngest(LiveRuns& runs, DdsIngestOptions options);  // joins the domain
  ~DdsIngest();                                         // stop()
  DdsIngest(const DdsIngest&) = delete;
  DdsIngest& operator=(const DdsIngest&) = delete;

  void start();  // the listening thread
  void stop();   // scores what is pending, finishes the live run, joins
  DdsIngestStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace coopsim::server
