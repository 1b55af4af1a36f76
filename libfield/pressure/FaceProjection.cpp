#include "pressure/FaceProjection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/Loop.hpp"
#include "parallel/Halo.hpp"
#include "pressure/StaggeredFields.hpp"

namespace fieldkit::pressure {

namespace {

bool solidCell(const PressureDomain& d, int i, int j, int k) {
    return d.kind(i, j, k) == CellKind::solid;
}

} // namespace

FaceProjection::FaceProjection(const PressureDomain& domain, PoissonSolver& solver)
    : domain_(domain), solver_(solver) {
    for (int f = 0; f < 6; ++f)
        if (domain.face(Face(f)) == FaceRule::dirichlet)
            throw std::invalid_argument(std::string("FaceProjection: the outlet on ") +
                                        faceNames[std::size_t(f)] +
                                        " is not yet held on the staggered grid");
}

void FaceProjection::applyFaceRules(VectorField& u) const {
    const Grid& g = domain_.grid();
    auto v = u.view();
    parallelFor(g.local(), [&](int i, int j, int k) {
        const Index3 at{i, j, k};
        for (int a = 0; a < 3; ++a) {
            if (g.cells(a) == 1) continue;
            Index3 below = at;
            below[a] -= 1;
            const bool boxFace = at[a] == 0 && !g.periodic(a);
            if (boxFace)
                v(i, j, k, a) = boundaryFaceVelocity(g, a, 0);
            else if (solidCell(domain_, i, j, k) ||
                     solidCell(domain_, below[0], below[1], below[2]))
                v(i, j, k, a) = 0.0;
        }
    });
}

void FaceProjection::divergence(const VectorField& u, ScalarField& out) const {
    faceDivergence(domain_, u, out);
}

double FaceProjection::maxDivergence(const VectorField& u) const {
    return maxFaceDivergence(domain_, u);
}

PoissonReport FaceProjection::project(VectorField& u, ScalarField& p, double rho, double dt) const {
    const Grid& g = domain_.grid();
    applyFaceRules(u);
    ScalarField b(g, 1, 0, "b");
    divergence(u, b);
    const double scale = rho / dt;
    auto bv = b.view();
    parallelFor(b.interior(), [&](int i, int j, int k) { bv(i, j, k) *= scale; });
    const PoissonReport report = solver_.solve(b, p);
    // G p across each face between two cells that are fluid or air (p = 0 at air: the solver's
    // return); faces that applyFaceRules set, and faces with no fluid side, keep their values.
    const ScalarField q = parallel::withGhosts(p, 1, domain_.slabs(), domain_.communicator());
    const auto pv = q.view();
    auto v = u.view();
    const double step = dt / rho;
    parallelFor(g.local(), [&](int i, int j, int k) {
        const Index3 at{i, j, k};
        for (int a = 0; a < 3; ++a) {
            if (g.cells(a) == 1 || (at[a] == 0 && !g.periodic(a))) continue;
            Index3 below = at;
            below[a] -= 1;
            const bool here = domain_.fluid(i, j, k);
            const bool there = domain_.fluid(below[0], below[1], below[2]);
            if (!(here || there) || solidCell(domain_, i, j, k) ||
                solidCell(domain_, below[0], below[1], below[2]))
                continue;
            v(i, j, k, a) -= step * (pv(i, j, k) - pv(below[0], below[1], below[2])) / g.spacing(a);
        }
    });
    return report;
}

} // namespace fieldkit::pressure
