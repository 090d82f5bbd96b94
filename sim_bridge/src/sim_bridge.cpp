#include "coopsim/sim_bridge/sim_bridge.hpp"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/sumo_frames.hpp"
#include "coopsim/sim_bridge/sumo_process.hpp"
#include "libsumo_loader.hpp"
#include "socket_link.hpp"

namespace coopsim::sim_bridge {

namespace {

std::string temp_log_path() {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path();
  return (dir /
          ("coopsim-sumo-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".log"))
      .string();
}

// The socket-only settings decide the transport before the requested one does.
SumoTransport transport_for(const SimBridgeOptions& o) {
  if (!o.traci_address.empty() || !o.sumo_binary.empty() || o.num_clients > 1 || o.client_order > 0)
    return SumoTransport::kSocket;
  return o.transport;
}

TraciConnectOptions connect_options(const SimBridgeOptions& o) {
  TraciConnectOptions c;
  c.timeout_s = o.sumo_timeout_s.value_or(kDefaultSumoTimeoutS);
  c.reply_timeout_s = c.timeout_s;
  c.stop = o.stop;
  c.order = o.client_order;
  return c;
}

VehicleState to_vehicle_state(SumoVehicleRecord& r) {
  VehicleState v;
  v.id = std::move(r.id);
  v.type_id = std::move(r.type_id);
  v.lane_id = std::move(r.lane_id);
  v.speed_mps = r.speed_mps;
  v.box.length_m = r.length_m;
  v.box.width_m = r.width_m;
  v.box.height_m = r.height_m;
  v.box.pose =
      sumo_front_to_centre(Vec3{r.x_m, r.y_m, r.z_m}, r.angle_deg, r.slope_deg, r.length_m);
  return v;
}

}  // namespace

const char* to_string(SumoTransport t) {
  return t == SumoTransport::kLibsumo ? "libsumo" : "socket";
}

std::optional<SumoTransport> parse_sumo_transport(std::string_view name) {
  if (name == "libsumo") return SumoTransport::kLibsumo;
  if (name == "socket") return SumoTransport::kSocket;
  return std::nullopt;
}

void check_sumo_timeout(double timeout_s) {
  if (!(timeout_s > 0.0 && timeout_s <= kMaxSumoTimeoutS))
    throw UsageError("--sumo-timeout-s", "must be in (0, 86400] seconds");
}

void check_sumo_timeout_transport(const std::optional<double>& timeout_s, SumoTransport transport) {
  if (timeout_s && transport == SumoTransport::kLibsumo)
    throw UsageError("--sumo-timeout-s",
                     "needs --sumo-transport socket: libsumo runs SUMO's step in this process, "
                     "where a stuck step cannot be ended safely, so it would be ignored");
}

SimBridge::SimBridge(const ScenarioManifest& manifest, const SimBridgeOptions& options)
    : manifest_(manifest),
      options_(options),
      record_(std::make_unique<SumoStepRecord>()),
      selector_(manifest.cavs) {
  if (options.cav_count && options.cav_rate)
    throw UsageError("--cavs", "and --cav-rate both choose the CAVs: give one");
  if (options.cav_rate) {
    if (!(*options.cav_rate > 0.0 && *options.cav_rate <= 1.0))
      throw UsageError("--cav-rate", "must be in (0, 1]");
    CavSelection sel;
    sel.mode = CavMode::kRate;
    sel.rate = *options.cav_rate;
    sel.seed = manifest.cavs.seed;
    selector_ = CavSelector(sel);
  }
  if (options.cav_count) {
    if (*options.cav_count < 0) throw UsageError("--cavs", "must be >= 0");
    CavSelection sel;
    sel.mode = CavMode::kCount;
    sel.count = *options.cav_count;
    selector_ = CavSelector(sel);
  }
  if (options.sumo_timeout_s) check_sumo_timeout(*options.sumo_timeout_s);
  check_sumo_timeout_transport(options.sumo_timeout_s, transport_for(options));
  connect(options);
}

SimBridge::~SimBridge() {
  close();
}

void SimBridge::connect(const SimBridgeOptions& o) {
  transport_ = transport_for(o);
  if (!o.traci_address.empty()) {
    SocketLinkOptions s;
    s.traci_address = o.traci_address;
    s.connect = connect_options(o);
    s.static_attributes_once = o.static_attributes_once;
    where_ = "--traci " + o.traci_address;
    link_ = std::make_unique<SocketLink>(s);
    return;
  }
  const std::uint64_t seed = o.seed.value_or(manifest_.seed);
  const double step_length_s = o.step_length_s.value_or(manifest_.step_length_s);
  if (!(step_length_s > 0.0)) throw UsageError("--step-length", "must be > 0");
  where_ = manifest_.sumocfg_path;
  log_path_ = o.log_path.empty() ? temp_log_path() : o.log_path;
  if (transport_ == SumoTransport::kLibsumo) {
    // SumoProcess checks this for the socket transport, before it forks.
    if (!std::ifstream(manifest_.sumocfg_path).good())
      throw Error(manifest_.sumocfg_path, "SUMO config not readable");
    SumoStartOptions start;
    start.sumocfg_path = manifest_.sumocfg_path;
    start.log_path = log_path_;
    start.args = sumo_simulation_args(seed, step_length_s);
    link_ = open_libsumo_link(start);
    return;
  }
  SocketLinkOptions s;
  s.launch.sumo_binary = o.sumo_binary.empty() ? default_sumo_binary() : o.sumo_binary;
  s.launch.sumocfg_path = manifest_.sumocfg_path;
  s.launch.seed = seed;
  s.launch.step_length_s = step_length_s;
  s.launch.num_clients = o.num_clients;
  s.launch.log_path = log_path_;
  s.connect = connect_options(o);
  s.static_attributes_once = o.static_attributes_once;
  link_ = std::make_unique<SocketLink>(s);
}

template <class F>
void SimBridge::guarded(const char* what, F&& f) {
  try {
    f();
  } catch (const Error&) {
    throw;  // already names where (the socket transport's errors)
  } catch (const std::exception& e) {
    throw Error(where_, std::string("SUMO (") + to_string(transport_) + ") failed " + what +
                            " at step " + std::to_string(world_.step + 1) + ": " + e.what());
  }
}

void SimBridge::append_vehicles(std::vector<SumoVehicleRecord>& records) {
  for (SumoVehicleRecord& r : records) {
    VehicleState v = to_vehicle_state(r);
    v.is_cav = cavs_.count(v.id) != 0;
    world_.vehicles.push_back(std::move(v));
  }
}

const WorldState& SimBridge::step() {
  if (ended_) return world_;
  SumoStepRecord& rec = *record_;
  bool stepped = false;
  guarded("stepping", [&] { stepped = link_->step(rec); });
  if (!stepped) {
    ended_ = true;  // SUMO reached its end time
    return world_;
  }
  world_.vehicles.clear();
  world_.collisions.clear();
  world_.sim_time_s = rec.sim_time_s;
  world_.departed.swap(rec.departed);
  world_.arrived.swap(rec.arrived);
  world_.colliding.swap(rec.colliding);
  append_vehicles(rec.vehicles);
  ++world_.step;
  if (!world_.departed.empty()) {
    std::vector<std::string> new_cavs;
    for (const auto& id : world_.departed) {
      if (selector_.on_departure(id)) {
        cavs_.insert(id);
        new_cavs.push_back(id);
      }
    }
    std::vector<SumoVehicleRecord> fresh;
    guarded("tracking departures", [&] { link_->track(world_.departed, fresh); });
    append_vehicles(fresh);
    if (options_.closed_loop) {
      guarded("handing CAVs over", [&] {
        for (const auto& id : new_cavs) link_->set_speed_mode(id, options_.cav_speed_mode);
      });
    }
  }
  if (selector_.picks_later()) pick_group();
  for (const auto& id : world_.arrived) cavs_.erase(id);
  if (!world_.colliding.empty()) {
    std::vector<SumoCollisionRecord> list;
    guarded("reading collisions", [&] { link_->collisions(list); });
    for (SumoCollisionRecord& c : list) {
      world_.collisions.push_back(Collision{std::move(c.collider), std::move(c.victim),
                                            std::move(c.type), std::move(c.lane_id),
                                            c.collider_speed_mps, c.victim_speed_mps});
    }
  }
  stats_.vehicles_seen += static_cast<std::int64_t>(world_.departed.size());
  stats_.max_concurrent = std::max<std::int64_t>(stats_.max_concurrent,
                                                 static_cast<std::int64_t>(world_.vehicles.size()));
  stats_.collisions += static_cast<std::int64_t>(world_.collisions.size());
  return world_;
}

void SimBridge::pick_group() {
  std::vector<std::string> ids;
  std::vector<Vec2> positions;
  for (const VehicleState& v : world_.vehicles) {
    ids.push_back(v.id);
    positions.push_back(Vec2{v.box.pose.x_m, v.box.pose.y_m});
  }
  const std::vector<std::string> picked = selector_.pick_nearest(world_.step, ids, positions);
  if (picked.empty()) return;
  cavs_.insert(picked.begin(), picked.end());
  for (VehicleState& v : world_.vehicles) v.is_cav = cavs_.count(v.id) != 0;
  if (options_.closed_loop) {
    guarded("handing CAVs over", [&] {
      for (const auto& id : picked) link_->set_speed_mode(id, options_.cav_speed_mode);
    });
  }
}

void SimBridge::set_cav_speed(const std::string& id, double speed_mps) {
  if (!is_cav(id)) throw Error("set_cav_speed", "'" + id + "' is not a CAV in the simulation");
  if (!std::isfinite(speed_mps) || speed_mps < 0.0) {
    throw Error("set_cav_speed", "speed for '" + id + "' must be finite and >= 0");
  }
  guarded("setting a CAV's speed", [&] { link_->set_speed(id, speed_mps); });
}

BridgeStats SimBridge::stats() const {
  BridgeStats s = stats_;
  s.cavs = selector_.selected();
  s.traci_time_s = link_ ? link_->sumo_time_s() : 0.0;
  return s;
}

int SimBridge::sumo_pid() const {
  const auto* socket = dynamic_cast<const SocketLink*>(link_.get());
  return socket ? socket->sumo_pid() : -1;
}

TraciClient& SimBridge::client() {
  auto* socket = dynamic_cast<SocketLink*>(link_.get());
  if (!socket)
    throw Error(where_, "no TraCI client: this bridge runs SUMO in-process (libsumo transport)");
  return socket->client();
}

void SimBridge::close() {
  if (link_) link_->close();
}

}  // namespace coopsim::sim_bridge
