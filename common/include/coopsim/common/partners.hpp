#pragma once
// Which CAVs are an ego's partners: one rule for the connectivity model (comm), training
// (core_model), evaluation (server's scene GT, jobs' eval) and scenario generation, so
// that what a model fuses and what it is scored against are the same agents. The
// rule's defaults (OPV2V: 70 m, ego + 4 partners) and limits live here and nowhere else.
#include <cstddef>
#include <string>
#include <vector>

#include "coopsim/common/geometry.hpp"

namespace coopsim {

struct PartnerRule {
  static constexpr double kDefaultRangeM = 70.0;
  // 4: the partner cap of training, evaluation and runs alike (OpenCOOD's OPV2V max_cav 5 =
  // ego + 4); a model trained on 4 partners and run with 7 averages over more than it
  // learnt to.
  static constexpr int kDefaultMaxPartners = 4;
  static constexpr double kMaxRangeM = 10000.0;
  static constexpr int kMaxPartners = 1000;
  double range_m = kDefaultRangeM;         // [0, kMaxRangeM]
  int max_partners = kDefaultMaxPartners;  // [0, kMaxPartners]
};

// coopsim::Error naming `where` when a rule's values are out of the limits above.
void check_partner_rule(double range_m, int max_partners, const std::string& where);

// Indices into `candidates` of the partners of an ego at `ego`: within range_m (2D
// distance of the poses), nearest first, at most max_partners; ties keep input order.
std::vector<std::size_t> select_partners(const Pose& ego, const std::vector<Pose>& candidates,
                                         double range_m, int max_partners);

}  // namespace coopsim
