// libFuzzer target: a DDS sample from the wire, as a reader of each coopsim topic gets
// it: Cyclone's normalize + deserialize of the raw payload into the generated type,
// comm's conversion to the plain message (dds_receive.hpp), then comm's validation
// (validation.hpp) against two receivers: one at the sample's own step knowing its
// sender, one at step 0 knowing nobody.
//
// Input: [topic index (mod 7, Topic order of topics.hpp)][payload: encapsulation
// header + CDR body]. Beyond no crash and no leak, a sample that validates must be
// usable by its consumer without an error: a feature message's cell mask decodes and
// its values dequantize (the agent's path), so validate() is the only gate needed.
#include "coopsim/comm/cell_mask.hpp"
#include "coopsim/comm/quantization.hpp"
#include "coopsim/comm/validation.hpp"
#include "dds_receive.hpp"
#include "fuzz_input.hpp"

namespace {

using namespace coopsim::comm;

void consume(const FeatureMsg& m) {
  const auto cells = decode_cell_mask(m.cell_mask, std::uint64_t(m.rows) * m.cols);
  const auto values = dequantize_features(m);
  if (values.size() != cells.size() * m.channels) std::abort();
}
template <class Msg>
void consume(const Msg&) {}

template <class Msg>
void check(const std::uint8_t* payload, std::size_t size) {
  const std::optional<Msg> m = coopsim::fuzz::receive<Msg>(payload, size);
  if (!m) return;
  const std::set<std::string> senders = {std::string(sender_of(*m))};
  // A receiver's step is a small count, never the sample's arbitrary int64.
  const std::int64_t step = m->step >= 0 && m->step < (std::int64_t(1) << 40) ? m->step : 0;
  if (!validate(*m, ValidationContext{step, &senders})) consume(*m);
  if (!validate(*m, ValidationContext{})) consume(*m);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1 || size > coopsim::fuzz::kMaxInputBytes) return -1;
  const std::uint8_t* p = data + 1;
  const std::size_t n = size - 1;
  switch (static_cast<Topic>(data[0] % kTopicCount)) {
    case Topic::world:
      check<WorldMsg>(p, n);
      break;
    case Topic::features:
      check<FeatureMsg>(p, n);
      break;
    case Topic::perception:
      check<PerceptionMsg>(p, n);
      break;
    case Topic::control:
      check<ControlMsg>(p, n);
      break;
    case Topic::ready:
      check<ReadyMsg>(p, n);
      break;
    case Topic::points:
      check<PointsMsg>(p, n);
      break;
    case Topic::boxes:
      check<BoxesMsg>(p, n);
      break;
  }
  return 0;
}
