#include "libsumo_loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>

#include "coopsim/common/error.hpp"

namespace coopsim::sim_bridge {

namespace {

// Loaded once and never unloaded: libsumo keeps global state and registers exit
// handlers, which must outlive every link.
OpenLibsumoLinkFn load_module() {
  static std::mutex mu;
  static OpenLibsumoLinkFn open = nullptr;
  const std::lock_guard<std::mutex> lock(mu);
  if (open) return open;
  const std::string path = libsumo_module_path();
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = ::dlerror();
    throw Error("libsumo transport", "cannot load " + path + " (" + (why ? why : "?") +
                                         "); install Debian's sumo package (libsumocpp.so) or "
                                         "use --sumo-transport socket");
  }
  open = reinterpret_cast<OpenLibsumoLinkFn>(::dlsym(handle, kOpenLibsumoLinkSymbol));
  if (!open) throw Error(path, std::string("no symbol ") + kOpenLibsumoLinkSymbol);
  return open;
}

}  // namespace

std::string libsumo_module_path() {
  const char* env = std::getenv("COOPSIM_LIBSUMO_MODULE");
  if (env != nullptr && *env != '\0') return env;
  return COOPSIM_LIBSUMO_MODULE_PATH;
}

std::unique_ptr<SumoLink> open_libsumo_link(const SumoStartOptions& options) {
  const OpenLibsumoLinkFn open = load_module();
  try {
    return std::unique_ptr<SumoLink>(open(options));
  } catch (const std::exception& e) {
    throw Error(options.sumocfg_path, std::string("libsumo: ") + e.what());
  }
}

}  // namespace coopsim::sim_bridge
