#pragma once
// An FCD-like trace of WorldStates: one row per vehicle per step, in coopsim's
// frame (box centre, yaw counter-clockwise from east). The format follows the file
// extension: `.csv` (header line, then rows) or `.jsonl` / `.json` (one JSON object
// per line). Flushed after every step, so a run that stops early keeps its trace.
#include <cstdio>
#include <string>

#include "coopsim/sim_bridge/world_state.hpp"

namespace coopsim::sim_bridge {

class TraceWriter {
 public:
  // Throws coopsim::Error naming the path on an unknown extension or an open failure.
  explicit TraceWriter(const std::string& path);
  ~TraceWriter();
  TraceWriter(const TraceWriter&) = delete;
  TraceWriter& operator=(const TraceWriter&) = delete;

  void write(const WorldState& world);
  std::int64_t rows() const { return rows_; }

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  bool csv_ = true;
  std::int64_t rows_ = 0;
};

}  // namespace coopsim::sim_bridge
