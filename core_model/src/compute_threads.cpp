// Torch and OpenBLAS from one thread budget (see compute_threads.hpp).
#include "coopsim/core_model/compute_threads.hpp"

#include <ATen/Parallel.h>
#include <dlfcn.h>

#include <algorithm>

namespace coopsim::core_model {

namespace {

// OpenBLAS's C API, looked up in the process (libtorch loads libblas.so.3, which
// Debian's alternatives point at OpenBLAS when libopenblas0-pthread is installed).
using SetThreadsFn = void (*)(int);
using GetThreadsFn = int (*)();

SetThreadsFn openblas_setter() {
  static const auto fn =
      reinterpret_cast<SetThreadsFn>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  return fn;
}

GetThreadsFn openblas_getter() {
  static const auto fn =
      reinterpret_cast<GetThreadsFn>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  return fn;
}

}  // namespace

void set_compute_threads(int n) {
  n = std::max(1, n);
  if (at::get_num_threads() != n) at::set_num_threads(n);
  const SetThreadsFn set = openblas_setter();
  const GetThreadsFn get = openblas_getter();
  if (set && (!get || get() != n)) set(n);
}

int blas_threads() {
  const GetThreadsFn get = openblas_getter();
  return get ? get() : 0;
}

}  // namespace coopsim::core_model
