#pragma once
// Preconditions shared by the transfer functions: a field they read or write covers the whole
// grid of the transfer (serial layout), or is a z slab with ghost planes (a parallel run's
// slab field), with the expected number of components.
#include <atomic>
#include <stdexcept>
#include <string>

#include "core/Error.hpp"
#include "core/Field.hpp"
#include "particles/Stencil.hpp"

namespace fieldkit {

inline void requireWholeGrid(const Field<double>& f, int components, const Grid& grid,
                             const std::string& what) {
    if (f.components() != components)
        throw std::invalid_argument(what + " field has " + std::to_string(f.components()) +
                                    " components, expected " + std::to_string(components));
    if (f.grid().cells() != grid.cells() || !(f.interior() == grid.global()))
        throw std::invalid_argument(what + " field must cover the whole transfer grid");
}

// The nodes a transfer field holds: the whole grid (serial layout, wrapped on periodic axes), or
// a slab window: interior equal to the grid along x and y, part of it along z, plus its ghost
// planes (x and y ghosts are not used: those axes wrap within the rank).
struct TransferNodes {
    bool window = false;
    Box nodes; // whole x and y; z the grid's, or the window's allocated planes

    bool operator==(const TransferNodes&) const = default;
    // The stencil grid of these nodes; a window's stencils leaving it set `outside`.
    StencilGrid stencilGrid(const Grid& grid, std::atomic<bool>& outside) const {
        return window ? StencilGrid(grid, nodes.lo[2], int(nodes.size(2)), outside)
                      : StencilGrid(grid);
    }
};

inline TransferNodes transferNodes(const Field<double>& f, int components,
                                   const std::string& what) {
    if (f.components() != components)
        throw std::invalid_argument(what + " field has " + std::to_string(f.components()) +
                                    " components, expected " + std::to_string(components));
    const Grid& g = f.grid();
    const Box in = f.interior();
    if (in == g.global()) return {false, g.global()};
    const bool slab = in.lo[0] == 0 && in.hi[0] == g.cells(0) - 1 && in.lo[1] == 0 &&
                      in.hi[1] == g.cells(1) - 1 && in.lo[2] >= 0 && in.hi[2] < g.cells(2);
    if (!slab)
        throw std::invalid_argument(what + " field must cover the whole grid or a z slab of it");
    Box nodes = g.global();
    nodes.lo[2] = f.allocated().lo[2];
    nodes.hi[2] = f.allocated().hi[2];
    return {true, nodes};
}

// A RunError for a stencil that left a slab window (particles/Stencil.hpp).
inline void requireInsideWindow(const std::atomic<bool>& outside, const std::string& what) {
    if (outside.load())
        throw RunError(what +
                       ": a particle's kernel footprint reaches beyond the slab's ghost planes "
                       "(a particle moved more than the ghost width allows, or is not finite)");
}

} // namespace fieldkit
