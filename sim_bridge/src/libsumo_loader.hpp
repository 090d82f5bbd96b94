#pragma once
// Private: opens the libsumo transport (SUMO in this process). The module
// (libcoopsim_libsumo.so, built from sim_bridge/libsumo/) is loaded with dlopen on the
// first call, so nothing else in coopsim depends on libsumo's ~200 shared libraries.
// The module is looked up at $COOPSIM_LIBSUMO_MODULE, else where the build put it.
#include <memory>

#include "sumo_link.hpp"

namespace coopsim::sim_bridge {

// Throws coopsim::Error when the module cannot be loaded, when another libsumo
// simulation is open in this process, or when SUMO refuses the configuration.
std::unique_ptr<SumoLink> open_libsumo_link(const SumoStartOptions& options);

// Where the module is looked for.
std::string libsumo_module_path();

}  // namespace coopsim::sim_bridge
