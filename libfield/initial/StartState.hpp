#pragma once
// The state setFields writes into the start time directory, for the solver the case is set up
// for (controlDict.application):
// - every solver: U, and p (PressureKind says how it was made: p is that of the [initial]
//   condition, before regions; uniform, TGV and abc analytic, the grid-defined conditions and
//   shearLayer by the Poisson equation on a periodic box, rigidRotation zero);
// - vortex3d: omega = ∇ × U (spectral on a periodic box) and one particle per cell at its
//   centre with alpha = ω ΔV, mass = ρ ΔV, v = U;
// - lbm3d: the solid mask of the regions, with U = 0 inside solids, and their signed distance
//   (for interpolated bounce-back) where a region is solid;
// - pic3d: particles seeded on pic3dDict's lattice where seededAt says, with the condition's
//   velocity at each particle's position (pointwise conditions) or interpolated with pic3dDict's
//   kernel (vortexRing, randomSolenoidal), then region U inside regions; no C (pic3d makes it).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/Field.hpp"
#include "core/ParticleSet.hpp"
#include "initial/AnalyticFlows.hpp"
#include "initial/InitialCondition.hpp"
#include "initial/Regions.hpp"
#include "particles/Kernels.hpp"

namespace fieldkit {

class Spectral;

// What system/setFieldsDict says.
struct SetFieldsSpec {
    InitialCondition initial;
    bool seedParticles = true; // [initial] seedParticles: seed everywhere unless a region says
    std::vector<Region> regions;
};

// pic3dDict's seeding (used for pic3d only).
struct ParticleSeeding {
    int particlesPerCell = 8;
    std::uint64_t seed = 1;
    KernelType kernel = KernelType::quadratic;
};

struct StartState {
    VectorField U;
    ScalarField p;
    PressureKind pressure = PressureKind::zero;
    std::optional<VectorField> omega;          // vortex3d
    std::optional<Field<std::uint8_t>> solid;  // lbm3d
    std::optional<ScalarField> solidDistance;  // lbm3d, where a region sets solid
    std::optional<ParticleSet> particles;      // pic3d, vortex3d
    bool particleVelocityInterpolated = false; // pic3d with a grid-defined condition
};

// The grid velocity of the condition alone (no regions); spectral is needed (non-null) for
// vortexRing and randomSolenoidal, and omega, when given, receives vortexRing's projected ω.
VectorField conditionVelocity(const InitialCondition& ic, const Grid& grid, Spectral* spectral,
                              VectorField* omega = nullptr);

// application: pic3d, lbm3d or vortex3d. spectral: non-null on a fully periodic grid.
StartState makeStartState(const SetFieldsSpec& spec, const Grid& grid,
                          const std::string& application, double rho,
                          const ParticleSeeding& seeding, Spectral* spectral);

} // namespace fieldkit
