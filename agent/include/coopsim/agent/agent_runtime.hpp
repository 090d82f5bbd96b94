#pragma once
// One CAV agent: its model, its DDS endpoints and its connectivity view. A step has
// two phases so that agents of a step can run in parallel without waiting on each
// other inside one worker:
//   publish():     (cloud) -> BEV -> encode + compress -> coopsim_features
//                  (early: coopsim_points; late: own boxes -> coopsim_boxes; none: -)
//   collaborate(): gather partners' messages until every expected sender's arrived or
//                  the deadline -> connectivity model (range, partners, budget, loss,
//                  latency, outages) -> fuse -> heads -> planner -> coopsim_perception,
//                  coopsim_control, coopsim_ready.
// Error model: a received message that fails validation or does not fit the model is
// dropped and counted (never thrown); a failing DDS call or model error is fatal.
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "coopsim/agent/planner.hpp"
#include "coopsim/comm/arrival_latency.hpp"
#include "coopsim/comm/connectivity.hpp"
#include "coopsim/comm/endpoint.hpp"
#include "coopsim/comm/inbox.hpp"
#include "coopsim/core_model/model.hpp"

namespace coopsim::agent {

struct AgentContext {
  core_model::CoreConfig model;
  std::string weights;  // checkpoint or empty
  comm::ConnectivityConfig connectivity;
  std::uint64_t seed = 0;
  PlannerConfig planner;
  BevGrid mask_grid;  // where the segmentation is reported (the scorer's grid)
  int gather_timeout_ms = 1000;
  int torch_threads = 1;
};

struct AgentStepInput {
  std::int64_t step = 0;
  double step_s = 0.1;
  Pose sensor_pose;  // world frame, this step
  double speed_mps = 0.0, target_speed_mps = 13.89, front_offset_m = 2.0;
  VehicleBox own_box;  // world frame: the CAV's own body, never one of its detections
  const PointCloud* cloud = nullptr;
  std::set<std::string> cavs;  // live CAVs of this step (known senders)
  // Vehicles this CAV's own lidar hit: sent with the perception, so a server that only
  // hears the domain applies the scorer's visibility rule (union over the step's CAVs).
  std::vector<std::string> visible_ids;
};

struct LinkRecord {
  std::string sender;
  std::int64_t capture_step = 0;
  comm::LinkOutcome outcome = comm::LinkOutcome::delivered;
  double distance_m = 0.0;
};

struct AgentStepResult {
  std::vector<LinkRecord> links;
  std::vector<std::string> partners_used;
  std::vector<std::pair<Pose, std::string>> partner_poses;  // capture poses used
  std::uint64_t bytes_out = 0, bytes_in = 0, messages_out = 0;
  int expected = 0, arrived = 0;  // partners' messages of this step
  std::vector<double> dds_latency_ms;  // features: arrival - source timestamp, this step
  double sent_ratio = 0.0;        // the sampling ratio actually sent (features)
  bool thinned = false;           // lowered to fit the budget
  std::map<std::string, double> timings_ms;
  comm::DropCounters drops;  // invalid samples, cumulative
  PlannerOutput plan;
  std::vector<BevBox> boxes;
  std::vector<std::uint8_t> seg_labels;
};

void set_torch_threads(int n);  // agent_torch_threads.cpp (keeps ATen out of here)

class CavAgent {
 public:
  CavAgent(std::string id, std::uint32_t index, comm::Participant& dds, const AgentContext& ctx);
  ~CavAgent();
  const std::string& id() const { return id_; }

  // Waits until this agent's outgoing topic (the method's) has at least `readers`
  // matched readers (its own inbox counts); false at the timeout.
  bool wait_for_readers(std::uint32_t readers, int timeout_ms);

  void publish(const AgentStepInput& in);
  AgentStepResult collaborate(const AgentStepInput& in);
  // Before the process exits: waits (until `deadline`) for the bridge's acks of this
  // agent's perception, control and ready, so the last step is not lost on the wire.
  bool flush(std::chrono::steady_clock::time_point deadline);

 private:
  template <class Msg>
  void gather(const AgentStepInput& in, comm::Inbox<Msg>& inbox, std::vector<Msg>& got,
              AgentStepResult& r);

  std::string id_;
  std::uint32_t index_;
  const AgentContext& ctx_;
  core_model::Method method_;
  core_model::CoreModel model_;
  comm::ConnectivityModel links_;
  comm::Writer<comm::FeatureMsg> features_out_;
  comm::Writer<comm::PointsMsg> points_out_;
  comm::Writer<comm::BoxesMsg> boxes_out_;
  comm::Writer<comm::PerceptionMsg> perception_out_;
  comm::Writer<comm::ControlMsg> control_out_;
  comm::Writer<comm::ReadyMsg> ready_out_;
  comm::Inbox<comm::FeatureMsg> features_in_;
  comm::Inbox<comm::PointsMsg> points_in_;
  comm::Inbox<comm::BoxesMsg> boxes_in_;
  comm::ArrivalLatency features_latency_;  // after features_in_: detached before it goes

  // Phase A state for phase B.
  core_model::Encoded encoded_;
  core_model::Perception own_;  // late: single-agent perception
  AgentStepResult pending_;
  // Received payloads waiting for their delivery step (latency), by running id.
  std::uint64_t next_payload_ = 0;
  std::map<std::uint64_t, comm::FeatureMsg> feature_payloads_;
  std::map<std::uint64_t, comm::PointsMsg> point_payloads_;
  std::map<std::uint64_t, comm::BoxesMsg> box_payloads_;
  std::map<std::string, std::uint32_t> sender_index_;
};

}  // namespace coopsim::agent
