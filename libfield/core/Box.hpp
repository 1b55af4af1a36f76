#pragma once
// An inclusive 3D index box: two corners, empty by default (lo > hi).
#include <algorithm>
#include <array>
#include <cstdint>

namespace fieldkit {

using Index3 = std::array<int, 3>;

struct Box {
    Index3 lo{0, 0, 0};
    Index3 hi{-1, -1, -1};

    constexpr Box() = default;
    constexpr Box(Index3 lower, Index3 upper) : lo(lower), hi(upper) {}

    constexpr bool empty() const { return hi[0] < lo[0] || hi[1] < lo[1] || hi[2] < lo[2]; }
    constexpr int size(int axis) const { return empty() ? 0 : hi[axis] - lo[axis] + 1; }
    constexpr std::int64_t count() const {
        return empty() ? 0 : std::int64_t(size(0)) * size(1) * size(2);
    }
    constexpr bool contains(int i, int j, int k) const {
        return i >= lo[0] && i <= hi[0] && j >= lo[1] && j <= hi[1] && k >= lo[2] && k <= hi[2];
    }
    constexpr bool contains(const Box& other) const {
        return other.empty() || (!empty() && contains(other.lo[0], other.lo[1], other.lo[2]) &&
                                 contains(other.hi[0], other.hi[1], other.hi[2]));
    }
    // Grows by n cells on every side (shrinks for negative n); an empty box stays empty.
    constexpr Box grown(int n) const { return grown({n, n, n}); }
    constexpr Box grown(Index3 n) const {
        if (empty()) return {};
        Box b{{lo[0] - n[0], lo[1] - n[1], lo[2] - n[2]},
              {hi[0] + n[0], hi[1] + n[1], hi[2] + n[2]}};
        return b.empty() ? Box{} : b;
    }
    constexpr Box intersect(const Box& other) const {
        Box b{{std::max(lo[0], other.lo[0]), std::max(lo[1], other.lo[1]),
               std::max(lo[2], other.lo[2])},
              {std::min(hi[0], other.hi[0]), std::min(hi[1], other.hi[1]),
               std::min(hi[2], other.hi[2])}};
        return b.empty() ? Box{} : b;
    }
    friend constexpr bool operator==(const Box& a, const Box& b) {
        return (a.empty() && b.empty()) || (a.lo == b.lo && a.hi == b.hi);
    }
};

} // namespace fieldkit
