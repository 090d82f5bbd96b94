// libFuzzer target: the scenario manifest (sim_bridge's load_scenario on a
// scenario.yaml) and the sections its owners parse from it (raycast's lidar block,
// comm's connectivity block), as `coopsim run` reads them (agent/src/run_setup.cpp).
//
// Each input is a manifest's text, written as scenario.yaml into a scratch folder that
// also holds `scenario.sumocfg` (naming a tiny `scenario.net.xml`), so that inputs
// saying `sumocfg: scenario.sumocfg` get past the file checks to every other key (the
// seeds are the shipped manifests with that one line changed: corpus/README.md).
#include <cstring>
#include <utility>

#include "coopsim/comm/connectivity_config.hpp"
#include "coopsim/raycast/lidar_config.hpp"
#include "coopsim/sim_bridge/scenario_manifest.hpp"
#include "fuzz_input.hpp"

namespace {

const char kSumocfg[] =
    "<configuration><input><net-file value=\"scenario.net.xml\"/></input></configuration>\n";
const char kNetHead[] =
    "<!-- generated on 2024 by Eclipse SUMO netconvert Version 1.15.0 -->\n"
    "<net version=\"1.9\"></net>\n";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace coopsim;
  if (size > fuzz::kMaxInputBytes) return -1;
  static const fuzz::ScratchFile file("scenario.yaml");
  static const bool siblings_written = [] {
    for (const auto& [name, text] :
         {std::pair{"scenario.sumocfg", kSumocfg}, std::pair{"scenario.net.xml", kNetHead}}) {
      fuzz::ScratchFile::write((file.dir() / name).string(),
                               reinterpret_cast<const std::uint8_t*>(text), std::strlen(text));
    }
    return true;
  }();
  (void)siblings_written;
  file.write(data, size);
  fuzz::expect_ok_or_error([&] {
    const sim_bridge::ScenarioManifest m = sim_bridge::load_scenario(file.path());
    YamlReader lidar_yaml(m.lidar, m.manifest_path, "lidar");
    raycast::load_lidar_config(lidar_yaml);
    YamlReader conn_yaml(m.connectivity, m.manifest_path, "connectivity");
    comm::load_connectivity(conn_yaml);
    for (int step : {0, m.duration_steps / 2, m.duration_steps - 1}) (void)m.split_of(step);
  });
  return 0;
}
