#pragma once
// Reordering particles so that those sharing a cell are adjacent in memory, which keeps the
// transfers' grid accesses in cache. Cells are numbered z-major ((k ny + j) nx + i), the order
// of the grid's memory and of particle-to-grid's slabs.
#include "core/Grid.hpp"
#include "core/ParticleSet.hpp"

namespace fieldkit {

// A stable counting sort by cell, applied to every array the particles carry (position,
// velocity, mass, and C and alpha where enabled). Cells follow the stencil's position rules:
// periodic axes modulo the box, wall axes clamped to it.
void sortByCell(ParticleSet& p, const Grid& grid);

} // namespace fieldkit
