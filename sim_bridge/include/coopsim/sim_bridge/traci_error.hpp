#pragma once
// Errors of the TraCI boundary. Every TraCI failure is fatal for a run (SUMO's state
// is unknown afterwards), so it is thrown: a TraciError names the command and carries
// SUMO's own message, or says how the reply's framing was broken (truncated, wrong
// length, unexpected id). Transport loss (SUMO gone) is a TraciError too, with
// `connection_lost()` true, so the bridge can quote SUMO's log instead; so is a SUMO
// that did not answer within the client's timeout (`timed_out()`), which the bridge
// kills, since a SUMO that stopped answering cannot be asked to exit.
//
// A wait on SUMO given up because the caller asked to stop (SIGINT/SIGTERM) is not a
// failure of SUMO: it is a coopsim::Interrupted (common/interrupted.hpp), which the jobs
// take as the end of an interrupted run (summary marked interrupted, exit 130/143), not
// as an error.
#include <string>

#include "coopsim/common/error.hpp"
#include "coopsim/common/interrupted.hpp"

namespace coopsim::sim_bridge {

enum class TraciFailure { kProtocol, kConnectionLost, kTimedOut };

class TraciError : public Error {
 public:
  TraciError(const std::string& command, const std::string& what,
             TraciFailure kind = TraciFailure::kProtocol)
      : Error("TraCI " + command, what), command_(command), kind_(kind) {}
  const std::string& command() const { return command_; }
  bool connection_lost() const { return kind_ == TraciFailure::kConnectionLost; }
  bool timed_out() const { return kind_ == TraciFailure::kTimedOut; }

 private:
  std::string command_;
  TraciFailure kind_;
};

}  // namespace coopsim::sim_bridge
