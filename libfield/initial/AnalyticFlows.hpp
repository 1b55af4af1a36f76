#pragma once
// The initial conditions defined pointwise (METHODS §7), as functions of position, and their
// pressure where it has a closed form. Periodic patterns are scaled to the box,
// X_a = 2π (x_a − origin_a) / L_a, so a 2π box gives the textbook formulas.
#include <functional>
#include <optional>
#include <string>

#include "core/Grid.hpp"
#include "initial/InitialCondition.hpp"

namespace fieldkit {

using VelocityFunction = std::function<Vec3(const Vec3& x)>;
using PressureFunction = std::function<double(const Vec3& x)>;

// How p of the start time is made.
enum class PressureKind {
    analytic, // the condition's closed form (uniform: 0; TGV: METHODS §7; abc: Bernoulli)
    poisson, // ∇²p = −ρ ∂_i u_j ∂_j u_i of the final grid velocity (spectral, periodic box)
    zero     // no meaningful pressure (rigidRotation is not periodic; Poisson needs a periodic box)
};

// True for the conditions with a velocity at every point (all but vortexRing and
// randomSolenoidal, which are defined by their Fourier modes on the grid).
bool isPointwise(InitialType type);

// The velocity at x; the type must be pointwise.
VelocityFunction analyticVelocity(const InitialCondition& ic, const Grid& grid);

// p at x for the types whose pressure is analytic (uniform, taylorGreen2D/3D, abc); empty
// otherwise. All are mean-free.
PressureFunction analyticPressure(const InitialCondition& ic, const Grid& grid, double rho);

PressureKind pressureKind(InitialType type, const Grid& grid);

// What the box must satisfy for the condition to be what it claims (divergence free, Beltrami),
// e.g. "a cubic box"; nothing when the grid is fine.
std::optional<std::string> boxRequirement(InitialType type, const Grid& grid);

} // namespace fieldkit
