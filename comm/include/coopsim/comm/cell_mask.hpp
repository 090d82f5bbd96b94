#pragma once
// The compact wire form of a feature message's cell list: one bit per cell of the
// rows x cols message grid, cell k = row * cols + col at byte k / 8, bit k % 8 (least
// significant first), padding bits of the last byte zero. A message's values follow
// the set bits in increasing k.
//
// One rule, not two: the bitmask costs rows * cols / 8 bytes whatever is sent (2,048 B
// on the default 128 x 128 grid); delta-coded uint16 indices would cost 2 B a cell and
// win only below 1/16 of the grid sent (1,024 cells: 16 KB of int8 values already),
// so even at the ~10 KB end of the ratio sweep the bitmask is ~20% of the message.
// The uint32 per cell it replaces cost 4 B a cell (65 KB at the old default).
#include <cstdint>
#include <optional>
#include <vector>

namespace coopsim::comm {

inline uint64_t cell_mask_bytes(uint64_t grid_cells) {
  return (grid_cells + 7) / 8;
}

// Strictly increasing cell indices < grid_cells -> bitmask; anything else is a
// coopsim::Error (the sender's bug, never sent).
std::vector<uint8_t> encode_cell_mask(const std::vector<uint32_t>& cells, uint64_t grid_cells);

// The set bits of a mask, increasing: the inverse of encode_cell_mask. Throws
// coopsim::Error when the mask is malformed (check_cell_mask says why).
std::vector<uint32_t> decode_cell_mask(const std::vector<uint8_t>& mask, uint64_t grid_cells);

// Number of set bits (cells sent).
uint64_t cell_mask_count(const std::vector<uint8_t>& mask);

enum class CellMaskFault : uint8_t {
  wrong_size,         // mask.size() != cell_mask_bytes(grid_cells)
  bit_past_the_grid,  // a padding bit of the last byte is set (a cell >= rows * cols)
};
const char* to_string(CellMaskFault f);
// The first fault of a received mask, or nullopt when it is well formed.
std::optional<CellMaskFault> check_cell_mask(const std::vector<uint8_t>& mask, uint64_t grid_cells);

}  // namespace coopsim::comm
