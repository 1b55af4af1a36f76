#include "pressure/StaggeredFields.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Loop.hpp"
#include "parallel/Halo.hpp"

namespace fieldkit::pressure {

double boundaryFaceVelocity(const Grid& g, int axis, int side) {
    const FaceCondition& f = g.face(Face(2 * axis + side));
    return f.kind == BoundaryKind::inlet ? f.velocity[axis] : 0.0;
}

namespace {

bool solidCell(const PressureDomain& d, const Index3& c) {
    return d.kind(c[0], c[1], c[2]) == CellKind::solid;
}

// The face above cell `at` along a (the next cell's lower face), by the face rules.
double upperFace(const PressureDomain& d, const FieldView<const double>& u, const Index3& at,
                 int a) {
    const Grid& g = d.grid();
    Index3 above = at;
    above[a] += 1;
    if (above[a] == g.cells(a) && !g.periodic(a)) return boundaryFaceVelocity(g, a, 1);
    if (solidCell(d, above)) return 0.0;
    return u(above[0], above[1], above[2], a);
}

// The face below cell `at` along a, by the face rules.
double lowerFace(const PressureDomain& d, const FieldView<const double>& u, const Index3& at,
                 int a) {
    const Grid& g = d.grid();
    Index3 below = at;
    below[a] -= 1;
    if (at[a] == 0 && !g.periodic(a)) return boundaryFaceVelocity(g, a, 0);
    if (solidCell(d, at) || solidCell(d, below)) return 0.0;
    return u(at[0], at[1], at[2], a);
}

} // namespace

void faceDivergence(const PressureDomain& domain, const VectorField& u, ScalarField& out) {
    const Grid& g = domain.grid();
    const VectorField w = parallel::withGhosts(u, 1, domain.slabs(), domain.communicator());
    const auto v = w.view();
    auto o = out.view();
    parallelFor(g.local(), [&](int i, int j, int k) {
        if (!domain.fluid(i, j, k)) {
            o(i, j, k) = 0.0;
            return;
        }
        const Index3 at{i, j, k};
        double div = 0.0;
        for (int a = 0; a < 3; ++a)
            if (g.cells(a) > 1)
                div += (upperFace(domain, v, at, a) - lowerFace(domain, v, at, a)) / g.spacing(a);
        o(i, j, k) = div;
    });
}

double maxFaceDivergence(const PressureDomain& domain, const VectorField& u) {
    ScalarField d(domain.grid(), 1, 0, "divU");
    faceDivergence(domain, u, d);
    const auto v = d.view();
    double m = 0;
    loopSerial(d.interior(), [&](int i, int j, int k) { m = std::max(m, std::abs(v(i, j, k))); });
    return domain.communicator().max(m);
}

void cellsFromFaces(const PressureDomain& domain, const VectorField& faces, VectorField& cells) {
    const Grid& g = domain.grid();
    const VectorField w = parallel::withGhosts(faces, 1, domain.slabs(), domain.communicator());
    const auto v = w.view();
    auto o = cells.view();
    parallelFor(g.local(), [&](int i, int j, int k) {
        const Index3 at{i, j, k};
        for (int a = 0; a < 3; ++a)
            o(i, j, k, a) = g.cells(a) == 1
                                ? v(i, j, k, a)
                                : 0.5 * (lowerFace(domain, v, at, a) + upperFace(domain, v, at, a));
    });
}

void facesFromCells(const PressureDomain& domain, const VectorField& cells, VectorField& faces) {
    const Grid& g = domain.grid();
    const VectorField w = parallel::withGhosts(cells, 1, domain.slabs(), domain.communicator());
    const auto v = w.view();
    auto o = faces.view();
    parallelFor(g.local(), [&](int i, int j, int k) {
        const Index3 at{i, j, k};
        for (int a = 0; a < 3; ++a) {
            Index3 below = at;
            below[a] -= 1;
            if (g.cells(a) == 1)
                o(i, j, k, a) = v(i, j, k, a);
            else if (at[a] == 0 && !g.periodic(a))
                o(i, j, k, a) = boundaryFaceVelocity(g, a, 0);
            else
                o(i, j, k, a) = 0.5 * (v(below[0], below[1], below[2], a) + v(i, j, k, a));
        }
    });
}

double explicitViscousLimit(const Grid& g, double nu) {
    double sum = 0;
    for (int a = 0; a < 3; ++a)
        if (g.cells(a) > 1) sum += 1.0 / (g.spacing(a) * g.spacing(a));
    return sum > 0 && nu > 0 ? 1.0 / (2 * nu * sum) : std::numeric_limits<double>::infinity();
}

namespace {

// diffuseExplicitly's step; Obstacles: whether any cell is solid (without, no cell kind is read,
// so a box without obstacles steps as fast as before they were built).
template <bool Obstacles>
void diffuse(const PressureDomain& domain, VectorField& u, double nu, double dt) {
    const Grid& g = domain.grid();
    const VectorField w = parallel::withGhosts(u, 1, domain.slabs(), domain.communicator());
    const auto v = w.view();
    auto o = u.view();
    // The domain's kinds reach the two cells below a face on the slab's first plane that a
    // neighbour face's lower cell may be.
    const auto solid = [&](const Index3& c) {
        if constexpr (!Obstacles) return false;
        return domain.solid(c);
    };
    const auto obstacleFace = [&](const Index3& f, int a) {
        if constexpr (!Obstacles) return false;
        return domain.obstacleFace(f, a);
    };
    // Component a's neighbour of face `at` along d (side −1 or +1), mirrored beyond a wall and
    // beyond an obstacle's face.
    const auto neighbour = [&](const Index3& at, int a, int d, int side) {
        Index3 nb = at;
        nb[d] += side;
        const int n = g.cells(d);
        if (d == a) {
            if (!g.periodic(d)) {
                if (nb[d] == n) return 0.0; // the upper wall face
                if (nb[d] < 0) {            // beyond the lower wall face: odd about it
                    nb[d] = -nb[d];
                    return -v(nb[0], nb[1], nb[2], a);
                }
            }
            if (obstacleFace(nb, a)) return 0.0; // an obstacle's face along its normal
            return v(nb[0], nb[1], nb[2], a);    // the ghost layer wraps periodic axes
        }
        if (!g.periodic(d) && (nb[d] < 0 || nb[d] >= n)) {
            const double wall = g.face(Face(2 * d + (side > 0 ? 1 : 0))).velocity[a];
            return 2 * wall - v(at[0], at[1], at[2], a); // no slip: odd about the wall's velocity
        }
        Index3 nbBelow = nb;
        nbBelow[a] -= 1;
        const bool solidAbove = solid(nb);
        const bool solidBelow = solid(nbBelow);
        // Both cells of the neighbour face solid: the obstacle's face lies half-way, no slip
        // is odd about it; one of them solid: the neighbour is an obstacle's corner face, 0.
        if (solidAbove && solidBelow) return -v(at[0], at[1], at[2], a);
        if (solidAbove || solidBelow) return 0.0;
        return v(nb[0], nb[1], nb[2], a);
    };
    parallelFor(g.local(), [&](int i, int j, int k) {
        const Index3 at{i, j, k};
        for (int a = 0; a < 3; ++a) {
            if (!g.periodic(a) && at[a] == 0) continue; // the lower wall face
            if (obstacleFace(at, a)) continue;          // the projection sets it
            const double here = v(i, j, k, a);
            double lap = 0;
            for (int d = 0; d < 3; ++d) {
                if (g.cells(d) == 1) continue;
                lap += (neighbour(at, a, d, -1) + neighbour(at, a, d, 1) - 2 * here) /
                       (g.spacing(d) * g.spacing(d));
            }
            o(i, j, k, a) = here + nu * dt * lap;
        }
    });
}

} // namespace

void diffuseExplicitly(const PressureDomain& domain, VectorField& u, double nu, double dt) {
    if (domain.everyCellFluid())
        diffuse<false>(domain, u, nu, dt);
    else
        diffuse<true>(domain, u, nu, dt);
}

} // namespace fieldkit::pressure
