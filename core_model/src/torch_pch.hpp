#pragma once
// Precompiled header of the torch TUs of core_model (see CMakeLists.txt).
#include <torch/torch.h>
