// One byte count: a run's reported bytes (messages sent, bytes sent, bytes per message)
// are the DDS payload sizes of what it sent, as an independent receiver counts them: a
// raw Cyclone reader on the run's own scope takes every serialized sample of the
// method's topic (dds_takecdr) and adds up ddsi_serdata_size, for core (features),
// early (points) and late (boxes).
#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "coopsim/agent/run_setup.hpp"
#include "coopsim/comm/endpoint.hpp"
#include "coopsim/comm/participant.hpp"
#include "run_test_util.hpp"

namespace coopsim::jobs {
namespace {
using namespace testing;
using namespace std::chrono_literals;

struct Counted {
  std::uint64_t samples = 0, bytes = 0;
};

// Takes every serialized sample of Msg's topic on the run's scope until `done`.
template <class Msg>
Counted count_on_the_wire(const RunConfig& run, const std::atomic<bool>& started,
                          std::atomic<bool>& ready, const std::atomic<bool>& done) {
  comm::Participant p(agent::participant_config(run));
  comm::Writer<Msg> topic_owner(p);  // creates the topic in this participant
  const char* name = comm::topic_spec(comm::TopicOf<Msg>::value).name;
  const dds_entity_t topic =
      dds_find_topic(DDS_FIND_SCOPE_PARTICIPANT, p.handle(), name, nullptr, 0);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  const dds_entity_t raw = dds_create_reader(p.handle(), topic, qos, nullptr);
  dds_delete_qos(qos);
  EXPECT_GT(raw, 0) << name;
  ready = true;
  Counted c;
  auto drain = [&] {
    struct ddsi_serdata* sd = nullptr;
    dds_sample_info_t info;
    while (dds_takecdr(raw, &sd, 1, &info, DDS_ANY_STATE) == 1) {
      if (info.valid_data) {
        ++c.samples;
        c.bytes += ddsi_serdata_size(sd);
      }
      ddsi_serdata_unref(sd);
    }
  };
  while (!done.load() || !started.load()) {
    drain();
    std::this_thread::sleep_for(2ms);
  }
  std::this_thread::sleep_for(200ms);  // the last step's samples in flight
  drain();
  dds_delete(raw);
  return c;
}

template <class Msg>
void expect_reported_bytes_are_the_wire_bytes(const std::string& method, std::uint32_t domain) {
  SCOPED_TRACE(method);
  RunConfig c = small_run("bytes_" + method, domain, 16);
  c.method = method;
  c.domain_tag = "coopsim-jobs-tests-bytes-" + method;  // the counter joins this scope
  std::atomic<bool> started{false}, ready{false}, done{false};
  Counted wire;
  std::thread counter([&] { wire = count_on_the_wire<Msg>(c, started, ready, done); });
  while (!ready.load()) std::this_thread::sleep_for(1ms);
  started = true;
  nlohmann::json s;
  try {
    s = run_embedded(c);
  } catch (...) {
    done = true;
    counter.join();
    throw;
  }
  done = true;
  counter.join();
  const auto& m = s["messages"];
  ASSERT_GT(wire.samples, 0u);
  EXPECT_EQ(m["sent"].get<std::uint64_t>(), wire.samples);
  EXPECT_EQ(m["bytes_sent"].get<std::uint64_t>(), wire.bytes);
  EXPECT_DOUBLE_EQ(m["bytes_per_message_mean"].get<double>(),
                   static_cast<double>(wire.bytes) / static_cast<double>(wire.samples));
  // Per agent and step, what perception.jsonl reports as sent adds up to the same.
  std::uint64_t logged = 0;
  for (const auto& line : read_jsonl(c.out_dir + "/perception.jsonl"))
    logged += line["bytes_out"].get<std::uint64_t>();
  EXPECT_EQ(logged, wire.bytes);
}

TEST(RunBytes, CoreBytesAreTheFeatureSamplesOnTheWire) {
  expect_reported_bytes_are_the_wire_bytes<comm::FeatureMsg>("core", 225);
}

TEST(RunBytes, EarlyBytesAreThePointSamplesOnTheWire) {
  expect_reported_bytes_are_the_wire_bytes<comm::PointsMsg>("early", 226);
}

TEST(RunBytes, LateBytesAreTheBoxSamplesOnTheWire) {
  expect_reported_bytes_are_the_wire_bytes<comm::BoxesMsg>("late", 227);
}

}  // namespace
}  // namespace coopsim::jobs
