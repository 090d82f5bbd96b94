#include "coopsim/comm/endpoint.hpp"

#include <thread>

#include "convert.hpp"
#include "coopsim/comm/validation.hpp"
#include "dds_check.hpp"
#include "qos.hpp"
#include "security_log.hpp"

namespace coopsim::comm {

namespace {

template <class Msg>
dds_entity_t create_topic(Participant& p) {
  const TopicSpec& spec = topic_spec(TopicOf<Msg>::value);
  return detail::dds_entity(
      dds_create_topic(p.handle(), detail::DdsType<Msg>::desc(), spec.name, nullptr, nullptr),
      "create_topic", spec.name);
}

template <class Msg>
const char* topic_name() {
  return topic_spec(TopicOf<Msg>::value).name;
}

// Polls a matched-count getter until it reaches n or the deadline passes. Discovery is
// a handful of events, so 2 ms polling costs nothing and avoids a listener thread.
template <class Get>
bool wait_matched(Get get, uint32_t n, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  while (true) {
    if (get() >= n) return true;
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

}  // namespace

template <class Msg>
Writer<Msg>::Writer(Participant& p, const std::string& owner) {
  topic_ = create_topic<Msg>(p);
  const auto qos = detail::make_qos(topic_spec(TopicOf<Msg>::value).qos, p.ignore_own_samples());
  if (p.owner_partitions()) {
    if (owner.empty())
      throw Error(std::string("comm writer ") + topic_name<Msg>(),
                  "a writer on a partitioned (secured) participant needs its owner");
    dds_qset_partition1(qos.get(), owner.c_str());
  }
  if (p.secured()) detail::capture_security_errors(true);  // a refusal is our Error below
  const dds_entity_t w = dds_create_writer(p.handle(), topic_, qos.get(), nullptr);
  if (p.secured()) detail::take_security_errors();
  if (w == DDS_RETCODE_NOT_ALLOWED_BY_SECURITY) {
    dds_delete(topic_);
    throw Error("dds security: identity " + p.identity(),
                std::string("may not publish ") + topic_name<Msg>() + " in partition '" + owner +
                    "' (its permissions.p7s allows only its own partition)");
  }
  if (w < 0) dds_delete(topic_);
  writer_ = detail::dds_entity(w, "create_writer", topic_name<Msg>());
}

template <class Msg>
Writer<Msg>::~Writer() {
  dds_delete(writer_);
  dds_delete(topic_);
}

template <class Msg>
void Writer<Msg>::write(const Msg& msg) {
  // Receivers drop samples over the topic limit, so sending one is the sender's bug.
  const size_t bytes = wire_bytes(msg), limit = topic_spec(TopicOf<Msg>::value).max_sample_bytes;
  if (bytes > limit) {
    throw Error(std::string("comm write ") + topic_name<Msg>(),
                "sample of " + std::to_string(bytes) + " bytes over the topic limit of " +
                    std::to_string(limit));
  }
  typename detail::DdsType<Msg>::C sample{};
  detail::Scratch scratch;
  detail::to_c(msg, sample, scratch);
  detail::dds_check(dds_write(writer_, &sample), "write", topic_name<Msg>());
}

template <class Msg>
uint32_t Writer<Msg>::matched_readers() const {
  dds_publication_matched_status_t st{};
  detail::dds_check(dds_get_publication_matched_status(writer_, &st), "get_publication_matched",
                    topic_name<Msg>());
  return st.current_count;
}

template <class Msg>
bool Writer<Msg>::wait_for_readers(uint32_t n, std::chrono::milliseconds timeout) {
  return wait_matched([this] { return matched_readers(); }, n, timeout);
}

template <class Msg>
bool Writer<Msg>::wait_for_acks(std::chrono::milliseconds timeout) {
  const dds_return_t rc = dds_wait_for_acks(writer_, DDS_MSECS(timeout.count()));
  if (rc == DDS_RETCODE_TIMEOUT) return false;
  detail::dds_check(rc, "wait_for_acks", topic_name<Msg>());
  return true;
}

template <class Msg>
Reader<Msg>::Reader(Participant& p) {
  topic_ = create_topic<Msg>(p);
  const auto qos = detail::make_qos(topic_spec(TopicOf<Msg>::value).qos, p.ignore_own_samples());
  // Writers sit in their owners' partitions: a reader hears them all through "*".
  if (p.owner_partitions()) dds_qset_partition1(qos.get(), "*");
  reader_ = detail::dds_entity(dds_create_reader(p.handle(), topic_, qos.get(), nullptr),
                               "create_reader", topic_name<Msg>());
  waitset_ = detail::dds_entity(dds_create_waitset(p.handle()), "create_waitset");
  readcond_ = detail::dds_entity(dds_create_readcondition(reader_, DDS_ANY_STATE),
                                 "create_readcondition", topic_name<Msg>());
  detail::dds_check(dds_waitset_attach(waitset_, readcond_, 0), "waitset_attach");
}

template <class Msg>
Reader<Msg>::~Reader() {
  dds_delete(waitset_);
  dds_delete(readcond_);
  dds_delete(reader_);
  dds_delete(topic_);
}

template <class Msg>
size_t Reader<Msg>::take_all(std::vector<Msg>& out) {
  using C = typename detail::DdsType<Msg>::C;
  constexpr int kBatch = 16;
  size_t taken = 0;
  while (true) {
    // Loaned samples: Cyclone deserializes into its own memory, we copy out once.
    void* samples[kBatch] = {nullptr};
    dds_sample_info_t infos[kBatch];
    const dds_return_t n = dds_take(reader_, samples, infos, kBatch, kBatch);
    detail::dds_check(n, "take", topic_name<Msg>());
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      Msg m;
      detail::from_c(*static_cast<const C*>(samples[i]), m);
      out.push_back(std::move(m));
      ++taken;
    }
    if (n > 0) detail::dds_check(dds_return_loan(reader_, samples, n), "return_loan");
    if (n < kBatch) return taken;
  }
}

template <class Msg>
bool Reader<Msg>::wait(std::chrono::milliseconds timeout) {
  const dds_return_t n = dds_waitset_wait(waitset_, nullptr, 0,
                                          static_cast<dds_duration_t>(timeout.count()) * 1000000);
  detail::dds_check(n, "waitset_wait", topic_name<Msg>());
  return n > 0;
}

template <class Msg>
bool Reader<Msg>::wait_for_writers(uint32_t n, std::chrono::milliseconds timeout) {
  return wait_matched(
      [this] {
        dds_subscription_matched_status_t st{};
        detail::dds_check(dds_get_subscription_matched_status(reader_, &st),
                          "get_subscription_matched", topic_name<Msg>());
        return st.current_count;
      },
      n, timeout);
}

#define COOPSIM_COMM_INSTANTIATE(M) \
  template class Writer<M>;         \
  template class Reader<M>;
COOPSIM_COMM_INSTANTIATE(WorldMsg)
COOPSIM_COMM_INSTANTIATE(FeatureMsg)
COOPSIM_COMM_INSTANTIATE(PerceptionMsg)
COOPSIM_COMM_INSTANTIATE(ControlMsg)
COOPSIM_COMM_INSTANTIATE(ReadyMsg)
COOPSIM_COMM_INSTANTIATE(PointsMsg)
COOPSIM_COMM_INSTANTIATE(BoxesMsg)
#undef COOPSIM_COMM_INSTANTIATE

}  // namespace coopsim::comm
