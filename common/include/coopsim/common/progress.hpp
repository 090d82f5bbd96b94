#pragma once
// A progress line for long work: count, rate and ETA, printed at most once per
// interval to stderr (overwritten in place on a terminal, one line each otherwise so
// CI logs stay readable).
#include <chrono>
#include <cstdint>
#include <string>

namespace coopsim {

class ProgressLine {
 public:
  // total == 0 means unknown (no ETA).
  ProgressLine(std::string label, std::uint64_t total, std::string unit = "it",
               double interval_s = 1.0);
  ~ProgressLine();

  // Advance to `done` items; `extra` is appended to the line (e.g. "rtf 3.1").
  void update(std::uint64_t done, const std::string& extra = "");
  // Print the final line unconditionally.
  void finish(const std::string& extra = "");

  double elapsed_s() const;

 private:
  void print(bool final_line, const std::string& extra);

  std::string label_, unit_;
  std::uint64_t total_ = 0, done_ = 0;
  double interval_s_;
  bool tty_ = false, finished_ = false;
  std::chrono::steady_clock::time_point start_, last_print_;
};

}  // namespace coopsim
