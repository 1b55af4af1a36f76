#pragma once
// The state setFields writes into the start time directory. Every solver's has U, and p
// (PressureKind says how it was made: p is that of the [initial] condition, before regions;
// uniform, TGV and abc analytic, the grid-defined conditions and shearLayer by the Poisson
// equation on a periodic box, rigidRotation zero); the solver the case is set up for adds its
// own part (vorticity, solids, particles: its case library in applications/ says which).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/Field.hpp"
#include "core/ParticleSet.hpp"
#include "initial/AnalyticFlows.hpp"
#include "initial/InitialCondition.hpp"
#include "initial/Regions.hpp"

namespace fieldkit {

class Spectral;

// What system/setFieldsDict says.
struct SetFieldsSpec {
    InitialCondition initial;
    bool seedParticles = true; // [initial] seedParticles: seed everywhere unless a region says
    std::vector<Region> regions;
};

struct StartState {
    VectorField U;
    ScalarField p;
    PressureKind pressure = PressureKind::zero;
    std::optional<VectorField> omega;
    std::optional<Field<std::uint8_t>> solid;
    std::optional<ScalarField> solidDistance; // where a region sets solid
    std::optional<ParticleSet> particles;
    bool particleVelocityInterpolated = false; // particle velocity from the grid's condition
    bool particlesAreTheFluid = false; // their kinetic energy is the flow's (not vortex particles)
    std::string particlesNote;         // for the log: where the particles and their velocity are
};

// The grid velocity of the condition alone (no regions); spectral is needed (non-null) for
// vortexRing and randomSolenoidal, and omega, when given, receives vortexRing's projected ω.
VectorField conditionVelocity(const InitialCondition& ic, const Grid& grid, Spectral* spectral,
                              VectorField* omega = nullptr);

// The part of the start state every solver shares, U and p; conditionU, when given, receives
// the condition's velocity before the regions. spectral: non-null on a fully periodic grid.
StartState makeSharedStartState(const SetFieldsSpec& spec, const Grid& grid, double rho,
                                Spectral* spectral, VectorField* conditionU = nullptr);

// The obstacles of the regions (solid = true), for the solvers that read them: s.solid and
// s.solidDistance on the grid, and U = 0 in the solid cells.
void addObstacles(StartState& s, const std::vector<Region>& regions, const Grid& grid);

} // namespace fieldkit
