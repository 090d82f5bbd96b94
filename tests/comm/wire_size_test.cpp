// wire_bytes() against Cyclone's own serializer: a raw DDS reader on the same topic
// takes the serialized samples (dds_takecdr) and reports their size.
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "coopsim/comm/endpoint.hpp"
#include "coopsim/comm/validation.hpp"
#include "test_messages.hpp"

using namespace coopsim::comm;
using namespace coopsim::comm::testing;
using namespace std::chrono_literals;

namespace {

// Serialized size of the next sample on `topic_name`, written by `write`.
template <class Msg>
uint32_t serialized_size(uint32_t domain_id, const Msg& msg) {
  Participant p(domain(domain_id));
  Writer<Msg> writer(p);  // creates the topic in this participant
  const char* name = topic_spec(TopicOf<Msg>::value).name;
  const dds_entity_t topic =
      dds_find_topic(DDS_FIND_SCOPE_PARTICIPANT, p.handle(), name, nullptr, 0);
  EXPECT_GT(topic, 0) << name;
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  const dds_entity_t raw = dds_create_reader(p.handle(), topic, qos, nullptr);
  dds_delete_qos(qos);
  EXPECT_GT(raw, 0);
  EXPECT_TRUE(writer.wait_for_readers(1, 5s));
  writer.write(msg);
  struct ddsi_serdata* sd = nullptr;
  dds_sample_info_t info;
  dds_return_t n = 0;
  for (int i = 0; i < 500 && n == 0; ++i) {
    n = dds_takecdr(raw, &sd, 1, &info, DDS_ANY_STATE);
    if (n == 0) std::this_thread::sleep_for(10ms);
  }
  EXPECT_EQ(n, 1);
  const uint32_t size = n == 1 ? ddsi_serdata_size(sd) : 0;
  if (n == 1) ddsi_serdata_unref(sd);
  dds_delete(raw);
  dds_delete(topic);
  return size;
}

}  // namespace

TEST(CommWireSize, MatchesCycloneSerializer) {
  EXPECT_EQ(serialized_size(115, make_features("cav_1", 1, 2, 3)),
            wire_bytes(make_features("cav_1", 1, 2, 3)));
  FeatureMsg odd = make_features("cav_1", 1, 3, 1);  // 3 int8 values: padded to 4
  odd.quantization = Quantization::int8;
  odd.values.resize(3);
  EXPECT_EQ(serialized_size(122, odd), wire_bytes(odd));
  const FeatureMsg big = make_features("cav_12", 7, 2944, 16);
  EXPECT_EQ(serialized_size(116, big), wire_bytes(big));
  EXPECT_EQ(serialized_size(117, ReadyMsg{"ab", 1}), wire_bytes(ReadyMsg{"ab", 1}));
  WorldMsg w;
  w.vehicles = {{"v1", "car", {}, 1, 4, 2, 1.5, true}, {"veh_22", "bus", {}, 1, 12, 2, 3, false}};
  EXPECT_EQ(serialized_size(118, w), wire_bytes(w));
  w.scenario = "urban_grid";  // the run fields (3 chars of padding after "core")
  w.method = "core";
  w.seed = 7;
  EXPECT_EQ(serialized_size(118, w), wire_bytes(w));
  PerceptionMsg p;
  p.agent = "cav_1";
  p.boxes.resize(3);
  p.segmentation = {{1, 2, 2, {1, 3}}};
  p.partners_used = {"a", "bcd"};
  p.timings = {{"lidar", 1.0}};
  EXPECT_EQ(serialized_size(119, p), wire_bytes(p));
  p.visible_ids = {"veh_1", "cav_22", "x"};  // the scorer's fields
  p.sensor_pose = {1, 2, 3, 0.5, 0};
  EXPECT_EQ(serialized_size(119, p), wire_bytes(p));
}
