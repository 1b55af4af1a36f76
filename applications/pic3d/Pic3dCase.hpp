#pragma once
// pic3d's case rules, shared by the solver and the utilities: system/pic3dDict's schema and the
// particles setFields seeds (METHODS 2).
#include <cstdint>

#include "case/Case.hpp"
#include "case/Dictionary.hpp"
#include "core/Grid.hpp"
#include "initial/SolverApplication.hpp"
#include "initial/StartState.hpp"
#include "particles/Kernels.hpp"

namespace fieldkit {

DictionarySchema pic3dDictSchema(); // Pic3dDict.cpp

// pic3dDict's seeding.
struct ParticleSeeding {
    int particlesPerCell = 8;
    std::uint64_t seed = 1;
    KernelType kernel = KernelType::quadratic;
};

// Reads the seeding from the case's pic3dDict (InputError when particlesPerCell makes no
// lattice on the grid).
ParticleSeeding readParticleSeeding(const Case& c);

// U and p, and particles seeded on the seeding's lattice where seededAt says, with the
// condition's velocity at each particle's position (pointwise conditions) or interpolated with
// the seeding's kernel (vortexRing, randomSolenoidal), then region U inside regions; no C (pic3d
// makes it). spectral: non-null on a fully periodic grid.
StartState pic3dStartState(const SetFieldsSpec& spec, const Grid& grid, double rho,
                           const ParticleSeeding& seeding, Spectral* spectral);

SolverApplication describePic3d(); // for applications/Registry.cpp

} // namespace fieldkit
