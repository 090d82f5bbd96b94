#pragma once
// Errors of the TraCI boundary. Every TraCI failure is fatal for a run (SUMO's state
// is unknown afterwards), so it is thrown: a TraciError names the command and carries
// SUMO's own message, or says how the reply's framing was broken (truncated, wrong
// length, unexpected id). Transport loss (SUMO gone) is a TraciError too, with
// `connection_lost()` true, so the bridge can quote SUMO's log instead.
#include <string>

#include "coopsim/common/error.hpp"

namespace coopsim::sim_bridge {

class TraciError : public Error {
 public:
  TraciError(const std::string& command, const std::string& what, bool connection_lost = false)
      : Error("TraCI " + command, what), command_(command), connection_lost_(connection_lost) {}
  const std::string& command() const { return command_; }
  bool connection_lost() const { return connection_lost_; }

 private:
  std::string command_;
  bool connection_lost_;
};

}  // namespace coopsim::sim_bridge
