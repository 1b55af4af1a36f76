#pragma once
// Everything a pic3d step reads and writes. The velocity lives on the staggered (MAC) grid of
// METHODS §3a (particles/FaceTransfer.hpp's layout); its cell-centred means are what is written
// as U and sampled. An exact restart needs the particles (with C for APIC) and the face
// velocity (advection through the grid uses it), both written every time.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/Field.hpp"
#include "core/ParticleSet.hpp"

namespace fieldkit::pic3d {

struct State {
    ParticleSet particles;
    VectorField faceMass;        // m_{i,a}, per face component
    VectorField faceVelocity;    // u_{i,a}: after the projection, written as Uf
    VectorField faceVelocityOld; // the particle-to-grid velocity, for FLIP
    VectorField cellVelocity;    // U: the faces' means at the cell centres
    ScalarField pressure;        // p from the projection
    // The obstacles of setFields' solid regions (empty without): the mask, on a slab with the
    // ghost planes keepOutOfSolids reads (particles/Obstacles.hpp), and their signed distance
    // when the start time had it; both written back each time.
    std::optional<Field<std::uint8_t>> solid;
    std::optional<ScalarField> solidDistance;

    // Advection-reflection's (METHODS §2a) values within a step, made on its first use:
    // u⁰ (the face velocity the step starts from), the velocity after the first half's forces
    // (the reflection mirrors the projection alone) and, for euler advection, v_p before the
    // reflection (v_p⁰: advection does not change it).
    VectorField startVelocity;
    VectorField unprojectedVelocity;
    std::array<std::vector<double>, 3> startParticleVelocity;

    // g is the whole grid serially, this rank's slab grid under -parallel, where the transfer
    // fields carry `ghosts` ghost planes (the kernels' reach across the slab faces).
    explicit State(const Grid& g, int ghosts = 0)
        : faceMass(g, 3, ghosts, "m"), faceVelocity(g, 3, ghosts, "Uf"),
          faceVelocityOld(g, 3, ghosts, "Ufold"), cellVelocity(g, 3, 0, "U"),
          pressure(g, 1, 0, "p") {}
};

} // namespace fieldkit::pic3d
