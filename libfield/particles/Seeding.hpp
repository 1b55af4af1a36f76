#pragma once
// Jittered-regular particle seeding: each cell is split into a lattice of sub-cells (m x m x m,
// or m x m x 1 on a 2D grid) and one particle is placed uniformly at random in each sub-cell.
// The sequence is fixed by the seed, so the same case seeds the same particles.
#include <cstdint>
#include <functional>
#include <optional>

#include "core/Grid.hpp"
#include "core/ParticleSet.hpp"

namespace fieldkit {

// The sub-cell lattice for a number of particles per cell, or nothing when it has none.
std::optional<Index3> seedingLattice(const Grid& grid, int particlesPerCell);

// Seeds particles of mass rho dV / particlesPerCell with zero velocity in the cells whose centre
// satisfies `inside` (every cell when it is empty).
ParticleSet seedParticles(const Grid& grid, int particlesPerCell, std::uint64_t seed, double rho,
                          const std::function<bool(const Vec3&)>& inside = {});

// The particles seedParticles places in the cells of `cells` (a parallel run's slab), the same
// ones in the same order: the random sequence is drawn for every cell before them too, so the
// ranks' sets, concatenated in rank order, are the serial set.
ParticleSet seedParticlesOfCells(const Grid& grid, const Box& cells, int particlesPerCell,
                                 std::uint64_t seed, double rho,
                                 const std::function<bool(const Vec3&)>& inside = {});

} // namespace fieldkit
