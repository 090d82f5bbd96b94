#include "eval_append.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "coopsim/common/atomic_file.hpp"
#include "coopsim/common/error.hpp"

namespace coopsim::cli {

namespace {

std::size_t index_of(const std::vector<double>& thresholds, double t) {
  for (std::size_t k = 0; k < thresholds.size(); ++k)
    if (std::abs(thresholds[k] - t) < 1e-9) return k;
  throw Error("eval --append-to", "IoU threshold " + std::to_string(t) + " was not scored");
}

nlohmann::json ap_at(const std::vector<server::ApResult>& ap, const std::vector<double>& thresholds,
                     double t) {
  const std::size_t k = index_of(thresholds, t);
  return k < ap.size() && ap[k].defined ? nlohmann::json(ap[k].value) : nlohmann::json(nullptr);
}

nlohmann::json ci_of(const server::Interval* ci) {
  return ci && ci->defined ? nlohmann::json::array({ci->lo, ci->hi}) : nlohmann::json(nullptr);
}

// ci of AP at threshold t (overall when bucket is empty), null without a bootstrap.
nlohmann::json ap_ci_at(const server::EvalSummary& s, const std::vector<double>& thresholds,
                        double t, const std::string& bucket = "") {
  if (!s.ci) return nullptr;
  const std::size_t k = index_of(thresholds, t);
  const auto& v = bucket.empty() ? s.ci->ap : s.ci->bucket.at(bucket);
  return ci_of(k < v.size() ? &v[k] : nullptr);
}

nlohmann::json iou_of(const server::EvalSummary& s, SegClass c) {
  const auto& r = s.seg[scored_index(c)];
  return r.defined ? nlohmann::json(r.iou) : nlohmann::json(nullptr);
}

nlohmann::json iou_ci_of(const server::EvalSummary& s, SegClass c) {
  return s.ci ? ci_of(&s.ci->seg[scored_index(c)]) : nlohmann::json(nullptr);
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
  for (const double t : {0.5, 0.7}) {
    const std::string k = "ap" + std::to_string(static_cast<int>(std::lround(t * 100)));
    m[k] = ap_at(s.ap, thresholds, t);
    m[k + "_ci"] = ap_ci_at(s, thresholds, t);
    if (!s.operating.empty()) {  // at the method's operating score threshold
      const auto& op = s.operating[index_of(thresholds, t)];
      m["precision" + k.substr(2)] = op.defined ? nlohmann::json(op.precision) : nullptr;
      m["recall" + k.substr(2)] = op.defined ? nlohmann::json(op.recall) : nullptr;
    }
  }
  // The same frames split by partners heard, so fusion is judged where it can act.
  for (const auto& [bucket, b] : s.by_partners) {
    m["by_partners"][bucket] = {{"frames", b.frames},
                                {"ap50", ap_at(b.ap, thresholds, 0.5)},
                                {"ap50_ci", ap_ci_at(s, thresholds, 0.5, bucket)},
                                {"ap70", ap_at(b.ap, thresholds, 0.7)},
                                {"ap70_ci", ap_ci_at(s, thresholds, 0.7, bucket)}};
  }
  m["iou_vehicle"] = iou_of(s, SegClass::kVehicle);
  m["iou_vehicle_ci"] = iou_ci_of(s, SegClass::kVehicle);
  m["iou_road"] = iou_of(s, SegClass::kRoad);
  m["iou_road_ci"] = iou_ci_of(s, SegClass::kRoad);
  m["iou_lane"] = iou_of(s, SegClass::kLane);
  m["iou_lane_ci"] = iou_ci_of(s, SegClass::kLane);
  if (s.ci) m["bootstrap"] = {{"replicates", s.ci->replicates}, {"seed", s.ci->seed}};
  m["time_steps"] = s.time_steps;
  m["perturbation"] = {{"pose_noise_m", info.perturbation.pose_noise_m},
                       {"pose_noise_deg", info.perturbation.pose_noise_deg},
                       {"latency_steps", info.perturbation.latency_steps},
                       {"skip_first_steps", info.perturbation.skip_first_steps}};
  m["kb_per_message"] = s.bytes_per_message ? s.bytes_per_message->mean / 1024.0 : 0.0;
  m["messages"] = s.bytes_per_message ? s.bytes_per_message->count : 0;
  m["method"] = info.method;
  m["frames"] = s.frames;
  m["data"] = info.data;
  m["split"] = info.split;
  m["eval_json"] = info.full_eval_json;
  nlohmann::json settings = nlohmann::json::parse(info.settings_json);
  settings.erase("config");  // the full config stays in the per-run eval.json
  m["settings"] = settings;
  all[info.key] = m;

  write_file_atomic(path, all.dump(2) + "\n");
}

}  // namespace coopsim::cli
