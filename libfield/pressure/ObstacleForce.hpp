#pragma once
// The load the fluid puts on the obstacles (the solid cells of a PressureDomain) on the
// staggered grid: the discrete surface balance of the momentum equation over the staircase, the
// boundary terms its sums over the fluid faces leave when they telescope (METHODS §3a):
//   - pressure: each face between a fluid cell f and a solid cell along a carries p_f on the
//     face's area A_a, pushing into the solid (the projection's −(Δt/ρ) G p summed along a row of
//     fluid faces leaves p at its two ends);
//   - viscosity: each fluid face whose neighbour along d the explicit viscous step
//     (StaggeredFields.hpp) takes from an obstacle loses ρν (u − u_nb) V / dx_d² to it, with
//     u_nb = −u across an obstacle's face (the no-slip image, 2 ρν u A_d / dx_d) and u_nb = 0
//     on an obstacle's own face.
// These are the boundary terms of the grid's equations (test_obstacles). The particles also
// deposit momentum onto the obstacle's own faces, which the projection's face rules set to 0:
// obstacleFaceLoad is that momentum as a rate, the rest of what the obstacle takes from the
// fluid. Walls' loads are not included. Each contribution acts at the centre of the obstacle face
// it crosses (or is), for the moment.
#include "core/Field.hpp"
#include "core/Vec3.hpp"
#include "pressure/PressureDomain.hpp"

namespace fieldkit::pressure {

struct Load {
    Vec3 force = Vec3::Zero();
    Vec3 moment = Vec3::Zero(); // about the centre given
};

// u: the face velocity, p: the pressure, both this rank's slab (ghosts not read); summed over
// the ranks. Collective.
Load obstacleLoad(const PressureDomain& domain, const VectorField& u, const ScalarField& p,
                  double rho, double nu, const Vec3& centre);

// Σ m_f u_f / dt over the faces of the solid cells (those with a solid cell on either side; not
// a wall's), with u the velocity the projection starts from and m the faces' particle mass: the
// momentum the face rules take out of the fluid per unit time, its moment about the origin.
// Summed over the ranks. Collective.
Load obstacleFaceLoad(const PressureDomain& domain, const VectorField& faceMass,
                      const VectorField& u, double dt);

} // namespace fieldkit::pressure
