#pragma once
// IEEE 754 binary16 ("half") conversion, the one codec for every fp16 on the wire
// (core_model's SparseMessage and comm's coopsim_features share it).
// Round-to-nearest-even; overflow gives inf, NaN stays NaN, tiny values become
// subnormals. Exact for every value a half can hold.
#include <cstdint>

namespace coopsim {

std::uint16_t float_to_half(float value);
float half_to_float(std::uint16_t half);

}  // namespace coopsim
