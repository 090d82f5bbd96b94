#include "coopsim/agent/agent_runtime.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "coopsim/agent/agent_wire.hpp"
#include "coopsim/comm/validation.hpp"
#include "coopsim/common/error.hpp"

namespace coopsim::agent {

namespace {
using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

void add_model_timings(const core_model::StageTimings& t, std::map<std::string, double>& out) {
  out["bev_ms"] += t.bev_ms;
  out["encode_ms"] += t.encode_ms;
  out["compress_ms"] += t.compress_ms;
  out["decompress_warp_ms"] += t.decompress_warp_ms;
  out["fuse_ms"] += t.fuse_ms;
  out["heads_ms"] += t.heads_ms;
  out["nms_ms"] += t.nms_ms;
}

core_model::CoreConfig with_threads(core_model::CoreConfig c, int threads) {
  c.threads = threads;
  return c;
}

// The Offer of any received message: capture step and pose, bytes on the wire.
template <class Msg>
comm::Offer offer_of(const Msg& m, const comm::WirePose& pose, std::uint64_t id) {
  comm::Offer o;
  o.sender = comm::sender_of(m);
  o.capture_step = m.step;
  o.sender_pose = pose;
  o.bytes = comm::wire_bytes(m);
  o.payload_id = id;
  return o;
}
}  // namespace

CavAgent::CavAgent(std::string id, std::uint32_t index, comm::Participant& dds,
                   const AgentContext& ctx)
    : id_(std::move(id)),
      index_(index),
      ctx_(ctx),
      method_(ctx.model.method),
      model_(with_threads(ctx.model, ctx.torch_threads)),
      links_(ctx.connectivity, ctx.seed),
      // Owned by this CAV: on a secured participant they go into its partition.
      features_out_(dds, id_),
      points_out_(dds, id_),
      boxes_out_(dds, id_),
      perception_out_(dds, id_),
      control_out_(dds, id_),
      ready_out_(dds, id_),
      features_in_(dds, comm::ValidationLimits{}, id_),
      points_in_(dds, comm::ValidationLimits{}, id_),
      boxes_in_(dds, comm::ValidationLimits{}, id_),
      features_latency_(features_in_.reader_handle(), features_out_.handle()) {
  if (!ctx.weights.empty()) model_.load(ctx.weights);
}

CavAgent::~CavAgent() = default;

bool CavAgent::wait_for_readers(std::uint32_t readers, int timeout_ms) {
  const std::chrono::milliseconds t(timeout_ms);
  if (method_ == core_model::Method::kEarly) return points_out_.wait_for_readers(readers, t);
  if (method_ == core_model::Method::kLate) return boxes_out_.wait_for_readers(readers, t);
  return features_out_.wait_for_readers(readers, t);
}

bool CavAgent::flush(std::chrono::steady_clock::time_point deadline) {
  const auto left = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(std::max(
        deadline - std::chrono::steady_clock::now(), std::chrono::steady_clock::duration::zero()));
  };
  bool all = perception_out_.wait_for_acks(left());
  all = control_out_.wait_for_acks(left()) && all;
  return ready_out_.wait_for_acks(left()) && all;
}

void CavAgent::publish(const AgentStepInput& in) {
  set_torch_threads(ctx_.torch_threads);
  pending_ = AgentStepResult{};
  AgentStepResult& r = pending_;
  const auto t0 = Clock::now();
  if (method_ == core_model::Method::kEarly) {
    const comm::PointsMsg m = to_points_msg(*in.cloud, in.sensor_pose, id_, in.step);
    points_out_.write(m);
    r.bytes_out = comm::wire_bytes(m);
    r.messages_out = 1;
    r.timings_ms["publish_ms"] = ms_since(t0);
    return;
  }
  encoded_ = model_.encode(*in.cloud, in.sensor_pose, index_, static_cast<std::uint64_t>(in.step));
  const auto t1 = Clock::now();
  if (method_ == core_model::Method::kLate) {
    own_ = model_.fuse(encoded_, {}, &ctx_.mask_grid);
    const comm::BoxesMsg m = to_boxes_msg(own_.boxes, in.sensor_pose, id_, in.step);
    boxes_out_.write(m);
    r.bytes_out = comm::wire_bytes(m);
    r.messages_out = 1;
  } else if (method_ != core_model::Method::kNone) {
    comm::FeatureMsg m = to_feature_msg(encoded_.message, id_);
    r.bytes_out = comm::wire_bytes(m);
    const comm::ConnectivityConfig& cc = ctx_.connectivity;
    if (cc.budget_bytes_per_step > 0 && cc.budget_policy == comm::BudgetPolicy::lower_ratio &&
        r.bytes_out > cc.budget_bytes_per_step) {
      // Lower the spatial ratio until the message fits the per-link budget: the fit
      // ratio is exact for the values, the fixed header needs a few more cells off.
      core_model::SparseMessage thin = encoded_.message;
      size_t keep =
          static_cast<size_t>(std::floor(thin.points() * links_.budget_ratio(r.bytes_out)));
      while (true) {
        core_model::SparseMessage t = thin;
        thin_message(t, keep);
        m = to_feature_msg(t, id_);
        r.bytes_out = comm::wire_bytes(m);
        if (r.bytes_out <= cc.budget_bytes_per_step || keep == 0) break;
        keep = keep * 95 / 100;
      }
      r.thinned = true;
    }
    r.sent_ratio = m.sampling_ratio;
    features_out_.write(m);
    r.messages_out = 1;
  }
  r.timings_ms["publish_ms"] = ms_since(t1);
  add_model_timings(encoded_.timings, r.timings_ms);
}

template <class Msg>
void CavAgent::gather(const AgentStepInput& in, comm::Inbox<Msg>& inbox, std::vector<Msg>& got,
                      AgentStepResult& r) {
  const comm::ValidationContext vctx{in.step, &in.cavs};
  r.expected = static_cast<int>(in.cavs.size()) - (in.cavs.count(id_) ? 1 : 0);
  std::set<std::string> arrived;
  const auto deadline = Clock::now() + std::chrono::milliseconds(ctx_.gather_timeout_ms);
  std::vector<Msg> batch;
  while (true) {
    batch.clear();
    inbox.take_valid(vctx, batch);
    for (Msg& m : batch) {
      if (comm::sender_of(m) == id_) continue;  // the shared participant hears itself
      if (m.step == in.step) arrived.insert(comm::sender_of(m));
      got.push_back(std::move(m));
    }
    if (static_cast<int>(arrived.size()) >= r.expected) break;
    const auto now = Clock::now();
    if (now >= deadline) break;
    inbox.wait(std::chrono::duration_cast<std::chrono::milliseconds>(deadline - now));
  }
  r.arrived = static_cast<int>(arrived.size());
  r.drops = inbox.drops();
}

AgentStepResult CavAgent::collaborate(const AgentStepInput& in) {
  set_torch_threads(ctx_.torch_threads);
  AgentStepResult r = std::move(pending_);
  const auto t0 = Clock::now();
  // 1. Gather this step's messages and queue them in the connectivity model.
  std::vector<comm::FeatureMsg> feats;
  std::vector<comm::PointsMsg> points;
  std::vector<comm::BoxesMsg> boxes;
  if (method_ == core_model::Method::kEarly) {
    gather(in, points_in_, points, r);
    for (auto& m : points) {
      links_.submit(offer_of(m, m.pose, next_payload_));
      point_payloads_.emplace(next_payload_++, std::move(m));
    }
  } else if (method_ == core_model::Method::kLate) {
    gather(in, boxes_in_, boxes, r);
    for (auto& m : boxes) {
      links_.submit(offer_of(m, m.pose, next_payload_));
      box_payloads_.emplace(next_payload_++, std::move(m));
    }
  } else if (method_ != core_model::Method::kNone) {
    gather(in, features_in_, feats, r);
    r.dds_latency_ms = features_latency_.take_ms();
    for (auto& m : feats) {
      links_.submit(comm::make_offer(m, next_payload_));
      feature_payloads_.emplace(next_payload_++, std::move(m));
    }
  } else {
    r.expected = 0;
  }
  r.timings_ms["gather_ms"] = ms_since(t0);

  // 2. Decide who is heard now (messages captured latency_steps ago).
  const auto t1 = Clock::now();
  std::vector<core_model::SparseMessage> partner_msgs;
  std::vector<PointCloud> partner_clouds;
  std::vector<core_model::PosedCloud> posed;
  std::vector<std::pair<Pose, std::vector<BevBox>>> partner_boxes;
  const comm::Receiver me{id_, to_wire(in.sensor_pose)};
  const std::vector<comm::LinkDecision> decisions = links_.deliver(in.step, {me});
  partner_clouds.reserve(decisions.size());
  for (const comm::LinkDecision& d : decisions) {
    r.links.push_back(LinkRecord{d.sender, d.capture_step, d.outcome, d.distance_m});
    const bool ok = d.outcome == comm::LinkOutcome::delivered;
    if (auto it = feature_payloads_.find(d.payload_id); it != feature_payloads_.end()) {
      if (ok) {
        auto [idx, fresh] = sender_index_.emplace(d.sender, 1000u + sender_index_.size());
        try {
          partner_msgs.push_back(from_feature_msg(it->second, idx->second));
          r.partners_used.push_back(d.sender);
          r.partner_poses.emplace_back(partner_msgs.back().sender_pose, d.sender);
          r.bytes_in += comm::wire_bytes(it->second);
        } catch (const Error&) {
          r.drops.add(comm::DropReason::bad_meta);  // valid on the wire, not for this model
        }
      }
      feature_payloads_.erase(it);
    } else if (auto pt = point_payloads_.find(d.payload_id); pt != point_payloads_.end()) {
      if (ok) {
        partner_clouds.push_back(from_points_msg(pt->second));
        posed.push_back(core_model::PosedCloud{nullptr, from_wire(pt->second.pose)});
        r.partners_used.push_back(d.sender);
        r.partner_poses.emplace_back(posed.back().pose, d.sender);
        r.bytes_in += comm::wire_bytes(pt->second);
      }
      point_payloads_.erase(pt);
    } else if (auto bx = box_payloads_.find(d.payload_id); bx != box_payloads_.end()) {
      if (ok) {
        partner_boxes.emplace_back(from_wire(bx->second.pose), from_wire(bx->second.boxes));
        r.partners_used.push_back(d.sender);
        r.partner_poses.emplace_back(partner_boxes.back().first, d.sender);
        r.bytes_in += comm::wire_bytes(bx->second);
      }
      box_payloads_.erase(bx);
    }
  }
  for (size_t i = 0; i < posed.size(); ++i) posed[i].cloud = &partner_clouds[i];
  r.timings_ms["connectivity_ms"] = ms_since(t1);

  // 3. Fuse and run the heads.
  core_model::Perception p;
  if (method_ == core_model::Method::kEarly) {
    encoded_ = model_.encode_early(*in.cloud, in.sensor_pose, posed);
    p = model_.fuse(encoded_, {}, &ctx_.mask_grid);
  } else if (method_ == core_model::Method::kLate) {
    p = own_;
    p.boxes =
        core_model::late_fuse(in.sensor_pose, own_.boxes, partner_boxes, ctx_.model.detection);
    p.timings = core_model::StageTimings{};  // encode-side timings were counted in publish
  } else {
    p = model_.fuse(encoded_, partner_msgs, &ctx_.mask_grid);
    p.timings.bev_ms = p.timings.encode_ms = p.timings.compress_ms = 0;  // counted in publish
  }
  add_model_timings(p.timings, r.timings_ms);
  if (in.own_box.length_m > 0.0)  // the eval's rule: partners see the ego, it is not a target
    core_model::drop_boxes_on_own_body(p.boxes, to_sensor_box(in.own_box, in.sensor_pose),
                                       ctx_.model.detection.nms_iou);

  // 4. Plan on what was perceived and tell the world.
  const auto t2 = Clock::now();
  PlannerInput pin;
  pin.speed_mps = std::max(0.0, in.speed_mps);
  pin.target_speed_mps = in.target_speed_mps;
  pin.front_offset_m = in.front_offset_m;
  pin.step_s = in.step_s;
  pin.perceived = p.boxes;
  r.plan = plan_speed(pin, ctx_.planner);

  comm::PerceptionMsg pm;
  pm.agent = id_;
  pm.step = in.step;
  pm.boxes = to_wire(p.boxes);
  const auto rows = static_cast<std::uint32_t>(p.mask_grid.rows());
  const auto cols = static_cast<std::uint32_t>(p.mask_grid.cols());
  for (const SegClass c : kScoredSegClasses)
    pm.segmentation.push_back(encode_rle(p.mask(c), rows, cols, seg_label(c)));
  pm.partners_used = r.partners_used;
  pm.bytes_in = r.bytes_in;
  pm.bytes_out = r.bytes_out;
  for (const auto& [stage, ms] : r.timings_ms) pm.timings.push_back(comm::StageTiming{stage, ms});
  pm.sensor_pose = to_wire(in.sensor_pose);
  pm.visible_ids = in.visible_ids;
  perception_out_.write(pm);
  control_out_.write(comm::ControlMsg{id_, in.step, r.plan.speed_mps});
  ready_out_.write(comm::ReadyMsg{id_, in.step});
  r.timings_ms["plan_publish_ms"] = ms_since(t2);
  r.boxes = std::move(p.boxes);
  r.seg_labels = std::move(p.seg_labels);
  return r;
}

}  // namespace coopsim::agent
