#pragma once
// Sampling a cell-centred vector field at arbitrary points with a B-spline kernel (the PIC
// gather, u(x) = Σ_i w_i(x) u_i, with the footprint rules of particles/Stencil.hpp), and the
// particle advection of METHODS §2 step 1 built on it.
#include <array>
#include <vector>

#include "core/Field.hpp"
#include "core/ParticleSet.hpp"
#include "core/Vec3.hpp"
#include "particles/Kernels.hpp"

namespace fieldkit {

// u at one point. For many points use the bulk form, which reorders u once for fast gathers.
Vec3 interpolate(const VectorField& u, KernelType kernel, const Vec3& x);

// values[c][q] = u_c at (x[0][q], x[1][q], x[2][q]); values is resized to match x and must not
// be x itself. u may be a slab with ghost planes filled (parallel::fillGhosts): the points must
// then lie in the slab, within the ghost width less the kernel's reach (else a RunError).
void interpolate(const VectorField& u, KernelType kernel,
                 const std::array<std::vector<double>, 3>& x,
                 std::array<std::vector<double>, 3>& values);

enum class AdvectionScheme {
    forwardEuler, // x += Δt v_p with the particle velocity (the scheme APIC conserves with)
    rk2,          // Heun through the grid velocity: k1 = u(x), k2 = u(x + Δt k1)
    rk3,          // Shu–Osher SSP-RK3 through the grid velocity
};

// Moves the particles one step and wraps them into the box of u's grid on periodic axes. u's
// values and kernel are read by rk2 and rk3 only; stage positions are not wrapped (the gather
// takes any position modulo the box). On a slab u (ghost planes filled) every stage's stencil
// must stay within the ghosts, else a RunError; migrate the particles afterwards.
void advect(ParticleSet& p, AdvectionScheme scheme, double dt, const VectorField& u,
            KernelType kernel);

} // namespace fieldkit
