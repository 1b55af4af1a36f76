#include "lbm/Layout.hpp"

namespace fieldkit::lbm {

Layout::Layout(Index3 n, std::size_t elementSize) : cells(n) {
    const std::int64_t line = 64 / std::int64_t(elementSize),
                       page = 4096 / std::int64_t(elementSize);
    x0 = line;
    sx = (x0 + n[0] + 1 + line - 1) / line * line;
    sxy = sx * (n[1] + 2);
    const std::int64_t count = sxy * (n[2] + 2);
    // Round up to whole cache lines, then make the stride three cache lines more than a multiple
    // of 4 KiB so successive directions fall on different 4 KiB offsets.
    std::int64_t s = (count + line - 1) / line * line;
    const std::int64_t target = 3 * line;
    s += ((target - s % page) % page + page) % page;
    stride = s;
}

} // namespace fieldkit::lbm
