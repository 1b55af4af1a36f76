#pragma once
// Viscous diffusion of vortex particles by particle strength exchange (Degond & Mas-Gallic):
//   dα_p/dt += ν/ε² Σ_q V (α_q − α_p) η_ε(x_q − x_p),
//   η_ε(x) = ε^−D (4/π^(D/2)) exp(−|x|²/ε²)   (∫ x_a x_b η = 2 δ_ab: second order in ε),
// over the D axes with more than one cell (a 2D case, cells N N 1, uses the 2D kernel), with
// ε = dx (the smallest spacing of those axes), V the cell volume (area in 2D), a cut-off at
// |x| < 4ε (η there is e^−16 of its peak) and every periodic image inside it. The exchange is
// antisymmetric, so Σ α_p is conserved to round-off. For particles on the lattice (remeshing
// every step) the quadrature error of the kernel's moments is about e^(−π² ε²/dx²) ≈ 5e-5.
#include "core/Grid.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "vortex/VortexTransfer.hpp"

namespace fieldkit::vortex {

// rate[c][p] += the PSE term of particle p, for the particles of one rank (the whole grid).
void addPseRate(const PointArrays& x, const PointArrays& alpha, const Grid& grid, double nu,
                PointArrays& rate);

// The same for one rank or many: on one rank the call above; on the slabs of a parallel run
// (collective) x are this rank's points (the
// particles of its slab, moved by a Runge-Kutta stage by less than pseMargin cells along z;
// RunError, on every rank, for a point beyond). Every point of another rank within 4ε + pseMargin
// cells of a slab along z is sent to that rank (the halo), so each rank's rates sum over the
// neighbours the serial sum has, in another order (round-off).
constexpr double pseMargin = 2.0;
void addPseRate(const PointArrays& x, const PointArrays& alpha, const Grid& grid, double nu,
                const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm,
                PointArrays& rate);

} // namespace fieldkit::vortex
