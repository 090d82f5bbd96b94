#include "coopsim/common/progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace coopsim {

ProgressLine::ProgressLine(std::string label, std::uint64_t total, std::string unit,
                           double interval_s)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total), interval_s_(interval_s) {
  tty_ = isatty(fileno(stderr)) != 0;
  start_ = last_print_ = std::chrono::steady_clock::now();
}

ProgressLine::~ProgressLine() {
  if (tty_ && !finished_ && done_ > 0) std::fputc('\n', stderr);
}

double ProgressLine::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressLine::update(std::uint64_t done, const std::string& extra) {
  done_ = done;
  auto now = std::chrono::steady_clock::now();
  if (std::chrono::duration<double>(now - last_print_).count() < interval_s_) return;
  last_print_ = now;
  print(false, extra);
}

void ProgressLine::finish(const std::string& extra) {
  print(true, extra);
  finished_ = true;
}

void ProgressLine::print(bool final_line, const std::string& extra) {
  const double t = elapsed_s();
  const double rate = t > 0.0 ? static_cast<double>(done_) / t : 0.0;
  char eta[32] = "?";
  if (total_ > 0 && rate > 0.0 && done_ <= total_) {
    std::snprintf(eta, sizeof eta, "%.0fs", static_cast<double>(total_ - done_) / rate);
  }
  char head[160];
  if (total_ > 0) {
    std::snprintf(head, sizeof head, "%s %llu/%llu %s (%.1f %s/s, elapsed %.0fs, ETA %s)",
                  label_.c_str(), static_cast<unsigned long long>(done_),
                  static_cast<unsigned long long>(total_), unit_.c_str(), rate, unit_.c_str(), t,
                  final_line ? "0s" : eta);
  } else {
    std::snprintf(head, sizeof head, "%s %llu %s (%.1f %s/s, elapsed %.0fs)", label_.c_str(),
                  static_cast<unsigned long long>(done_), unit_.c_str(), rate, unit_.c_str(), t);
  }
  if (tty_) {
    std::fprintf(stderr, "\r\033[K%s%s%s%s", head, extra.empty() ? "" : " ", extra.c_str(),
                 final_line ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s%s%s\n", head, extra.empty() ? "" : " ", extra.c_str());
  }
  std::fflush(stderr);
}

}  // namespace coopsim
