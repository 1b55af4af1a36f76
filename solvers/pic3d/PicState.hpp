#pragma once
// Everything a pic3d step reads and writes; an exact restart needs the particles (with C for
// APIC) and the grid velocity (advection through the grid uses it), both written every time.
#include "core/Field.hpp"
#include "core/ParticleSet.hpp"

namespace fieldkit::pic3d {

struct State {
    ParticleSet particles;
    ScalarField gridMass;        // m_i
    VectorField gridVelocity;    // v_i: after the projection, the field written as U
    VectorField gridVelocityOld; // v_i^old: the particle-to-grid velocity, for FLIP
    ScalarField pressure;        // p from the projection

    explicit State(const Grid& g)
        : gridMass(g, 1, 0, "m"), gridVelocity(g, 3, 0, "U"), gridVelocityOld(g, 3, 0, "Uold"),
          pressure(g, 1, 0, "p") {}
};

} // namespace fieldkit::pic3d
