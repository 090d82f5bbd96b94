#pragma once
// Private: turns a QosProfile from the topics table into a Cyclone dds_qos_t.
#include <dds/dds.h>

#include <memory>

#include "coopsim/comm/topics.hpp"

namespace coopsim::comm::detail {

struct QosDeleter {
  void operator()(dds_qos_t* q) const { dds_delete_qos(q); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

inline QosPtr make_qos(const QosProfile& p, bool ignore_own_samples) {
  QosPtr q(dds_create_qos());
  const dds_duration_t block_ns = static_cast<dds_duration_t>(p.max_blocking_s * 1e9);
  if (p.reliability == Reliability::reliable) {
    dds_qset_reliability(q.get(), DDS_RELIABILITY_RELIABLE, block_ns);
  } else {
    dds_qset_reliability(q.get(), DDS_RELIABILITY_BEST_EFFORT, 0);
  }
  dds_qset_durability(q.get(), p.durability == Durability::transient_local
                                   ? DDS_DURABILITY_TRANSIENT_LOCAL
                                   : DDS_DURABILITY_VOLATILE);
  if (p.durability == Durability::transient_local) {
    // What a late joiner gets is the durability-service history (Cyclone's default is
    // keep-last 1), so it follows the topic's own history.
    dds_qset_durability_service(
        q.get(), 0, p.history == History::keep_all ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST,
        p.depth, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
  }
  if (p.history == History::keep_all) {
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_ALL, 0);
  } else {
    dds_qset_history(q.get(), DDS_HISTORY_KEEP_LAST, p.depth);
  }
  // A participant's readers skip its own writers' samples when asked: an agent never
  // needs its own features, and each local delivery copies a 100 KB sample.
  if (ignore_own_samples) dds_qset_ignorelocal(q.get(), DDS_IGNORELOCAL_PARTICIPANT);
  return q;
}

}  // namespace coopsim::comm::detail
