// The two SUMO transports against each other with the real SUMO: libsumo (in this
// process) and the socket client (a `sumo` child) must give identical worlds for the
// same scenario and seed, in closed loop too, and a SUMO error in-process must end in
// a clear coopsim::Error, like the socket transport's.
//
// libsumo holds one simulation per process: every test closes its libsumo bridge
// before it opens the next.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <sstream>

#include "bridge_test_util.hpp"
#include "coopsim/common/error.hpp"
#include "coopsim/sim_bridge/sim_bridge.hpp"

namespace coopsim::sim_bridge {
namespace {

std::string urban_grid() {
  return std::string(COOPSIM_SOURCE_DIR) + "/scenarios/urban_grid/scenario.yaml";
}

// Every field of a world, doubles printed exactly (%a), so two runs compare as text
// and a failure shows the first line that differs.
std::string dump(const WorldState& w) {
  std::ostringstream o;
  char buf[512];
  std::snprintf(buf, sizeof buf, "step %lld t %a\n", static_cast<long long>(w.step), w.sim_time_s);
  o << buf;
  for (const auto& v : w.vehicles) {
    const Pose& p = v.box.pose;
    std::snprintf(buf, sizeof buf, "  %s %s %s cav%d x%a y%a z%a yaw%a pitch%a v%a l%a w%a h%a\n",
                  v.id.c_str(), v.type_id.c_str(), v.lane_id.c_str(), v.is_cav ? 1 : 0, p.x_m,
                  p.y_m, p.z_m, p.yaw_rad, p.pitch_rad, v.speed_mps, v.box.length_m, v.box.width_m,
                  v.box.height_m);
    o << buf;
  }
  for (const auto& id : w.departed) o << "  departed " << id << "\n";
  for (const auto& id : w.arrived) o << "  arrived " << id << "\n";
  for (const auto& id : w.colliding) o << "  colliding " << id << "\n";
  for (const auto& c : w.collisions) {
    std::snprintf(buf, sizeof buf, "  collision %s %s %s %s %a %a\n", c.collider.c_str(),
                  c.victim.c_str(), c.type.c_str(), c.lane_id.c_str(), c.collider_speed_mps,
                  c.victim_speed_mps);
    o << buf;
  }
  return o.str();
}

// Runs the scenario to its end (or max_steps), closed loop: every CAV is slowed to
// 60% of its speed every 10th step, so the commands travel through the transport too.
std::vector<std::string> run(const ScenarioManifest& m, SimBridgeOptions o, int max_steps,
                             int* ended_after) {
  o.closed_loop = true;
  std::vector<std::string> worlds;
  SimBridge bridge(m, o);
  for (int i = 0; i < max_steps; ++i) {
    const WorldState& w = bridge.step();
    if (bridge.ended()) break;
    worlds.push_back(dump(w));
    if (w.step % 10 == 0) {
      for (const auto& v : w.vehicles)
        if (v.is_cav) bridge.set_cav_speed(v.id, 0.6 * v.speed_mps);
    }
  }
  *ended_after = bridge.ended() ? static_cast<int>(worlds.size()) : -1;
  return worlds;
}

void expect_same_worlds(const ScenarioManifest& m, SimBridgeOptions base, int max_steps) {
  SimBridgeOptions in_process = base, socket = base;
  in_process.transport = SumoTransport::kLibsumo;
  socket.transport = SumoTransport::kSocket;
  int ended_libsumo = 0, ended_socket = 0;
  const auto a = run(m, in_process, max_steps, &ended_libsumo);
  const auto b = run(m, socket, max_steps, &ended_socket);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(ended_libsumo, ended_socket);
  std::size_t vehicles = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i], b[i]) << "worlds differ at step " << i + 1;
    vehicles += static_cast<std::size_t>(std::count(a[i].begin(), a[i].end(), '\n'));
  }
  EXPECT_GT(vehicles, a.size() * 5) << "a test that compares empty worlds proves nothing";
}

TEST(SumoTransport, LibsumoAndSocketGiveIdenticalWorlds) {
  // urban_grid past its end time (60 s): neither transport ends a simulation the client
  // drives. 58 vehicles at once, 5 CAVs under coopsim's speed commands.
  const ScenarioManifest m = load_scenario(urban_grid());
  SimBridgeOptions o;
  o.seed = 7;
  expect_same_worlds(m, o, 700);
}

TEST(SumoTransport, IdenticalWorldsWithStaticAttributesSubscribed) {
  const ScenarioManifest m = load_scenario(urban_grid());
  SimBridgeOptions o;
  o.seed = 3;
  o.static_attributes_once = false;
  expect_same_worlds(m, o, 200);
}

TEST(SumoTransport, IdenticalCollisions) {
  // The collision scenario with the follower forced into the leader.
  const ScenarioManifest m = testing::manifest_with_cavs("collision.sumocfg", {"lead", "follow"});
  for (const SumoTransport t : {SumoTransport::kLibsumo, SumoTransport::kSocket}) {
    SimBridgeOptions o;
    o.transport = t;
    o.closed_loop = true;
    o.cav_speed_mode = 0;
    SimBridge bridge(m, o);
    bridge.step();
    bridge.set_cav_speed("lead", 0.0);
    bridge.set_cav_speed("follow", 15.0);
    std::string seen;
    for (int i = 0; i < 80 && seen.empty(); ++i) {
      const WorldState& w = bridge.step();
      if (!w.collisions.empty()) seen = dump(w);
    }
    ASSERT_FALSE(seen.empty()) << to_string(t) << ": no collision";
    EXPECT_NE(seen.find("collision follow lead collision straight_0"), std::string::npos)
        << to_string(t) << "\n"
        << seen;
    EXPECT_EQ(bridge.stats().collisions, 1);
  }
}

TEST(SumoTransport, DefaultIsLibsumoAndSocketSettingsSelectTheSocket) {
  {
    SimBridge bridge(load_scenario(testing::scenario_path("pose.sumocfg")), SimBridgeOptions{});
    EXPECT_EQ(bridge.transport(), SumoTransport::kLibsumo);
    EXPECT_EQ(bridge.sumo_pid(), -1);
    EXPECT_THROW(bridge.client(), Error);
  }
  SimBridgeOptions named;
  named.sumo_binary = "sumo";
  SimBridge bridge(load_scenario(testing::scenario_path("pose.sumocfg")), named);
  EXPECT_EQ(bridge.transport(), SumoTransport::kSocket);
  EXPECT_GT(bridge.sumo_pid(), 0);
  EXPECT_EQ(parse_sumo_transport("libsumo"), SumoTransport::kLibsumo);
  EXPECT_EQ(parse_sumo_transport("socket"), SumoTransport::kSocket);
  EXPECT_FALSE(parse_sumo_transport("tcp").has_value());
}

TEST(SumoTransport, OneLibsumoSimulationPerProcess) {
  const ScenarioManifest m = load_scenario(testing::scenario_path("pose.sumocfg"));
  SimBridge first(m, SimBridgeOptions{});
  first.step();
  try {
    SimBridge second(m, SimBridgeOptions{});
    FAIL() << "a second libsumo simulation was opened";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("one simulation per process"), std::string::npos)
        << e.what();
  }
  // The socket transport still works next to it, and the first run is unharmed.
  SimBridge socket(m, testing::socket_options());
  socket.step();
  EXPECT_NEAR(first.step().sim_time_s, 0.2, 1e-9);
}

TEST(SumoTransport, InProcessConfigErrorQuotesSumo) {
  SimBridgeOptions o;
  o.log_path = ::testing::TempDir() + "libsumo_bad_config.log";
  const std::string cfg = testing::scenario_path("bad_missing_net.sumocfg");
  const std::string msg = testing::message_of([&] { SimBridge b(load_scenario(cfg), o); });
  EXPECT_NE(msg.find(cfg), std::string::npos) << msg;
  EXPECT_NE(msg.find("no_such_file.net.xml"), std::string::npos) << msg;  // SUMO's words
  EXPECT_NE(msg.find(o.log_path), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  // The process can load a good simulation afterwards.
  SimBridge good(load_scenario(testing::scenario_path("pose.sumocfg")), SimBridgeOptions{});
  EXPECT_NEAR(good.step().sim_time_s, 0.1, 1e-9);
}

TEST(SumoTransport, InProcessMidRunErrorNamesTheStep) {
  // midrun_error: a vehicle whose route names an unknown edge, read 1 s before its
  // departure at t = 3 s; SUMO refuses it while stepping.
  const ScenarioManifest m = load_scenario(testing::scenario_path("midrun_error.sumocfg"));
  for (const SumoTransport t : {SumoTransport::kLibsumo, SumoTransport::kSocket}) {
    SimBridgeOptions o;
    o.transport = t;
    SimBridge bridge(m, o);
    int done = 0;
    const std::string msg = testing::message_of([&] {
      for (; done < 100; ++done) bridge.step();
    });
    EXPECT_EQ(done, 10) << to_string(t) << ": " << msg;
    EXPECT_NE(msg.find("no_such_edge"), std::string::npos) << to_string(t) << ": " << msg;
    EXPECT_NE(msg.find("step 11"), std::string::npos) << to_string(t) << ": " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
  }
}

}  // namespace
}  // namespace coopsim::sim_bridge
