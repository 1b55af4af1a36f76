#pragma once
// METHODS §3a's projection of a staggered velocity field (particles/FaceTransfer.hpp's layout:
// component a at index i is the face below cell i along a) onto the discretely
// divergence-free fields of a PressureDomain:
//   b = (ρ/Δt) D u*,  L p = b (any PoissonSolver of the domain),  u = u* − (Δt/ρ) G p,
// with D the two-point divergence of the faces of each fluid cell and G the two-point gradient
// across each face, so that D u = (Δt/ρ)(b − L p): zero to round-off after the direct solves,
// to the solver's relative residual after multigrid. The face rules are PressureDomain's:
//   - a face between two fluid cells (across a periodic box face too) is updated;
//   - a face next to a solid cell is the solid's velocity, 0; a box face of kind wall,
//     movingWall or inlet is its normal velocity (0, 0, the inlet's); the upper boundary faces
//     of a wall axis are not stored and take that value in D;
//   - a face between a fluid and an air cell uses p = 0 at the air cell's centre.
// Outlets are not yet held on this layout (their upper face has no storage): the constructor
// rejects them.
#include "core/Field.hpp"
#include "pressure/PoissonSolver.hpp"
#include "pressure/PressureDomain.hpp"

namespace fieldkit::pressure {

class FaceProjection {
public:
    // The domain and the solver must outlive the projection. std::invalid_argument on an
    // outlet face.
    FaceProjection(const PressureDomain& domain, PoissonSolver& solver);

    // Projects u (this rank's slab of faces, any ghosts: not read) and writes p; p's values on
    // entry are the iterative solver's first guess. Collective.
    PoissonReport project(VectorField& u, ScalarField& p, double rho, double dt) const;

    // Sets the faces the rules above prescribe (solid and box faces); project() does it first.
    void applyFaceRules(VectorField& u) const;
    // pressure/StaggeredFields.hpp's faceDivergence and maxFaceDivergence on the domain.
    void divergence(const VectorField& u, ScalarField& out) const;
    double maxDivergence(const VectorField& u) const;

private:
    const PressureDomain& domain_;
    PoissonSolver& solver_;
};

} // namespace fieldkit::pressure
