#include "eval_append.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "coopsim/common/error.hpp"

namespace coopsim::cli {

namespace {

nlohmann::json ap_at(const std::vector<server::ApResult>& ap, const std::vector<double>& thresholds,
                     double t) {
  for (std::size_t k = 0; k < thresholds.size() && k < ap.size(); ++k)
    if (std::abs(thresholds[k] - t) < 1e-9)
      return ap[k].defined ? nlohmann::json(ap[k].value) : nlohmann::json(nullptr);
  throw Error("eval --append-to", "IoU threshold " + std::to_string(t) + " was not scored");
}

nlohmann::json iou_of(const server::EvalSummary& s, SegClass c) {
  const auto& r = s.seg[scored_index(c)];
  return r.defined ? nlohmann::json(r.iou) : nlohmann::json(nullptr);
}

// Holds an exclusive lock on `path`.lock: evaluations run side by side (nightly jobs,
// one per method) append to one file, and a read-modify-write without it loses entries.
class FileLock {
 public:
  explicit FileLock(const std::string& path) : fd_(::open(path.c_str(), O_RDWR | O_CREAT, 0644)) {
    if (fd_ < 0 || ::flock(fd_, LOCK_EX) != 0) throw Error(path, "--append-to: cannot lock");
  }
  ~FileLock() {
    ::flock(fd_, LOCK_UN);
    ::close(fd_);
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

}  // namespace

void append_eval_summary(const std::string& path, const server::EvalSummary& s,
                         const std::vector<double>& thresholds, const AppendInfo& info) {
  const FileLock lock(path + ".lock");
  nlohmann::json all = nlohmann::json::object();
  if (std::filesystem::exists(path)) {
    std::ifstream in(path);
    try {
      all = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw Error(path, std::string("--append-to: not valid JSON: ") + e.what());
    }
    if (!all.is_object()) throw Error(path, "--append-to: not a JSON object");
  }
  nlohmann::json m;
  m["ap50"] = ap_at(s.ap, thresholds, 0.5);
  m["ap70"] = ap_at(s.ap, thresholds, 0.7);
  // The same frames split by partners heard, so fusion is judged where it can act.
  for (const auto& [bucket, b] : s.by_partners) {
    m["by_partners"][bucket] = {{"frames", b.frames},
                                {"ap50", ap_at(b.ap, thresholds, 0.5)},
                                {"ap70", ap_at(b.ap, thresholds, 0.7)}};
  }
  m["iou_vehicle"] = iou_of(s, SegClass::kVehicle);
  m["iou_road"] = iou_of(s, SegClass::kRoad);
  m["iou_lane"] = iou_of(s, SegClass::kLane);
  m["kb_per_message"] = s.bytes_per_message ? s.bytes_per_message->mean / 1024.0 : 0.0;
  m["messages"] = s.bytes_per_message ? s.bytes_per_message->count : 0;
  m["frames"] = s.frames;
  m["data"] = info.data;
  m["split"] = info.split;
  m["eval_json"] = info.full_eval_json;
  nlohmann::json settings = nlohmann::json::parse(info.settings_json);
  settings.erase("config");  // the full config stays in the per-run eval.json
  m["settings"] = settings;
  all[info.key] = m;

  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw Error(path, "--append-to: cannot open for writing");
    out << all.dump(2) << "\n";
    if (!out) throw Error(path, "--append-to: write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw Error(path, "--append-to: cannot rename into place: " + ec.message());
}

}  // namespace coopsim::cli
