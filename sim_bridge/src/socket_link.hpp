#pragma once
// Private: the socket transport. Our TraCI client (traci_client.hpp) talks to a
// `sumo` child we launch (SumoProcess, stdout/stderr in the run's SUMO log) or to a
// SUMO someone else runs (--traci HOST:PORT: sumo-gui, multi-client co-simulation,
// another machine). Each vehicle is subscribed at departure, so a step is one round
// trip whatever the vehicle count.
//
// Unlike libsumo, SUMO runs in its own process here: a SUMO crash is reported (with the
// tail of its log) and cannot take coopsim down.
#include <memory>
#include <string>

#include "coopsim/sim_bridge/sumo_process.hpp"
#include "coopsim/sim_bridge/traci_client.hpp"
#include "coopsim/sim_bridge/traci_error.hpp"
#include "sumo_link.hpp"
#include "world_state_decode.hpp"

namespace coopsim::sim_bridge {

struct SocketLinkOptions {
  // Launch: the child's options (sumocfg, seed, step length, clients, log). Ignored
  // when `traci_address` is set.
  SumoLaunchOptions launch;
  std::string traci_address;  // "host:port": attach instead of launching
  TraciConnectOptions connect;
  bool static_attributes_once = true;  // see SimBridgeOptions
};

class SocketLink final : public SumoLink {
 public:
  // Throws coopsim::Error naming the config (launch) or the address (attach).
  explicit SocketLink(const SocketLinkOptions& options);
  ~SocketLink() override;

  bool step(SumoStepRecord& out) override;
  void track(const std::vector<std::string>& ids, std::vector<SumoVehicleRecord>& out) override;
  void set_speed(const std::string& id, double speed_mps) override;
  void set_speed_mode(const std::string& id, int mode_bits) override;
  void collisions(std::vector<SumoCollisionRecord>& out) override;
  double sumo_time_s() const override { return client_ ? client_->traci_time_s() : 0.0; }
  std::string transport() const override { return "socket"; }
  void close() noexcept override;

  TraciClient& client() { return *client_; }
  int sumo_pid() const { return process_ ? static_cast<int>(process_->pid()) : -1; }

 private:
  // A TraCI failure: SUMO's exit status and log tail when we launched it (a SUMO that
  // timed out is killed first). `stepping`: it failed advancing to the next step.
  [[noreturn]] void fail(const TraciError& cause, bool stepping = false);

  SocketLinkOptions options_;
  std::string where_;
  std::unique_ptr<SumoProcess> process_;  // declared before client_: destroyed after it
  std::unique_ptr<TraciClient> client_;
  StaticCache statics_;
  long long steps_done_ = 0;
};

}  // namespace coopsim::sim_bridge
