#include "coopsim/common/cpu_isa.hpp"

#include <cstdlib>
#include <fstream>
#include <mutex>

#include "coopsim/common/error.hpp"

namespace coopsim {

namespace {

constexpr const char* kCapVariable = "COOPSIM_MAX_ISA";

struct CapState {
  CpuIsa in_use = CpuIsa::kPortable;
  bool capped = false;
};

// Read once: later changes of the environment do not move a running process between
// paths (a run must not switch kernels half-way).
const CapState& cap_state() {
  static const CapState state = [] {
    CapState s;
    s.in_use = cpu_isa_detected();
    const char* v = std::getenv(kCapVariable);
    if (!v || !*v || std::string(v) == "native") return s;
    const CpuIsa cap = cpu_isa_from_name(v, kCapVariable);
    if (!cpu_has_isa(cap)) {
      throw UsageError(kCapVariable, std::string("this CPU has no ") + cpu_isa_name(cap) +
                                         " (best: " + cpu_isa_name(cpu_isa_detected()) + ")");
    }
    s.in_use = cap;
    s.capped = true;
    return s;
  }();
  return state;
}

void set_unless_set(const char* name, const char* value) {
  setenv(name, value, /*overwrite=*/0);
}

const char* env_or(const char* name, const char* fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

}  // namespace

const char* cpu_isa_name(CpuIsa isa) {
  switch (isa) {
    case CpuIsa::kPortable:
      return "portable";
    case CpuIsa::kAvx2:
      return "avx2";
    case CpuIsa::kAvx512:
      return "avx512";
  }
  return "portable";
}

CpuIsa cpu_isa_from_name(const std::string& name, const std::string& where) {
  for (CpuIsa isa : {CpuIsa::kPortable, CpuIsa::kAvx2, CpuIsa::kAvx512}) {
    if (name == cpu_isa_name(isa)) return isa;
  }
  throw UsageError(where, "unknown instruction-set level '" + name +
                              "' (expected portable, avx2, avx512 or native)");
}

CpuIsa cpu_isa_detected() {
  __builtin_cpu_init();
  const bool avx512 = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
                      __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
  const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                    __builtin_cpu_supports("bmi2");
  if (avx512 && avx2) return CpuIsa::kAvx512;
  if (avx2) return CpuIsa::kAvx2;
  return CpuIsa::kPortable;
}

bool cpu_has_isa(CpuIsa isa) {
  return static_cast<int>(isa) <= static_cast<int>(cpu_isa_detected());
}

CpuIsa cpu_isa_in_use() {
  return cap_state().in_use;
}

bool cpu_isa_capped() {
  return cap_state().capped;
}

std::string embree_isa_config(CpuIsa isa) {
  if (isa == cpu_isa_detected()) return "";
  switch (isa) {
    case CpuIsa::kPortable:
      return "max_isa=sse2";
    case CpuIsa::kAvx2:
      return "max_isa=avx2";
    case CpuIsa::kAvx512:
      return "max_isa=avx512";
  }
  return "";
}

void export_library_isa_caps() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (!cpu_isa_capped()) return;
    const CpuIsa isa = cpu_isa_in_use();
    // ATen: "default" is its non-vectorised (baseline) build of every kernel.
    set_unless_set("ATEN_CPU_CAPABILITY", isa == CpuIsa::kPortable ? "default"
                                          : isa == CpuIsa::kAvx2   ? "avx2"
                                                                   : "avx512");
    const char* dnnl = isa == CpuIsa::kPortable ? "SSE41"
                       : isa == CpuIsa::kAvx2   ? "AVX2"
                                                : "AVX512_CORE";
    set_unless_set("ONEDNN_MAX_CPU_ISA", dnnl);
    set_unless_set("DNNL_MAX_CPU_ISA", dnnl);
  });
}

std::string cpu_model_name() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos && colon + 2 <= line.size()) return line.substr(colon + 2);
    }
  }
  return "unknown";
}

std::string cpu_isa_report() {
  std::string r = "cpu " + cpu_model_name() + ", detected " + cpu_isa_name(cpu_isa_detected()) +
                  ", in use " + cpu_isa_name(cpu_isa_in_use());
  if (cpu_isa_capped()) r += std::string(" (") + kCapVariable + ")";
  r += std::string(", aten ") + env_or("ATEN_CPU_CAPABILITY", "native") + ", onednn " +
       env_or("ONEDNN_MAX_CPU_ISA", "native") + ", openblas " +
       env_or("OPENBLAS_CORETYPE", "native");
  return r;
}

}  // namespace coopsim
