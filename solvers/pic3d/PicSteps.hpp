#pragma once
// The steps of one pic3d time step, in the order of METHODS.md section 2.
#include <optional>

#include "PicSettings.hpp"
#include "PicState.hpp"
#include "case/Case.hpp"
#include "spectral/Spectral.hpp"

namespace fieldkit::pic3d {

// 1. x_p += dt v_p (euler) or through the grid velocity (rk2, rk3); wrapped into the box.
void advectParticles(State& s, const Settings& settings, double dt);
// 2. m_i, v_i from the particles (with APIC's affine term); v_i^old kept for FLIP.
void transferToGrid(State& s, const Settings& settings);
// 3. v_i += g dt where m_i > 0, and the exact viscous factor exp(-nu k^2 dt).
void applyForces(State& s, const PhysicalProperties& physics, Spectral* spectral, double dt);
// 4. v_i <- P v_i, and the pressure p.
void projectVelocity(State& s, const Settings& settings, Spectral* spectral, double rho, double dt);
// 5. v_p (and C_p) from the grid.
void transferToParticles(State& s, const Settings& settings);

// The largest step maxCo allows on the fastest particle (nothing when all are at rest).
std::optional<double> courantDeltaT(const State& s, const Grid& g, std::optional<double> maxCo);
// The fastest particle's Courant number max |v_p| dt / dx.
double courantNumber(const State& s, const Grid& g, double dt);

} // namespace fieldkit::pic3d
