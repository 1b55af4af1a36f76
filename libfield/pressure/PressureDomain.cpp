#include "pressure/PressureDomain.hpp"

#include <cmath>
#include <stdexcept>

#include "core/Loop.hpp"
#include "parallel/Halo.hpp"

namespace fieldkit::pressure {

FaceRule faceRule(BoundaryKind kind) {
    switch (kind) {
    case BoundaryKind::periodic: return FaceRule::periodic;
    case BoundaryKind::outlet: return FaceRule::dirichlet;
    case BoundaryKind::wall:
    case BoundaryKind::movingWall:
    case BoundaryKind::inlet: return FaceRule::neumann;
    }
    return FaceRule::neumann;
}

PressureDomain::PressureDomain(const parallel::SlabDecomposition& slabs,
                               const parallel::Communicator& comm)
    : slabs_(slabs), comm_(comm), kinds_(slabs.localGrid(), 1, 2, "cellKind") {
    classify();
}

PressureDomain::PressureDomain(const parallel::SlabDecomposition& slabs,
                               const parallel::Communicator& comm, const CellKinds& kinds)
    : slabs_(slabs), comm_(comm), kinds_(slabs.localGrid(), 1, 2, "cellKind") {
    if (!(kinds.interior() == kinds_.interior()))
        throw std::invalid_argument("PressureDomain: the cell kinds must cover this rank's slab");
    const auto in = kinds.view();
    auto out = kinds_.view();
    loopSerial(kinds_.interior(), [&](int i, int j, int k) {
        if (in(i, j, k) > std::uint8_t(CellKind::air))
            throw std::invalid_argument(
                "PressureDomain: a cell kind that is not fluid, solid or air");
        out(i, j, k) = in(i, j, k);
    });
    classify();
}

void PressureDomain::classify() {
    const Grid& g = grid();
    for (int f = 0; f < 6; ++f) faces_[f] = faceRule(g.face(Face(f)).kind);
    for (int a = 0; a < 3; ++a)
        if ((faces_[2 * a] == FaceRule::periodic) != (faces_[2 * a + 1] == FaceRule::periodic))
            throw std::invalid_argument("PressureDomain: a periodic face whose opposite is not");
    parallel::fillGhosts(kinds_, slabs_, comm_);
    std::int64_t fluid = 0, air = 0;
    const auto v = kinds_.view();
    loopSerial(kinds_.interior(), [&](int i, int j, int k) {
        fluid += v(i, j, k) == std::uint8_t(CellKind::fluid);
        air += v(i, j, k) == std::uint8_t(CellKind::air);
    });
    fluidCells_ = comm_.sum(fluid);
    bool dirichletFace = false;
    for (int f = 0; f < 6; ++f)
        dirichletFace = dirichletFace || (faces_[f] == FaceRule::dirichlet && g.cells(f / 2) > 1);
    singular_ = !dirichletFace && comm_.sum(air) == 0;
}

CellStencil PressureDomain::stencil(int i, int j, int k) const {
    const Grid& g = grid();
    CellStencil s;
    const Index3 at{i, j, k};
    for (int a = 0; a < 3; ++a) {
        const int n = g.cells(a);
        if (n == 1) continue;
        const double w = 1.0 / (g.spacing(a) * g.spacing(a));
        for (int side = 0; side < 2; ++side) {
            Index3 nb = at;
            nb[a] += side == 0 ? -1 : 1;
            if (nb[a] < 0 || nb[a] >= n) {
                const FaceRule rule = faces_[2 * a + side];
                if (rule == FaceRule::neumann) continue;
                if (rule == FaceRule::dirichlet) {
                    s.diagonal -= 2 * w;
                    continue;
                }
            }
            switch (CellKind(kinds_(nb[0], nb[1], nb[2]))) {
            case CellKind::fluid:
                s.neighbour[2 * a + side] += w;
                s.diagonal -= w;
                break;
            case CellKind::air: s.diagonal -= w; break;
            case CellKind::solid: break;
            }
        }
    }
    return s;
}

void PressureDomain::apply(const ScalarField& p, ScalarField& out) const {
    const ScalarField q = parallel::withGhosts(p, 1, slabs_, comm_);
    const auto pv = q.view();
    auto o = out.view();
    parallelFor(kinds_.interior(), [&](int i, int j, int k) {
        if (!fluid(i, j, k)) {
            o(i, j, k) = 0;
            return;
        }
        const CellStencil s = stencil(i, j, k);
        o(i, j, k) = s.diagonal * pv(i, j, k) + s.neighbour[0] * pv(i - 1, j, k) +
                     s.neighbour[1] * pv(i + 1, j, k) + s.neighbour[2] * pv(i, j - 1, k) +
                     s.neighbour[3] * pv(i, j + 1, k) + s.neighbour[4] * pv(i, j, k - 1) +
                     s.neighbour[5] * pv(i, j, k + 1);
    });
}

double PressureDomain::fluidMean(const ScalarField& f) const {
    const auto v = f.view();
    const auto kinds = kinds_.view();
    const double local = parallelSum(kinds_.interior(), [&](int i, int j, int k) {
        return kinds(i, j, k) == 0 ? v(i, j, k) : 0.0;
    });
    return fluidCells_ > 0 ? comm_.sum(local) / double(fluidCells_) : 0.0;
}

void PressureDomain::removeFluidMean(ScalarField& f) const {
    const double mean = fluidMean(f);
    auto v = f.view();
    const auto kinds = kinds_.view();
    parallelFor(kinds_.interior(), [&](int i, int j, int k) {
        if (kinds(i, j, k) == 0) v(i, j, k) -= mean;
    });
}

double PressureDomain::relativeResidual(const ScalarField& b, const ScalarField& p) const {
    ScalarField lp(grid(), 1, 0, "Lp");
    apply(p, lp);
    const double mean = singular_ ? fluidMean(b) : 0.0;
    const auto bv = b.view();
    const auto lv = lp.view();
    const double r2 = comm_.sum(parallelSum(kinds_.interior(), [&](int i, int j, int k) {
        if (!fluid(i, j, k)) return 0.0;
        const double r = bv(i, j, k) - mean - lv(i, j, k);
        return r * r;
    }));
    const double b2 = comm_.sum(parallelSum(kinds_.interior(), [&](int i, int j, int k) {
        if (!fluid(i, j, k)) return 0.0;
        const double c = bv(i, j, k) - mean;
        return c * c;
    }));
    return b2 > 0 ? std::sqrt(r2 / b2) : 0.0;
}

bool PressureDomain::solid(const Index3& c) const {
    const Grid& g = grid();
    for (int d = 0; d < 3; ++d)
        if (!g.periodic(d) && (c[d] < 0 || c[d] >= g.cells(d))) return false;
    return kinds_(c[0], c[1], c[2]) == std::uint8_t(CellKind::solid);
}

bool PressureDomain::obstacleFace(Index3 f, int a) const {
    if (solid(f)) return true;
    f[a] -= 1;
    return solid(f);
}

} // namespace fieldkit::pressure
