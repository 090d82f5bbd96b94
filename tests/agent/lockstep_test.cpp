// The bridge's lockstep barrier over real DDS (loopback): it reports who was not ready,
// stops waiting for an agent that missed kLostAfterMisses barriers in a row, and waits
// for it again as soon as any ready of it comes in.
#include <gtest/gtest.h>

#include <chrono>

#include "coopsim/agent/lockstep.hpp"
#include "coopsim/comm/endpoint.hpp"

namespace coopsim::agent {
namespace {

TEST(Lockstep, AnAgentMissingThreeBarriersIsLostUntilItAnswers) {
  comm::ParticipantConfig pc;
  pc.domain_id = 222;
  pc.domain_tag = "coopsim-agent-tests-lockstep";
  comm::Participant bridge_side(pc), agent_side(pc);
  // A short timeout: the barrier must finish each step on its own deadline.
  LockstepBarrier barrier(bridge_side, 300);
  comm::Writer<comm::ReadyMsg> ready(agent_side);
  ASSERT_TRUE(ready.wait_for_readers(1, std::chrono::milliseconds(10000)));

  const std::set<std::string> expected = {"alive", "dead"};
  for (std::int64_t step = 1; step <= LockstepBarrier::kLostAfterMisses; ++step) {
    EXPECT_TRUE(barrier.lost_agents().empty()) << "step " << step;
    ready.write({"alive", step});
    EXPECT_EQ(barrier.wait_ready(step, expected), std::vector<std::string>{"dead"});
  }
  // Three misses in a row: still reported, no longer waited for.
  EXPECT_EQ(barrier.lost_agents(), std::set<std::string>{"dead"});
  std::int64_t step = LockstepBarrier::kLostAfterMisses + 1;
  ready.write({"alive", step});
  EXPECT_EQ(barrier.wait_ready(step, expected), std::vector<std::string>{"dead"});
  EXPECT_EQ(barrier.lost_agents(), std::set<std::string>{"dead"});

  // A ready of an older step: the agent is alive but behind, so it is waited for
  // again (one miss counted, not lost).
  ++step;
  ready.write({"dead", step - 1});
  ready.write({"alive", step});
  EXPECT_EQ(barrier.wait_ready(step, expected), std::vector<std::string>{"dead"});
  EXPECT_TRUE(barrier.lost_agents().empty());

  // On time again: nobody late, nobody lost.
  ++step;
  ready.write({"dead", step});
  ready.write({"alive", step});
  EXPECT_TRUE(barrier.wait_ready(step, expected).empty());
  EXPECT_TRUE(barrier.lost_agents().empty());

  // An agent that answers late on every step but answers is never lost either: each
  // ready it sends for an older step keeps its count at one.
  for (int k = 0; k < 4; ++k) {
    ++step;
    ready.write({"alive", step});
    ready.write({"dead", step - 1});
    EXPECT_EQ(barrier.wait_ready(step, expected), std::vector<std::string>{"dead"});
  }
  EXPECT_TRUE(barrier.lost_agents().empty());
}

}  // namespace
}  // namespace coopsim::agent
