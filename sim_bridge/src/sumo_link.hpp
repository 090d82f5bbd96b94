#pragma once
// Private: one connection to one SUMO simulation, whatever carries it.
//
// SimBridge talks to SUMO only through this interface. Two transports implement it:
//   SocketLink  (socket_link.cpp): our TraCI client over TCP, to a `sumo` child we
//               launch or to a running SUMO (--traci HOST:PORT);
//   libsumo     (libsumo/libsumo_link.cpp): SUMO in this process, loaded with dlopen
//               (libsumo_loader.cpp) so that commands which never step SUMO do not pay
//               for libsumo's ~200 shared libraries.
// Both report SUMO's raw values (front-bumper position, angle clockwise from north):
// the conversion to coopsim's frame happens once, in SimBridge (sumo_frames.hpp).
//
// This header is shared with the libsumo module, which does not link coopsim_common:
// keep it free of anything but the standard library. Errors are thrown as
// std::runtime_error (SimBridge adds the scenario and the step).
#include <memory>
#include <string>
#include <vector>

namespace coopsim::sim_bridge {

// One vehicle as SUMO reports it.
struct SumoVehicleRecord {
  std::string id, type_id, lane_id;
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;  // front bumper centre, net frame
  double angle_deg = 0.0;                  // clockwise from north
  double slope_deg = 0.0, speed_mps = 0.0;
  double length_m = 0.0, width_m = 0.0, height_m = 0.0;  // the vType's, fixed per trip
};

struct SumoCollisionRecord {
  std::string collider, victim, type, lane_id;
  double collider_speed_mps = 0.0, victim_speed_mps = 0.0;
};

// What one simulation step changed.
struct SumoStepRecord {
  double sim_time_s = 0.0;
  std::vector<std::string> departed, arrived, colliding;
  // Every tracked vehicle still in the simulation, in the order it was tracked.
  std::vector<SumoVehicleRecord> vehicles;
};

// How SUMO is started (for a transport that starts it).
struct SumoStartOptions {
  std::string sumocfg_path;
  std::string log_path;           // SUMO's messages (warnings, errors)
  std::vector<std::string> args;  // simulation options after -c (sumo_simulation_args)
};

class SumoLink {
 public:
  virtual ~SumoLink() = default;

  // Advances SUMO by one step into `out`. Returns false, leaving `out` alone, when SUMO
  // has ended the simulation by itself (a SUMO that exited cleanly under a socket
  // client; SUMO's end time does not end a simulation a client drives).
  virtual bool step(SumoStepRecord& out) = 0;
  // Starts tracking `ids` (this step's departures) and appends their records to `out`.
  virtual void track(const std::vector<std::string>& ids, std::vector<SumoVehicleRecord>& out) = 0;
  virtual void set_speed(const std::string& id, double speed_mps) = 0;  // < 0: SUMO's again
  virtual void set_speed_mode(const std::string& id, int mode_bits) = 0;
  // SUMO's collision list of the last step.
  virtual void collisions(std::vector<SumoCollisionRecord>& out) = 0;
  // Wall time spent inside SUMO calls (TraCI round trips, or libsumo calls).
  virtual double sumo_time_s() const = 0;
  virtual std::string transport() const = 0;  // "libsumo" or "socket"
  // Ends the simulation; idempotent and never throws.
  virtual void close() noexcept = 0;
};

// The libsumo module's one entry point (extern "C", resolved with dlsym).
using OpenLibsumoLinkFn = SumoLink* (*)(const SumoStartOptions& options);
inline constexpr const char* kOpenLibsumoLinkSymbol = "coopsim_open_libsumo_link";

}  // namespace coopsim::sim_bridge
