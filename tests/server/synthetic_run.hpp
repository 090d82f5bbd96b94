#pragma once
// A synthetic perception stream whose per-bucket scores are known by hand.
//
// One CAV "cav_0", two visible GT boxes per step, exact predictions (IoU 1):
//   even steps: 0 partners heard, loss 0, latency 0, one of the two GT boxes found
//               (score 0.9); drops {"lost": 2}; seg I/U vehicle 50/100, road 100/100,
//               lane 10/40
//   odd steps:  2 partners at 30 m, observed loss 0.2, latency 1, both boxes found
//               (score 0.8) plus one far false positive (score 0.1); messages of 1000 B
//               to cav_1 and 3000 B to cav_2; drops {"late": 1}; seg 100/100, 100/100,
//               40/40
//   outage:     step % 10 in 0..3 before, 4..6 during, 7..9 after
//   safety:     collision at step 3, TTC 2.5 s at step 5 and 1.2 s at 7, hard brakes
//               at 7 and 8
//   timings:    "inference" 10 + (step % 10) ms; wall 0.05 s per 0.1 s step (RTF 2)
// Everything is exact, so with every prediction a TP, AP = TP / GT of the bucket.
#include <cstdint>

#include "coopsim/server/step_record.hpp"

namespace coopsim::test {

inline server::StepRecord synthetic_step(std::int64_t k) {
  using namespace coopsim::server;
  StepRecord r;
  r.step = k;
  r.sim_time_s = 0.1 * k;
  r.step_s = 0.1;
  r.wall_time_s = 0.05;
  CavStep c;
  c.cav_id = "cav_0";
  c.pose = Pose{100.0 + k, 50.0, 0.0, 0.3, 0.0, 0.0};
  const BevBox a{10, 0, 0.8, 4.0, 1.8, 1.6, 0.0, 1.0}, b{20, 5, 0.8, 4.5, 1.9, 1.6, 0.5, 1.0};
  c.gt = {GtBox{a, true}, GtBox{b, true}};
  const bool odd = k % 2 == 1;
  BevBox pa = a, pb = b;
  pa.score = pb.score = odd ? 0.8 : 0.9;
  c.boxes.push_back(pa);
  auto& cond = c.condition;
  if (odd) {
    c.boxes.push_back(pb);
    c.boxes.push_back(BevBox{40, -30, 0.8, 4.0, 1.8, 1.6, 0.0, 0.1});
    cond.partners_heard = 2;
    cond.loss_rate_configured = 0.2;
    cond.loss_rate_observed = 0.2;
    cond.latency_steps = 1;
    cond.mean_partner_distance_m = 30.0;
    c.partners_used = {"cav_1", "cav_2"};
    c.sent = {{"cav_1", 1000}, {"cav_2", 3000}};
    c.bytes_out = 4000;
    c.drops = {{"late", 1}};
    c.seg.intersection_px = {100, 100, 40};
    c.seg.union_px = {100, 100, 40};
  } else {
    c.drops = {{"lost", 2}};
    c.seg.intersection_px = {50, 100, 10};
    c.seg.union_px = {100, 100, 40};
  }
  c.has_seg = true;
  const int phase = static_cast<int>(k % 10);
  cond.outage = phase <= 3 ? OutageWindow::kBefore
                           : (phase <= 6 ? OutageWindow::kDuring : OutageWindow::kAfter);
  c.timings_ms = {{"inference", 10.0 + phase}};
  r.cavs.push_back(c);
  if (k == 3) r.safety.collisions = 1;
  if (k == 5) r.safety.min_ttc_s = 2.5;
  if (k == 7) r.safety.min_ttc_s = 1.2;
  if (k == 7 || k == 8) r.safety.hard_brakes = 1;
  return r;
}

}  // namespace coopsim::test
