// The only ATen include of agent/: torch's intra-op thread count is per calling thread
// (OpenMP), so every TBB worker that runs a model sets it before using the model.
#include <ATen/Parallel.h>

#include "coopsim/agent/agent_runtime.hpp"

namespace coopsim::agent {

void set_torch_threads(int n) {
  if (at::get_num_threads() != n) at::set_num_threads(n);
}

}  // namespace coopsim::agent
