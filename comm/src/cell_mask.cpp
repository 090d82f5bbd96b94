#include "coopsim/comm/cell_mask.hpp"

#include <string>

#include "coopsim/common/error.hpp"

namespace coopsim::comm {

std::vector<uint8_t> encode_cell_mask(const std::vector<uint32_t>& cells, uint64_t grid_cells) {
  std::vector<uint8_t> mask(cell_mask_bytes(grid_cells), 0);
  for (size_t i = 0; i < cells.size(); ++i) {
    const uint32_t k = cells[i];
    if (k >= grid_cells)
      throw Error("encode_cell_mask", "cell " + std::to_string(k) + " outside a grid of " +
                                          std::to_string(grid_cells) + " cells");
    if (i > 0 && k <= cells[i - 1])
      throw Error("encode_cell_mask",
                  "cells not strictly increasing at position " + std::to_string(i));
    mask[k / 8] = static_cast<uint8_t>(mask[k / 8] | (1u << (k % 8)));
  }
  return mask;
}

const char* to_string(CellMaskFault f) {
  switch (f) {
    case CellMaskFault::wrong_size:
      return "cell mask size is not ceil(rows * cols / 8) bytes";
    case CellMaskFault::bit_past_the_grid:
      return "cell mask has a bit set past rows * cols";
  }
  return "unknown cell mask fault";
}

std::optional<CellMaskFault> check_cell_mask(const std::vector<uint8_t>& mask,
                                             uint64_t grid_cells) {
  if (mask.size() != cell_mask_bytes(grid_cells)) return CellMaskFault::wrong_size;
  const unsigned tail = static_cast<unsigned>(grid_cells % 8);  // used bits of the last byte
  if (tail != 0 && (mask.back() >> tail) != 0) return CellMaskFault::bit_past_the_grid;
  return std::nullopt;
}

std::vector<uint32_t> decode_cell_mask(const std::vector<uint8_t>& mask, uint64_t grid_cells) {
  if (const auto fault = check_cell_mask(mask, grid_cells))
    throw Error("decode_cell_mask", to_string(*fault));
  std::vector<uint32_t> cells;
  cells.reserve(cell_mask_count(mask));
  for (size_t b = 0; b < mask.size(); ++b) {
    for (unsigned bits = mask[b]; bits != 0; bits &= bits - 1)  // lowest set bit first
      cells.push_back(static_cast<uint32_t>(8 * b + __builtin_ctz(bits)));
  }
  return cells;
}

uint64_t cell_mask_count(const std::vector<uint8_t>& mask) {
  uint64_t n = 0;
  for (uint8_t b : mask) n += static_cast<uint64_t>(__builtin_popcount(b));
  return n;
}

}  // namespace coopsim::comm
