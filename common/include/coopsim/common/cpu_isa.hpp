#pragma once
// The one place that decides which x86 instruction-set level the product's
// CPU-dispatched code paths use, so that every path can be tested on any machine.
//
// Three parts of a run pick kernels by the CPU at run time: raycast's own compaction
// pass (portable / AVX2 / AVX-512), Embree's traversal kernels, and libtorch's
// (ATen's vectorised kernels and oneDNN's convolutions). Left alone, a machine with
// AVX-512 never runs the paths every other user gets. `COOPSIM_MAX_ISA` caps all of
// them at once, read once per process:
//
//   COOPSIM_MAX_ISA=portable   x86-64 baseline (SSE2): raycast scalar, Embree sse2,
//                              ATen "default", oneDNN SSE41
//   COOPSIM_MAX_ISA=avx2       what an AVX2-only CPU (e.g. AMD Zen 1-3) runs
//   COOPSIM_MAX_ISA=avx512     the AVX-512 paths (the CPU must have them)
//   unset / native             the best the CPU has
//
// A cap above what the CPU has is an error, not a silent fallback.
#include <string>

namespace coopsim {

// Ordered: a higher level includes the lower ones.
enum class CpuIsa : int { kPortable = 0, kAvx2 = 1, kAvx512 = 2 };

const char* cpu_isa_name(CpuIsa isa);  // portable | avx2 | avx512
CpuIsa cpu_isa_from_name(const std::string& name, const std::string& where);  // throws UsageError

// The best level this CPU supports (AVX2 counts with FMA and BMI2, as x86-64-v3;
// AVX-512 with F, BW, DQ and VL).
CpuIsa cpu_isa_detected();
bool cpu_has_isa(CpuIsa isa);

// The level the product's dispatched code uses: min(detected, COOPSIM_MAX_ISA).
// The variable is read on the first call; a bad value or a level the CPU lacks
// throws coopsim::UsageError naming the variable.
CpuIsa cpu_isa_in_use();
bool cpu_isa_capped();  // COOPSIM_MAX_ISA was set (to anything but native)

// Embree device config fragment for a level ("max_isa=avx2"; "" for the native best).
std::string embree_isa_config(CpuIsa isa);

// Exports the matching caps for libtorch (ATEN_CPU_CAPABILITY, ONEDNN_MAX_CPU_ISA,
// DNNL_MAX_CPU_ISA) unless the user set them. Both are read lazily by the libraries on
// their first kernel dispatch, so call this at the start of main(), before any model
// runs. No-op when COOPSIM_MAX_ISA is unset.
void export_library_isa_caps();

// One line for logs and summaries: "cpu AMD EPYC ..., detected avx512, in use avx2
// (COOPSIM_MAX_ISA), aten avx2, onednn AVX2".
std::string cpu_isa_report();
std::string cpu_model_name();  // /proc/cpuinfo's "model name", or "unknown"

}  // namespace coopsim
