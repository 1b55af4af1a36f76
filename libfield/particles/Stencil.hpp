#pragma once
// A particle's kernel footprint: the per-axis node indices, weights, weight derivatives and node
// offsets x_i - x_p, computed once per particle and shared by every node of the footprint.
//
// Footprint rules (METHODS §0):
// - Periodic axes: each footprint entry's node index is wrapped modulo n on its own, for any
//   n >= 1 (with n = 1 every entry lands on node 0). The offset x_i - x_p is that of the entry,
//   i.e. of the unwrapped node position, never a node's minimum image.
// - Wall (non-periodic) axes: entries outside the grid are dropped: their weight and derivative
//   are zero and their node index is clamped to the nearest grid node, so loops need no branch
//   and a footprint never touches nodes beyond its own (which the race-free particle-to-grid
//   relies on). Near a wall the weights then no longer sum to one (pic3d is periodic-only).
// - Positions: on a periodic axis any position is accepted and taken modulo the box; on a wall
//   axis a position outside the box is treated as lying on the nearest face. NaN goes to the
//   origin so that a bad particle cannot index out of bounds (its NaN values still propagate).
// - Slab windows (parallel runs): a field holding a z slab with ghost planes is a window of
//   nodes [first, first + count) of the global z numbering, numbered from 0 there. Positions are
//   not wrapped along z (the ghost planes hold the planes across the slab faces, periodic images
//   included); an entry outside the window is dropped like a wall entry and flags
//   StencilGrid::outside, so a stencil beyond the ghosts is reported, never a wrong read.
#include <atomic>
#include <cmath>

#include "core/Grid.hpp"

namespace fieldkit {

// One axis of the grid as the stencil code needs it.
struct StencilAxis {
    double origin = 0.0;
    double spacing = 1.0;
    double invSpacing = 1.0;
    double sMax = 0.0; // the largest double below n
    int n = 1;
    bool periodic = true;
    bool wrapsOnce = true; // periodic with n >= 4: a footprint entry wraps at most once
    bool window = false;   // a slab window along this axis (then periodic is false)
    int first = 0;         // window: the global index of its node 0
    int count = 0;         // window: its node count

    // s = (x - origin)/dx brought into [0, n) as described above.
    double coordinate(double x) const {
        double s = (x - origin) * invSpacing;
        if (s >= 0.0 && s < n) return s;
        if (periodic) {
            s -= n * std::floor(s / n);
            if (s >= n) s -= n; // round-off of the line above can land exactly on n
        } else {
            s = s < sMax ? s : sMax;
        }
        return s >= 0.0 ? s : 0.0; // also catches NaN
    }
    // A window's s = (x - origin)/dx, unwrapped; far-off positions (and NaN) are held just
    // outside the window, where their stencils are flagged.
    double windowCoordinate(double x) const {
        const double s = (x - origin) * invSpacing;
        const double lo = first - 4.0, hi = first + count + 4.0;
        return !(s > lo) ? lo : s < hi ? s : hi;
    }
    // The cell holding s, for s from coordinate().
    static int cell(double s) { return int(s); }
    // The nodes held (n, or a window's count), and the held node of the cell holding x (a
    // window's clamped into it).
    int heldNodes() const { return window ? count : n; }
    int heldCell(double x) const {
        if (!window) return cell(coordinate(x));
        const int c = int(std::floor(windowCoordinate(x))) - first;
        return c < 0 ? 0 : c >= count ? count - 1 : c;
    }
    // The grid node of footprint entry i, or -1 when it is dropped (off a wall axis).
    int node(int i) const {
        if (periodic) {
            while (i < 0) i += n;
            while (i >= n) i -= n;
            return i;
        }
        return i >= 0 && i < n ? i : -1;
    }
};

struct StencilGrid {
    StencilAxis axis[3];
    std::atomic<bool>* outside = nullptr; // set when a window's stencil leaves it (windows only)

    // A z window of `count` planes from global plane `first` (a slab field with its ghost
    // planes); `outside` is set by any stencil that leaves it.
    StencilGrid(const Grid& grid, int first, int count, std::atomic<bool>& outsideFlag)
        : StencilGrid(grid) {
        StencilAxis& z = axis[2];
        z.window = true;
        z.periodic = false;
        z.wrapsOnce = false;
        z.first = first;
        z.count = count;
        outside = &outsideFlag;
    }

    explicit StencilGrid(const Grid& grid) {
        for (int a = 0; a < 3; ++a) {
            StencilAxis& ax = axis[a];
            ax.origin = grid.origin()[a];
            ax.spacing = grid.spacing(a);
            ax.invSpacing = 1.0 / grid.spacing(a);
            ax.n = grid.cells(a);
            ax.sMax = std::nextafter(double(ax.n), 0.0);
            ax.periodic = grid.periodic(a);
            ax.wrapsOnce = ax.periodic && ax.n >= 4;
        }
    }
};

template <int Width>
struct Stencil {
    static constexpr int width = Width;
    int base[3];             // unwrapped index of the first footprint entry on each axis
    int node[3][Width];      // grid index of each entry (wrapped; clamped where dropped)
    double w[3][Width];      // 1D weights; w_ip = w[0][a] w[1][b] w[2][c]
    double dw[3][Width];     // d w / d x_p per axis (1/length), filled when asked for
    double offset[3][Width]; // x_i - x_p of each entry, unwrapped
};

// Fills st for a particle at (x, y, z). Gradient selects whether dw is computed; Window that g
// has a slab window along z (StencilGrid(grid, first, count, outside)), so that the serial
// instantiation carries no window code.
template <class Kernel, bool Gradient = false, bool Window = false>
inline void computeStencil(const StencilGrid& g, const double (&x)[3], Stencil<Kernel::width>& st) {
    constexpr int W = Kernel::width;
    for (int d = 0; d < 3; ++d) {
        const StencilAxis& ax = g.axis[d];
        const bool windowAxis = Window && d == 2;
        const double s = windowAxis ? ax.windowCoordinate(x[d]) : ax.coordinate(x[d]);
        // Kernel::base truncates (s >= 0); a window's s may be negative: shift by floor(s)
        // (s - floor(s) is exact), so t below is the same expression either way.
        int base;
        if (windowAxis) {
            const double whole = std::floor(s);
            base = Kernel::base(s - whole) + int(whole);
        } else {
            base = Kernel::base(s);
        }
        const double t = s - 0.5 - base;
        st.base[d] = base;
        Kernel::weights(t, st.w[d]);
        if constexpr (Gradient) {
            Kernel::derivatives(t, st.dw[d]);
            for (int a = 0; a < W; ++a) st.dw[d][a] *= ax.invSpacing;
        }
        for (int a = 0; a < W; ++a) st.offset[d][a] = (a - t) * ax.spacing;
        if (windowAxis) {
            for (int a = 0; a < W; ++a) {
                int i = base + a - ax.first;
                if (i < 0 || i >= ax.count) {
                    i = i < 0 ? 0 : ax.count - 1;
                    st.w[d][a] = 0.0;
                    if constexpr (Gradient) st.dw[d][a] = 0.0;
                    g.outside->store(true, std::memory_order_relaxed);
                }
                st.node[d][a] = i;
            }
        } else if (ax.wrapsOnce) { // the common case, branch-free
            const int first = base < 0 ? base + ax.n : base;
            for (int a = 0; a < W; ++a) {
                const int i = first + a;
                st.node[d][a] = i >= ax.n ? i - ax.n : i;
            }
        } else {
            for (int a = 0; a < W; ++a) {
                const int i = ax.node(base + a);
                st.node[d][a] = i >= 0 ? i : base + a < 0 ? 0 : ax.n - 1;
                if (i < 0) {
                    st.w[d][a] = 0.0;
                    if constexpr (Gradient) st.dw[d][a] = 0.0;
                }
            }
        }
    }
}

} // namespace fieldkit
