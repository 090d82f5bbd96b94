# SUMO side: TraCI client, SUMO process, scenario manifests, static world, world state.
# Must not know torch, Embree or DDS.
coopsim_add_component(NAME sim_bridge
  PUBLIC_DEPS coopsim_common
  PRIVATE_DEPS pugixml::pugixml ZLIB::ZLIB nlohmann_json::nlohmann_json)
