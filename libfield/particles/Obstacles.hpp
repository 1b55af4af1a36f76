#pragma once
// Particles and the obstacles of a case (the solid cells of setFields' mask): a particle that
// advection carried into a solid cell is moved to the nearest point of the nearest fluid cell,
// that is back out along the staircase's normal, the boundary the pressure solve sees
// (pressure/PressureDomain.hpp). No particle is removed.
#include <cstddef>
#include <cstdint>

#include "core/Field.hpp"
#include "core/ParticleSet.hpp"

namespace fieldkit {

// How far a particle may sit inside a solid and still be moved out: the search covers the
// cells within this many of its own (a step of Courant number <= 1 moves a particle at most one
// cell into a solid).
constexpr int obstacleSearchCells = 2;

// Moves every particle whose cell is solid in `solid` (1 solid, 0 fluid) into the fluid cell
// whose box is nearest to it, a millionth of a cell inside that box; positions are then wrapped
// along periodic axes. `solid` is the whole grid, or this rank's slab with ghost planes filled
// (parallel/Halo.hpp) to cover the particles beyond it plus obstacleSearchCells; a periodic axis
// it covers whole is wrapped. Returns how many moved. RunError naming the position when no
// fluid cell lies within obstacleSearchCells.
std::size_t keepOutOfSolids(ParticleSet& particles, const Field<std::uint8_t>& solid);

} // namespace fieldkit
