#pragma once
// One thread budget for the model's math: torch's intra-op pool (per calling thread,
// OpenMP) and OpenBLAS's own pthread pool (process-wide), which torch's setting does
// not reach. Measured before this existed: bench_core_model "at 1 thread" used 118 ms
// of process CPU for 59 ms of wall time (OpenBLAS spinning a second core), 55 ms for
// 55 ms with OPENBLAS_NUM_THREADS=1. Torch-free header, so agent/ and apps/ call it
// without pulling ATen in.
namespace coopsim::core_model {

// Sets torch's threads for the calling thread and OpenBLAS's pool to n (>= 1). The
// BLAS call is found at run time (dlsym): with another BLAS it is skipped.
void set_compute_threads(int n);

// OpenBLAS's pool size now, or 0 when the process's BLAS is not OpenBLAS.
int blas_threads();

}  // namespace coopsim::core_model
