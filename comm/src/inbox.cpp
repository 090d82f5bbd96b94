#include "coopsim/comm/inbox.hpp"

#include <spdlog/spdlog.h>

#include "coopsim/common/safe_name.hpp"

namespace coopsim::comm {

namespace {
// A rogue writer can invent a new sender id per sample; past this many distinct senders
// the drops are still counted but no longer logged, so the log cannot be flooded.
constexpr size_t kMaxLoggedSenders = 256;
}  // namespace

template <class Msg>
Inbox<Msg>::Inbox(Participant& participant, ValidationLimits limits, std::string owner)
    : reader_(participant), limits_(limits), owner_(std::move(owner)) {}

template <class Msg>
size_t Inbox<Msg>::take_valid(const ValidationContext& ctx, std::vector<Msg>& out) {
  batch_.clear();
  reader_.take_all(batch_);
  size_t appended = 0;
  for (auto& m : batch_) {
    const auto reason = validate(m, ctx, limits_);
    if (!reason) {
      out.push_back(std::move(m));
      ++appended;
      continue;
    }
    drops_.add(*reason);
    const std::string& s = sender_of(m);
    const std::string key = printable_text(s, kMaxIdChars);  // a peer's bytes, not ours
    if (logged_senders_.size() < kMaxLoggedSenders && logged_senders_.insert(key).second) {
      spdlog::warn(
          "{}{}: dropped a sample from '{}' ({}, step {}, receiver at step {}); "
          "further drops from this sender are only counted",
          owner_.empty() ? "" : owner_ + ": ", topic_spec(TopicOf<Msg>::value).name, key,
          to_string(*reason), m.step, ctx.current_step);
    }
  }
  accepted_ += appended;
  return appended;
}

template class Inbox<WorldMsg>;
template class Inbox<FeatureMsg>;
template class Inbox<PerceptionMsg>;
template class Inbox<ControlMsg>;
template class Inbox<ReadyMsg>;
template class Inbox<PointsMsg>;
template class Inbox<BoxesMsg>;

}  // namespace coopsim::comm
