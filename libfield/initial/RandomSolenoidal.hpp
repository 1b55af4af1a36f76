#pragma once
// A random divergence-free velocity with a peaked energy spectrum: u = ∇ × A, with A white
// noise (normal, from the seed) filtered by exp(−a|k|²). Its expected spectrum is
// E(k) ∝ k⁴ exp(−2k²/k0²) in 3D (A has three components) and k³ exp(−3k²/(2k0²)) in 2D
// (nz = 1: A along z only, u in the plane), both peaking at k0; u is then scaled so that
// ½⟨|u|²⟩ equals the target energy exactly. The spectral curl makes it divergence free to
// round-off. The same seed on the same grid gives the same field. Periodic box only.
#include "core/Field.hpp"
#include "initial/InitialCondition.hpp"

namespace fieldkit {

class Spectral;

// ic.k0 (in units of 2π/L, L the largest edge), ic.energy, ic.seed.
VectorField randomSolenoidalVelocity(const InitialCondition& ic, Spectral& spectral);

// The peak wavenumber k0 in physical units (2π k0 / L).
double randomSolenoidalPeak(const InitialCondition& ic, const Grid& grid);

} // namespace fieldkit
