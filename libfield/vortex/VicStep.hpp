#pragma once
// Vortex-in-cell (METHODS §5; Cottet & Koumoutsakos): particles carry α_p = ω_p V_p, spread to
// the grid with M4', u and ∇u by FFT, sampled back with M4'; (x_p, α_p) advance together by the
// Runge-Kutta scheme of the settings, each stage with the velocity of that stage's particles:
//   dx_p/dt = u(x_p),   dα_p/dt = (α_p · ∇) u(x_p) [+ ν ∇²α_p by PSE]
// (the classical stretching form, ∇u α_p). Every remeshInterval steps the particles are spread
// onto the grid, the grid vorticity is projected to be solenoidal, dealiased and (for spectral
// diffusion) multiplied by exp(−ν k² τ), τ the time since the last remesh, and one particle per
// cell restarts at each cell centre with α = ω ΔV.
//
// On the slabs of a parallel run (spectral made on a SlabDecomposition) each rank holds the
// particles in its slab and steps them alike: spreading into a copy of the slab with ghost
// planes whose sums go to the owning ranks, the FFT solve on slabs, sampling from ghost-filled
// copies (vicGhostPlanes() planes: the Runge-Kutta stages move particles by less than 2 cells
// along z, so a step's Courant number must be <= 1), and after the step (not between stages:
// the stage rates stay with the particles that made them) each particle goes to the rank of its
// slab. Remeshing puts one particle at each cell centre of the slab. PSE sums over the
// particles of the other ranks within its reach too (addPseRate's halo).
#include "core/Field.hpp"
#include "core/ParticleSet.hpp"
#include "spectral/Spectral.hpp"
#include "vortex/VortexSettings.hpp"

namespace fieldkit::vortex {

struct VicState {
    ParticleSet particles; // x, alpha; v = u(x_p) and mass = ρ ΔV for output
    VectorField U;         // the grid velocity of the particles, mean flow included
    GradientField gradU;   // its gradient
    VectorField omega;     // ∇ × U: the solenoidal, dealiased vorticity the solver works with
    VectorField spread;    // the particles' vorticity as spread, before the solve
    double timeSinceRemesh = 0;

    explicit VicState(const Grid& g)
        : U(g, 3, 0, "U"), gradU(makeGradientField(g)), omega(g, 3, 0, "omega"),
          spread(g, 3, 0, "omegaSpread") {}
};

// U, gradU and omega from the particles: spread, then the velocity solve. Also sets v_p.
void solveParticles(VicState& s, Spectral& spectral, const Settings& settings);

// Particles at the cell centres carrying the solenoidal, dealiased part of the grid vorticity
// omegaGrid (diffused by exp(-nu k^2 tau)), then solveParticles.
void particlesFromVorticity(VicState& s, Spectral& spectral, const Settings& settings,
                            VectorField omegaGrid, double rho, double nu, double tau);

// One step of size dt; remesh afterwards when `remesh`. nu: viscosity (spectral or PSE).
void vicStep(VicState& s, Spectral& spectral, const Settings& settings, double nu, double rho,
             double dt, bool remesh);

} // namespace fieldkit::vortex
