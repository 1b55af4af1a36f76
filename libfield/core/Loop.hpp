#pragma once
// The one loop over a box. It owns the loop order (x innermost, matching the memory layout)
// and the OpenMP threading; kernels are lambdas taking (i, j, k).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/Box.hpp"

namespace fieldkit {

// Serial loop, for code that already runs inside a parallel region or must keep its order.
template <class F>
inline void loopSerial(const Box& b, F&& f) {
    for (int k = b.lo[2]; k <= b.hi[2]; ++k)
        for (int j = b.lo[1]; j <= b.hi[1]; ++j)
            for (int i = b.lo[0]; i <= b.hi[0]; ++i) f(i, j, k);
}

// Parallel loop: the (k, j) rows are shared among threads, x runs innermost and vectorises.
template <class F>
inline void parallelFor(const Box& b, F&& f) {
    if (b.empty()) return;
    const int ny = b.size(1);
    const std::int64_t rows = std::int64_t(b.size(2)) * ny;
#pragma omp parallel for schedule(static)
    for (std::int64_t r = 0; r < rows; ++r) {
        const int k = b.lo[2] + int(r / ny);
        const int j = b.lo[1] + int(r % ny);
        for (int i = b.lo[0]; i <= b.hi[0]; ++i) f(i, j, k);
    }
}

// Parallel sum of f(i, j, k) over the box. The partial sums are combined in a fixed order
// (one per row, then added serially), so the result does not depend on the thread count.
template <class F>
inline double parallelSum(const Box& b, F&& f) {
    if (b.empty()) return 0.0;
    const int ny = b.size(1);
    const std::int64_t rows = std::int64_t(b.size(2)) * ny;
    double total = 0.0;
    // Rows are summed in blocks so the reduction order is fixed and the partials few.
    constexpr std::int64_t block = 64;
    const std::int64_t nblocks = (rows + block - 1) / block;
    std::vector<double> partial(std::size_t(nblocks), 0.0);
#pragma omp parallel for schedule(static)
    for (std::int64_t bl = 0; bl < nblocks; ++bl) {
        double s = 0.0;
        for (std::int64_t r = bl * block; r < std::min(rows, (bl + 1) * block); ++r) {
            const int k = b.lo[2] + int(r / ny);
            const int j = b.lo[1] + int(r % ny);
            for (int i = b.lo[0]; i <= b.hi[0]; ++i) s += f(i, j, k);
        }
        partial[bl] = s;
    }
    for (std::int64_t bl = 0; bl < nblocks; ++bl) total += partial[bl];
    return total;
}

// Parallel maximum of f(i, j, k) over the box (exact, so order does not matter).
template <class F>
inline double parallelMax(const Box& b, F&& f) {
    double m = -std::numeric_limits<double>::infinity();
    if (b.empty()) return m;
    const int ny = b.size(1);
    const std::int64_t rows = std::int64_t(b.size(2)) * ny;
#pragma omp parallel for schedule(static) reduction(max : m)
    for (std::int64_t r = 0; r < rows; ++r) {
        const int k = b.lo[2] + int(r / ny);
        const int j = b.lo[1] + int(r % ny);
        for (int i = b.lo[0]; i <= b.hi[0]; ++i) {
            const double v = f(i, j, k);
            m = v > m ? v : m;
        }
    }
    return m;
}

} // namespace fieldkit
