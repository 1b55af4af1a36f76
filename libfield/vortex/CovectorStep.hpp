#pragma once
// The covector (impulse) method (METHODS §5; Nabizadeh, Wang, Ramamoorthi, Chern 2022): the
// velocity as a 1-form is transported by the flow, u*(x) = (∇Φ(x))ᵀ u(Φ(x)), then projected.
//
// One step of size Δt:
// 1. Advecting velocity ū = uⁿ + (Δt/2)(uⁿ − uⁿ⁻¹)/Δtⁿ⁻¹, the midpoint value extrapolated in
//    time (uⁿ itself on the first step), so the map is second order in time.
// 2. Backward flow map Φ(x): from each cell centre, dX/ds = −ū(X) over Δt by the Runge-Kutta
//    scheme of the settings (rk2 | rk3 | rk4), ū sampled with the interpolation kernel.
// 3. ∇Φ = I + ∇d of the periodic displacement d = Φ(x) − x by fourth-order central differences
//    (d is smooth and O(Δt u), so the error is O(Δt dx⁴)).
// 4. u*(x) = (∇Φ)ᵀ uⁿ(Φ(x)), uⁿ sampled with the interpolation kernel.
// 5. uⁿ⁺¹ = P u*, dealiased and multiplied by the exact viscous factor exp(−ν k² Δt), its mean
//    set to the case's mean flow; then ∇uⁿ⁺¹ and ωⁿ⁺¹ = ∇ × uⁿ⁺¹ by FFT.
#include "core/Field.hpp"
#include "spectral/Spectral.hpp"
#include "vortex/VortexSettings.hpp"

namespace fieldkit::vortex {

struct CovectorState {
    VectorField U;             // uⁿ (solenoidal, dealiased)
    VectorField Uprevious;     // uⁿ⁻¹, for the midpoint velocity
    double previousDeltaT = 0; // Δtⁿ⁻¹; 0 before the first step
    GradientField gradU;       // ∇uⁿ
    VectorField omega;         // ∇ × uⁿ

    explicit CovectorState(const Grid& g)
        : U(g, 3, 0, "U"), Uprevious(g, 3, 0, "Uprevious"), gradU(makeGradientField(g)),
          omega(g, 3, 0, "omega") {}
};

// gradU and omega of U.
void covectorDerived(CovectorState& s, Spectral& spectral);

void covectorStep(CovectorState& s, Spectral& spectral, const Settings& settings, double nu,
                  double dt);

// ∂d_i/∂x_j by fourth-order central differences on the periodic grid, component 3 i + j. On a
// slab of a parallel run d must hold 2 ghost z-planes (parallel::withGhosts).
//
// On slabs (spectral made on a SlabDecomposition) the step runs on the rank's z-planes: the
// back-traces sample ghosted copies (a SampledField, slabGhostPlanes(kernel) planes), so the
// Courant number of the step must be <= 1.
void centralGradient4(const VectorField& d, GradientField& grad);

} // namespace fieldkit::vortex
