#pragma once
// The one interruption error: a wait given up because the process was asked to stop
// (SIGINT/SIGTERM), not because anything failed. Whoever waits (a TraCI reply, a SUMO
// still loading, a bridge waiting for its agent processes) throws it once it sees the
// stop flag; a job that can still write its summary catches it and marks the run
// interrupted; what reaches the CLI exits 128 + signal (130 SIGINT, 143 SIGTERM) with
// its message, never 1 as an error would.
#include <string>

#include "coopsim/common/error.hpp"

namespace coopsim {

class Interrupted : public Error {
 public:
  // signal_number: the signal that asked for the stop, 0 when the thrower only saw the
  // flag (the CLI then takes the last signal its handler caught).
  Interrupted(std::string where, const std::string& what, int signal_number = 0)
      : Error(std::move(where), what), signal_number_(signal_number) {}
  int signal_number() const { return signal_number_; }

 private:
  int signal_number_;
};

}  // namespace coopsim
