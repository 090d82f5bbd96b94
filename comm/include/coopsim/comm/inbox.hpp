#pragma once
// A validating reader: takes every available sample of a topic, hands out only those
// that pass validate() (validation.hpp), and drops the rest, counting each per reason
// and logging the first drop of each sender once (spdlog warn). A bad sample never
// throws, blocks or stalls the receiver.
#include <chrono>
#include <set>
#include <string>
#include <vector>

#include "coopsim/comm/endpoint.hpp"
#include "coopsim/comm/validation.hpp"

namespace coopsim::comm {

template <class Msg>
class Inbox {
 public:
  // `owner` names the receiving agent in log lines.
  explicit Inbox(Participant& participant, ValidationLimits limits = {}, std::string owner = "");

  // Appends the valid samples available now to `out`; returns how many were appended.
  size_t take_valid(const ValidationContext& ctx, std::vector<Msg>& out);
  bool wait(std::chrono::milliseconds timeout) { return reader_.wait(timeout); }
  bool wait_for_writers(uint32_t n, std::chrono::milliseconds timeout) {
    return reader_.wait_for_writers(n, timeout);
  }
  const DropCounters& drops() const { return drops_; }
  int32_t reader_handle() const { return reader_.handle(); }
  uint64_t accepted() const { return accepted_; }

 private:
  Reader<Msg> reader_;
  ValidationLimits limits_;
  std::string owner_;
  DropCounters drops_;
  uint64_t accepted_ = 0;
  std::set<std::string> logged_senders_;
  std::vector<Msg> batch_;
};

}  // namespace coopsim::comm
