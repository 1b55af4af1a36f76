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
// So in a steady Stokes flow the force on the obstacles equals the body force on the fluid
// faces (test_obstacles). Walls' loads are not included. Each contribution acts at the centre
// of the obstacle face it crosses, for the moment.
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

} // namespace fieldkit::pressure
