#pragma once
// Everything a pic3d step reads and writes; an exact restart needs the particles (with C for
// APIC) and the grid velocity (advection through the grid uses it), both written every time.
#include <array>
#include <vector>

#include "core/Field.hpp"
#include "core/ParticleSet.hpp"

namespace fieldkit::pic3d {

struct State {
    ParticleSet particles;
    ScalarField gridMass;        // m_i
    VectorField gridVelocity;    // v_i: after the projection, the field written as U
    VectorField gridVelocityOld; // v_i^old: the particle-to-grid velocity, for FLIP
    ScalarField pressure;        // p from the projection

    // Advection-reflection's (METHODS §2a) values within a step, made on its first use:
    // u⁰ (the grid velocity the step starts from), the velocity after the first half's forces
    // (the reflection mirrors the projection alone) and, for euler advection, v_p before the
    // reflection (v_p⁰: advection does not change it).
    VectorField startVelocity;
    VectorField unprojectedVelocity;
    std::array<std::vector<double>, 3> startParticleVelocity;

    // g is the whole grid serially, this rank's slab grid under -parallel, where the transfer
    // fields carry `ghosts` ghost planes (the kernels' reach across the slab faces).
    explicit State(const Grid& g, int ghosts = 0)
        : gridMass(g, 1, ghosts, "m"), gridVelocity(g, 3, ghosts, "U"),
          gridVelocityOld(g, 3, ghosts, "Uold"), pressure(g, 1, 0, "p") {}
};

} // namespace fieldkit::pic3d
