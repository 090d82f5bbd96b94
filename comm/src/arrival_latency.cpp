#include "coopsim/comm/arrival_latency.hpp"

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include "dds_check.hpp"

namespace coopsim::comm {

namespace {
// How many samples one pass looks at; bounded so a pass stays short.
constexpr uint32_t kBatch = 32;
// What one reader keeps between two take_ms calls at most (a reader nobody takes from).
constexpr size_t kMaxKept = 100000;

void on_data_available(dds_entity_t reader, void* arg) {
  static_cast<ArrivalLatency*>(arg)->on_data(reader);
}
}  // namespace

ArrivalLatency::ArrivalLatency(int32_t reader, int32_t own_writer) : reader_(reader) {
  if (own_writer != 0) {
    dds_instance_handle_t h = 0;
    detail::dds_check(dds_get_instance_handle(own_writer, &h), "get_instance_handle",
                      "arrival latency");
    own_writer_ = h;
  }
  dds_listener_t* l = dds_create_listener(this);
  dds_lset_data_available(l, on_data_available);
  const dds_return_t rc = dds_set_listener(reader_, l);
  dds_delete_listener(l);
  detail::dds_check(rc, "set_listener", "arrival latency");
}

ArrivalLatency::~ArrivalLatency() {
  dds_set_listener(reader_, nullptr);
}

void ArrivalLatency::on_data(int32_t reader) {
  const dds_time_t now = dds_time();
  while (true) {
    ddsi_serdata* bufs[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_readcdr(reader, bufs, kBatch, infos, DDS_NOT_READ_SAMPLE_STATE);
    if (n <= 0) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (dds_return_t i = 0; i < n; ++i)
        if (infos[i].valid_data && infos[i].publication_handle != own_writer_ &&
            ms_.size() < kMaxKept)
          ms_.push_back(static_cast<double>(now - infos[i].source_timestamp) / 1e6);
    }
    for (dds_return_t i = 0; i < n; ++i) ddsi_serdata_unref(bufs[i]);
    if (static_cast<uint32_t>(n) < kBatch) return;
  }
}

std::vector<double> ArrivalLatency::take_ms() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<double> out;
  out.swap(ms_);
  return out;
}

}  // namespace coopsim::comm
