// Torch's intra-op thread count is per calling thread (OpenMP), so every TBB worker
// that runs a model sets it before using the model; core_model sets OpenBLAS's pool
// from the same budget (compute_threads.hpp).
#include "coopsim/agent/agent_runtime.hpp"
#include "coopsim/core_model/compute_threads.hpp"

namespace coopsim::agent {

void set_torch_threads(int n) { core_model::set_compute_threads(n); }

}  // namespace coopsim::agent
