// The libsumo transport: SUMO runs inside this process (libsumocpp), stepped and read
// through libsumo's C++ API, which is the same code SUMO's TraCI server calls for a
// socket client (so both transports see the same values, bit for bit).
//
// Built as a module (libcoopsim_libsumo.so) that sim_bridge loads with dlopen only when
// a headless run starts: libsumocpp pulls in ~200 shared libraries (GDAL, FFmpeg, OSG)
// and ~0.4 s of loading that `coopsim version`, `world`, `server` must not pay.
//
// libsumo holds one simulation per process (its state is global): opening a second
// link while one is open is refused. SUMO writes its warnings and errors to stderr;
// while this link is inside a SUMO call, stderr is pointed at the run's SUMO log, so
// the terminal stays clean and a failure can quote what SUMO said. (Another thread
// writing to stderr at that moment lands in the log too.)
#include <fcntl.h>
#include <libsumo/libsumo.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <unordered_set>

#include "log_tail.hpp"
#include "sumo_link.hpp"

namespace coopsim::sim_bridge {

namespace {

std::atomic<bool> g_open{false};  // libsumo's one simulation per process

// SUMO's messages span lines ("Error: ...\n The route can not be build."): one line.
std::string one_line(const char* text) {
  std::string out;
  bool space = false;
  for (const char* c = text; *c != '\0'; ++c) {
    const bool blank = *c == '\n' || *c == '\r' || *c == ' ' || *c == '\t';
    if (blank) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += *c;
  }
  return out;
}

// Points stderr at the SUMO log for the lifetime of one SUMO call.
class StderrToLog {
 public:
  StderrToLog(int log_fd, int saved_fd) : saved_fd_(saved_fd) {
    // Without a saved copy stderr could not be put back: then SUMO writes to it.
    if (log_fd >= 0 && saved_fd >= 0) active_ = ::dup2(log_fd, STDERR_FILENO) >= 0;
  }
  ~StderrToLog() {
    if (active_) ::dup2(saved_fd_, STDERR_FILENO);
  }
  StderrToLog(const StderrToLog&) = delete;
  StderrToLog& operator=(const StderrToLog&) = delete;

 private:
  int saved_fd_;
  bool active_ = false;
};

class LibsumoLink final : public SumoLink {
 public:
  explicit LibsumoLink(const SumoStartOptions& o) : log_path_(o.log_path) {
    if (g_open.exchange(true)) {
      throw std::runtime_error(
          "libsumo runs one simulation per process and one is already open here (use the "
          "socket transport, --sumo-transport socket, for several SUMOs in one process)");
    }
    log_fd_ = ::open(log_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND | O_CLOEXEC, 0644);
    if (log_fd_ < 0) {
      g_open = false;
      throw std::runtime_error("cannot write the SUMO log " + log_path_ + ": " +
                               std::strerror(errno));
    }
    saved_stderr_ = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 0);
    std::vector<std::string> args = {"-c", o.sumocfg_path};
    args.insert(args.end(), o.args.begin(), o.args.end());
    try {
      call([&] { libsumo::Simulation::load(args); });
      loaded_ = true;
    } catch (const std::exception& e) {
      release();
      // call() has added SUMO's last words already.
      throw std::runtime_error(std::string("SUMO refused to load the configuration: ") + e.what());
    }
  }

  ~LibsumoLink() override { close(); }

  bool step(SumoStepRecord& out) override {
    // SUMO's end time does not stop a simulation a client drives (over TraCI neither,
    // measured with SUMO 1.15): the caller decides how many steps to run, so this
    // transport never reports an end of its own.
    call([&] {
      libsumo::Simulation::step();
      out.sim_time_s = libsumo::Simulation::getTime();
      out.departed = libsumo::Simulation::getDepartedIDList();
      out.arrived = libsumo::Simulation::getArrivedIDList();
      out.colliding = libsumo::Simulation::getCollidingVehiclesIDList();
      const std::unordered_set<std::string> arrived(out.arrived.begin(), out.arrived.end());
      out.vehicles.clear();
      out.vehicles.reserve(tracked_.size());
      // One pass: drop the arrived and those SUMO no longer knows (a subscription ends
      // the same way), read the others; what is kept stays in tracking order.
      std::size_t kept = 0;
      for (std::size_t i = 0; i < tracked_.size(); ++i) {
        SumoVehicleRecord& t = tracked_[i];
        if (arrived.count(t.id) != 0 || !read_dynamic(t)) continue;
        out.vehicles.push_back(t);
        if (kept != i) tracked_[kept] = std::move(t);
        ++kept;
      }
      tracked_.resize(kept);
    });
    return true;
  }

  void track(const std::vector<std::string>& ids, std::vector<SumoVehicleRecord>& out) override {
    call([&] {
      for (const auto& id : ids) {
        // Type and size are the vType's, fixed for the trip: read once, kept with the
        // vehicle's record (no lookup by id per step).
        SumoVehicleRecord r;
        r.id = id;
        r.type_id = libsumo::Vehicle::getTypeID(id);
        r.length_m = libsumo::Vehicle::getLength(id);
        r.width_m = libsumo::Vehicle::getWidth(id);
        r.height_m = libsumo::Vehicle::getHeight(id);
        if (!read_dynamic(r)) continue;
        tracked_.push_back(r);
        out.push_back(std::move(r));
      }
    });
  }

  void set_speed(const std::string& id, double speed_mps) override {
    call([&] { libsumo::Vehicle::setSpeed(id, speed_mps); });
  }

  void set_speed_mode(const std::string& id, int mode_bits) override {
    call([&] { libsumo::Vehicle::setSpeedMode(id, mode_bits); });
  }

  void collisions(std::vector<SumoCollisionRecord>& out) override {
    call([&] {
      for (const libsumo::TraCICollision& c : libsumo::Simulation::getCollisions()) {
        SumoCollisionRecord r;
        r.collider = c.collider;
        r.victim = c.victim;
        r.type = c.type;
        r.lane_id = c.lane;
        r.collider_speed_mps = c.colliderSpeed;
        r.victim_speed_mps = c.victimSpeed;
        out.push_back(std::move(r));
      }
    });
  }

  double sumo_time_s() const override { return sumo_time_s_; }
  std::string transport() const override { return "libsumo"; }

  void close() noexcept override {
    if (!loaded_) return;
    loaded_ = false;
    try {
      call([] { libsumo::Simulation::close(); });
    } catch (...) {
      // Nothing left to tell SUMO.
    }
    release();
  }

 private:
  // Runs one SUMO call with stderr in the log; libsumo's exceptions become
  // runtime_errors quoting SUMO's last words.
  template <class F>
  void call(F&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    const StderrToLog redirect(log_fd_, saved_stderr_);
    try {
      f();
    } catch (const std::exception& e) {  // TraCIException, FatalTraCIError, ProcessError
      sumo_time_s_ += seconds_since(t0);
      throw std::runtime_error(one_line(e.what()) + "; last lines of " + log_path_ + ": " +
                               detail::log_tail(log_path_, 3));
    }
    sumo_time_s_ += seconds_since(t0);
  }

  static double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }

  // The per-step variables; false when SUMO no longer knows the vehicle.
  static bool read_dynamic(SumoVehicleRecord& r) {
    try {
      const libsumo::TraCIPosition p = libsumo::Vehicle::getPosition3D(r.id);
      r.x_m = p.x;
      r.y_m = p.y;
      r.z_m = p.z;
      r.angle_deg = libsumo::Vehicle::getAngle(r.id);
      r.speed_mps = libsumo::Vehicle::getSpeed(r.id);
      r.lane_id = libsumo::Vehicle::getLaneID(r.id);
      r.slope_deg = libsumo::Vehicle::getSlope(r.id);
    } catch (const libsumo::TraCIException&) {
      return false;
    }
    return true;
  }

  void release() noexcept {
    if (log_fd_ >= 0) ::close(log_fd_);
    if (saved_stderr_ >= 0) ::close(saved_stderr_);
    log_fd_ = saved_stderr_ = -1;
    g_open = false;
  }

  std::string log_path_;
  int log_fd_ = -1, saved_stderr_ = -1;
  bool loaded_ = false;
  double sumo_time_s_ = 0.0;
  // Every tracked vehicle's last record (static attributes included), in tracking
  // order, like SUMO's subscriptions.
  std::vector<SumoVehicleRecord> tracked_;
};

}  // namespace

}  // namespace coopsim::sim_bridge

extern "C" __attribute__((visibility("default"))) coopsim::sim_bridge::SumoLink*
coopsim_open_libsumo_link(const coopsim::sim_bridge::SumoStartOptions& options) {
  return new coopsim::sim_bridge::LibsumoLink(options);
}
