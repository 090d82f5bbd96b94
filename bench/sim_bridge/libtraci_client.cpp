// The libtracicpp baseline for bridge_bench.sh: SUMO's own C++ TraCI client
// (libtracicpp.so, the libsumo API over a socket) doing the work of `coopsim bridge
// --sumo-transport socket`: the simulation subscribed to time and departed / arrived /
// colliding ids; every vehicle, at departure, subscribed to the five per-step
// variables and asked once for its type, length, width and height.
//   usage: bench_libtraci_client <sumocfg> <steps> <seed>
#include <libsumo/TraCIConstants.h>
#include <libsumo/libtraci.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <unordered_map>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s <sumocfg> <steps> <seed>\n", argv[0]);
    return 2;
  }
  const std::string cfg = argv[1];
  const int steps = std::stoi(argv[2]);
  const auto t0 = std::chrono::steady_clock::now();
  try {
    libtraci::Simulation::start({"sumo", "-c", cfg, "--seed", argv[3], "--step-length", "0.1",
                                 "--collision.action", "warn", "--collision.check-junctions",
                                 "true", "--no-step-log", "true", "--verbose", "false",
                                 "--duration-log.disable", "true", "--no-warnings", "true"});
    const std::vector<int> sim_vars = {libsumo::VAR_TIME, libsumo::VAR_DEPARTED_VEHICLES_IDS,
                                       libsumo::VAR_ARRIVED_VEHICLES_IDS,
                                       libsumo::VAR_COLLIDING_VEHICLES_IDS};
    libtraci::Simulation::subscribe(sim_vars);
    const std::vector<int> vars = {libsumo::VAR_POSITION3D, libsumo::VAR_ANGLE, libsumo::VAR_SPEED,
                                   libsumo::VAR_LANE_ID, libsumo::VAR_SLOPE};
    struct Static {
      std::string type;
      double length, width, height;
    };
    std::unordered_map<std::string, Static> statics;
    std::size_t reads = 0;
    for (int i = 0; i < steps; ++i) {
      libtraci::Simulation::step();
      for (const std::string& id : libtraci::Simulation::getDepartedIDList()) {
        libtraci::Vehicle::subscribe(id, vars);
        statics[id] = Static{libtraci::Vehicle::getTypeID(id), libtraci::Vehicle::getLength(id),
                             libtraci::Vehicle::getWidth(id), libtraci::Vehicle::getHeight(id)};
      }
      reads += libtraci::Vehicle::getAllSubscriptionResults().size();
    }
    libtraci::Simulation::close();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%.3f s, %zu vehicles, %zu vehicle reads\n", s, statics.size(), reads);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "libtraci: %s\n", e.what());
    return 1;
  }
  return 0;
}
