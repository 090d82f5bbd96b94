#pragma once
// Typed DDS writers and readers on the coopsim topics, plain structs in and out.
//
// Writer<Msg> / Reader<Msg> exist for the messages in messages.hpp; each takes its topic
// name and QoS from topics.hpp. A failing DDS call throws coopsim::Error with Cyclone's
// return-code text. A reader hands out samples as received: validate them
// (validation.hpp, or use an Inbox) before trusting any field. Entities are not
// thread-safe: use each Writer / Reader from one thread at a time.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "coopsim/comm/messages.hpp"
#include "coopsim/comm/participant.hpp"
#include "coopsim/comm/topics.hpp"

namespace coopsim::comm {

// The topic a message type travels on.
template <class Msg>
struct TopicOf;
template <>
struct TopicOf<WorldMsg> {
  static constexpr Topic value = Topic::world;
};
template <>
struct TopicOf<FeatureMsg> {
  static constexpr Topic value = Topic::features;
};
template <>
struct TopicOf<PerceptionMsg> {
  static constexpr Topic value = Topic::perception;
};
template <>
struct TopicOf<ControlMsg> {
  static constexpr Topic value = Topic::control;
};
template <>
struct TopicOf<ReadyMsg> {
  static constexpr Topic value = Topic::ready;
};
template <>
struct TopicOf<PointsMsg> {
  static constexpr Topic value = Topic::points;
};
template <>
struct TopicOf<BoxesMsg> {
  static constexpr Topic value = Topic::boxes;
};

using Clock = std::chrono::steady_clock;

template <class Msg>
class Writer {
 public:
  // `owner`: who publishes (a CAV id, or "bridge"). On a participant with owner
  // partitions (every secured one) the writer goes into the partition of that name, the
  // one its identity's permissions allow; elsewhere it is unused. A writer the
  // permissions refuse is a coopsim::Error naming the identity, topic and partition.
  explicit Writer(Participant& participant, const std::string& owner = "");
  ~Writer();
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Publishes one sample (no copy of the payload vectors: the DDS sample points at
  // them while it is serialized). A sample over the topic's max_sample_bytes is a
  // coopsim::Error (receivers would drop it).
  void write(const Msg& msg);
  // Waits until at least `n` readers matched; false at the timeout.
  bool wait_for_readers(uint32_t n, std::chrono::milliseconds timeout);
  uint32_t matched_readers() const;
  int32_t handle() const { return writer_; }  // dds_entity_t (arrival_latency.hpp)
  // Waits until every matched reader acknowledged what was written (reliable topics),
  // so that a process about to exit does not take its last samples with it; false at
  // the timeout.
  bool wait_for_acks(std::chrono::milliseconds timeout);

 private:
  int32_t topic_ = 0, writer_ = 0;
};

template <class Msg>
class Reader {
 public:
  explicit Reader(Participant& participant);
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Takes every sample available now and appends it to `out`; returns how many.
  // Dispose/unregister notifications (no data) are skipped.
  size_t take_all(std::vector<Msg>& out);
  // Blocks until data is available or the timeout passes; true if data is there.
  bool wait(std::chrono::milliseconds timeout);
  // Waits until at least `n` writers matched; false at the timeout.
  bool wait_for_writers(uint32_t n, std::chrono::milliseconds timeout);
  int32_t handle() const { return reader_; }  // dds_entity_t (arrival_latency.hpp)

 private:
  int32_t topic_ = 0, reader_ = 0, waitset_ = 0, readcond_ = 0;
};

}  // namespace coopsim::comm
