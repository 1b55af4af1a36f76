#pragma once
// Where the populations live: one array per direction (structure of arrays), each holding the
// interior nodes and one ghost layer, x fastest. The direction stride is padded so that the Q
// arrays start at different offsets modulo 4 KiB; without it, 19 or 27 streams that are a power
// of two apart alias in the L1 cache and the fused kernel slows down (100³ and 128³ grids).
// Rows are padded to whole cache lines and node (0, j, k) starts one, so that the kernel's packed
// loads of a row are aligned and no pack straddles two lines (the x ghost at −1 ends the line
// before).
#include <array>
#include <cstdint>
#include <vector>

#include "core/Box.hpp"

namespace fieldkit::lbm {

struct Layout {
    Index3 cells{0, 0, 0};
    std::int64_t x0 = 1;          // offset of i = 0 in a row: the row's first cache line
    std::int64_t sx = 0, sxy = 0; // strides of j and k in a padded array (ghosts included)
    std::int64_t stride = 0;      // elements between direction q and q + 1

    Layout() = default;
    Layout(Index3 n, std::size_t elementSize);

    // Node index of (i, j, k), ghosts at -1 and n: the same in every direction's array.
    std::int64_t node(int i, int j, int k) const { return (i + x0) + (j + 1) * sx + (k + 1) * sxy; }
    std::int64_t shift(const std::array<int, 3>& c) const { return c[0] + c[1] * sx + c[2] * sxy; }
    std::int64_t size(int Q) const { return stride * Q; }
};

// A run of consecutive fluid nodes along x: the fused kernel's unit of work, so that solid
// nodes are skipped without a test in the inner loop.
struct RowSpan {
    std::int64_t start; // node index of the first node
    int length;
};

} // namespace fieldkit::lbm
