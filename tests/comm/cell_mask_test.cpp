// The cell bitmask of coopsim_features (comm/cell_mask.hpp): exact round trips at the
// edges (nothing sent, everything sent, the last cell, grids that are not a multiple
// of 8 cells) and refusal of what cannot be a message's cell list.
#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "coopsim/comm/cell_mask.hpp"
#include "coopsim/common/error.hpp"

using namespace coopsim::comm;

namespace {
std::vector<uint32_t> round_trip(const std::vector<uint32_t>& cells, uint64_t grid) {
  const std::vector<uint8_t> mask = encode_cell_mask(cells, grid);
  EXPECT_EQ(mask.size(), cell_mask_bytes(grid));
  EXPECT_EQ(cell_mask_count(mask), cells.size());
  EXPECT_FALSE(check_cell_mask(mask, grid));
  return decode_cell_mask(mask, grid);
}
}  // namespace

TEST(CellMask, RoundTripsAtTheEdges) {
  for (uint64_t grid : {1u, 7u, 8u, 9u, 16384u, 65025u}) {
    EXPECT_TRUE(round_trip({}, grid).empty()) << grid;  // 0 cells: an all-zero mask
    std::vector<uint32_t> all(grid);
    std::iota(all.begin(), all.end(), 0u);
    EXPECT_EQ(round_trip(all, grid), all) << grid;  // every cell
    const std::vector<uint32_t> last = {static_cast<uint32_t>(grid - 1)};
    EXPECT_EQ(round_trip(last, grid), last) << grid;  // the last cell alone
  }
  const std::vector<uint32_t> some = {0, 7, 8, 9, 1000, 16383};
  EXPECT_EQ(round_trip(some, 128 * 128), some);
}

TEST(CellMask, BitLayoutIsLsbFirst) {
  // Cells 0, 9 and 15 of a 16-cell grid: byte 0 bit 0, byte 1 bits 1 and 7.
  EXPECT_EQ(encode_cell_mask({0, 9, 15}, 16), (std::vector<uint8_t>{0x01, 0x82}));
  // The default 128 x 128 message grid always costs 2,048 bytes.
  EXPECT_EQ(cell_mask_bytes(128 * 128), 2048u);
}

TEST(CellMask, SenderMistakesAreErrors) {
  EXPECT_THROW(encode_cell_mask({16}, 16), coopsim::Error);    // past the grid
  EXPECT_THROW(encode_cell_mask({3, 3}, 16), coopsim::Error);  // repeated
  EXPECT_THROW(encode_cell_mask({4, 2}, 16), coopsim::Error);  // not increasing
}

TEST(CellMask, MalformedMasksAreNamed) {
  EXPECT_EQ(check_cell_mask({0x00}, 16), CellMaskFault::wrong_size);
  EXPECT_EQ(check_cell_mask({0x00, 0x00, 0x00}, 16), CellMaskFault::wrong_size);
  EXPECT_EQ(check_cell_mask({0xFF, 0x02}, 9), CellMaskFault::bit_past_the_grid);  // cell 9
  EXPECT_FALSE(check_cell_mask({0xFF, 0x01}, 9));
  EXPECT_THROW(decode_cell_mask({0xFF, 0x02}, 9), coopsim::Error);
  EXPECT_THROW(decode_cell_mask({}, 9), coopsim::Error);
}
