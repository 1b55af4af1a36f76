// The projection of a staggered velocity field (pressure/FaceProjection.hpp, METHODS §3a) on one
// rank: D u = 0 after it (to round-off with the transforms, to the relative residual with
// multigrid), a discrete gradient removed whole with its potential as the pressure, idempotence,
// and the faces that walls, lids and obstacles prescribe.
//
// Tolerances. After a direct solve D u = (Δt/ρ)(b − L p) with a relative residual at round-off
// (≤ 1e-13 in test_pressure), so max|D u| ≤ 1e-12 max|D u*|. Multigrid to τ = 1e-10 leaves
// ‖D u‖₂ ≤ τ ‖D u*‖₂ for hypre's residual; its recursively updated residual differs from the
// true one by round-off growing with the iterations, so 2τ is asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/Loop.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "pressure/FaceProjection.hpp"
#include "pressure/PoissonSolver.hpp"

using namespace fieldkit;
using namespace fieldkit::pressure;

extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }

namespace {

using Faces = std::array<FaceCondition, 6>;

Faces faces(BoundaryKind kind) {
    Faces f;
    for (auto& face : f) face.kind = kind;
    return f;
}

struct Case {
    Grid grid;
    parallel::SlabDecomposition slabs;
    PressureDomain domain;
    std::unique_ptr<PoissonSolver> solver;
    Case(const Faces& f, PoissonMethod method, const CellKinds* kinds = nullptr,
         Index3 n = {16, 12, 10})
        : grid(n, Vec3(0.1, -0.2, 0.0), Vec3(1.0, 0.9, 0.7), f),
          slabs(grid, parallel::Communicator::serial()),
          domain(kinds ? PressureDomain(slabs, parallel::Communicator::serial(), *kinds)
                       : PressureDomain(slabs, parallel::Communicator::serial())),
          solver(makePoissonSolver(method, domain, {1e-10, 200})) {}
};

VectorField randomFaces(const Grid& g, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    VectorField f(g, 3, 0, "U");
    for (std::int64_t n = 0; n < f.size(); ++n) f.data()[n] = u(rng);
    return f;
}

double maxAbs(const Field<double>& f) {
    double m = 0;
    for (std::int64_t n = 0; n < f.size(); ++n) m = std::max(m, std::abs(f.data()[n]));
    return m;
}

double norm2(const ScalarField& f) {
    double s = 0;
    loopSerial(f.interior(), [&](int i, int j, int k) { s += f(i, j, k) * f(i, j, k); });
    return std::sqrt(s);
}

CellKinds ballOfSolid(const Grid& g) {
    CellKinds kinds(g, 1, 0, "kinds");
    loopSerial(g.global(), [&](int i, int j, int k) {
        const Vec3 r = g.cellCentre(i, j, k) - g.centre();
        kinds(i, j, k) = std::uint8_t(r.norm() < 0.2 ? CellKind::solid : CellKind::fluid);
    });
    return kinds;
}

} // namespace

TEST(FaceProjection, PeriodicBoxIsDivergenceFreeToRoundOffAndIdempotent) {
    Case c(faces(BoundaryKind::periodic), PoissonMethod::spectral);
    const FaceProjection projection(c.domain, *c.solver);
    VectorField u = randomFaces(c.grid, 1);
    ScalarField before(c.grid, 1, 0, "d"), p(c.grid, 1, 0, "p");
    projection.divergence(u, before);
    projection.project(u, p, 1.3, 0.01);
    EXPECT_LE(projection.maxDivergence(u), 1e-12 * maxAbs(before));
    const VectorField once = u;
    projection.project(u, p, 1.3, 0.01);
    for (std::int64_t n = 0; n < u.size(); ++n)
        ASSERT_NEAR(u.data()[n], once.data()[n], 1e-12 * maxAbs(once));
}

// u = G φ of a cell-centred φ (the two-point difference across each face) is removed whole, and
// p = (ρ/Δt) φ up to its mean: the staggered D G is what the transforms invert.
TEST(FaceProjection, RemovesADiscreteGradientWithItsPotentialAsThePressure) {
    Case c(faces(BoundaryKind::periodic), PoissonMethod::spectral);
    const Grid& g = c.grid;
    ScalarField phi(g, 1, 0, "phi");
    loopSerial(g.global(), [&](int i, int j, int k) {
        const Vec3 x = g.cellCentre(i, j, k) - g.origin();
        phi(i, j, k) =
            std::cos(2 * M_PI * x[0] / g.length()[0]) * std::sin(4 * M_PI * x[1] / g.length()[1]) +
            0.5 * std::cos(2 * M_PI * x[2] / g.length()[2]);
    });
    VectorField u(g, 3, 0, "U");
    loopSerial(g.global(), [&](int i, int j, int k) {
        const Index3 at{i, j, k};
        for (int a = 0; a < 3; ++a) {
            Index3 b = at;
            b[a] = (b[a] + g.cells(a) - 1) % g.cells(a);
            u(i, j, k, a) = (phi(i, j, k) - phi(b[0], b[1], b[2])) / g.spacing(a);
        }
    });
    const double rho = 2.0, dt = 0.05;
    const FaceProjection projection(c.domain, *c.solver);
    ScalarField p(g, 1, 0, "p");
    const double scale = maxAbs(u);
    projection.project(u, p, rho, dt);
    EXPECT_LE(maxAbs(u), 1e-12 * scale);
    c.domain.removeFluidMean(phi);
    loopSerial(g.global(), [&](int i, int j, int k) {
        ASSERT_NEAR(p(i, j, k), rho / dt * phi(i, j, k), 1e-12 * rho / dt);
    });
}

TEST(FaceProjection, ClosedBoxWithALidIsDivergenceFreeWithNoFluxThroughTheWalls) {
    Faces f = faces(BoundaryKind::wall);
    f[Face::ymax].kind = BoundaryKind::movingWall;
    f[Face::ymax].velocity = Vec3(1, 0, 0);
    Case c(f, PoissonMethod::cosine);
    const FaceProjection projection(c.domain, *c.solver);
    VectorField u = randomFaces(c.grid, 2);
    ScalarField before(c.grid, 1, 0, "d"), p(c.grid, 1, 0, "p");
    projection.applyFaceRules(u);
    projection.divergence(u, before);
    projection.project(u, p, 1.0, 0.02);
    EXPECT_LE(projection.maxDivergence(u), 1e-12 * maxAbs(before));
    loopSerial(c.grid.global(), [&](int i, int j, int k) {
        const Index3 at{i, j, k};
        for (int a = 0; a < 3; ++a) {
            if (at[a] == 0) {
                ASSERT_EQ(u(i, j, k, a), 0.0);
            }
        }
    });
}

TEST(FaceProjection, ObstacleByMultigridReachesTheToleranceAndBlocksTheSolidFaces) {
    const Grid g({16, 12, 10}, Vec3(0.1, -0.2, 0.0), Vec3(1.0, 0.9, 0.7),
                 faces(BoundaryKind::wall));
    const CellKinds kinds = ballOfSolid(g);
    Case c(faces(BoundaryKind::wall), PoissonMethod::multigrid, &kinds);
    const FaceProjection projection(c.domain, *c.solver);
    VectorField u = randomFaces(c.grid, 3);
    ScalarField before(c.grid, 1, 0, "d"), after(c.grid, 1, 0, "d"), p(c.grid, 1, 0, "p");
    projection.applyFaceRules(u);
    projection.divergence(u, before);
    const PoissonReport report = projection.project(u, p, 1.0, 0.02);
    EXPECT_TRUE(report.converged);
    projection.divergence(u, after);
    EXPECT_LE(norm2(after), 2e-10 * norm2(before));
    int solidFaces = 0;
    loopSerial(c.grid.global(), [&](int i, int j, int k) {
        const Index3 at{i, j, k};
        for (int a = 0; a < 3; ++a) {
            Index3 b = at;
            b[a] -= 1;
            if (b[a] < 0) continue;
            if (kinds(i, j, k) == 1 || kinds(b[0], b[1], b[2]) == 1) {
                ++solidFaces;
                ASSERT_EQ(u(i, j, k, a), 0.0);
            }
        }
    });
    EXPECT_GT(solidFaces, 100);
}

TEST(FaceProjection, LiquidBelowAirIsDivergenceFreeOnTheLiquidCells) {
    const Grid g({12, 16, 1}, Vec3::Zero(), Vec3(1.0, 1.0, 1.0 / 12), faces(BoundaryKind::wall));
    CellKinds kinds(g, 1, 0, "kinds");
    loopSerial(g.global(), [&](int i, int j, int k) {
        kinds(i, j, k) = std::uint8_t(j < 9 ? CellKind::fluid : CellKind::air);
    });
    Faces f = faces(BoundaryKind::wall);
    f[Face::zmin].kind = f[Face::zmax].kind = BoundaryKind::periodic;
    Case c(f, PoissonMethod::multigrid, &kinds, {12, 16, 1});
    const FaceProjection projection(c.domain, *c.solver);
    VectorField u = randomFaces(c.grid, 4);
    ScalarField before(c.grid, 1, 0, "d"), after(c.grid, 1, 0, "d"), p(c.grid, 1, 0, "p");
    projection.applyFaceRules(u);
    projection.divergence(u, before);
    EXPECT_TRUE(projection.project(u, p, 1.0, 0.02).converged);
    projection.divergence(u, after);
    EXPECT_LE(norm2(after), 2e-10 * norm2(before));
}

TEST(FaceProjection, RejectsAnOutletItCannotHoldYet) {
    Faces f = faces(BoundaryKind::wall);
    f[Face::xmax].kind = BoundaryKind::outlet;
    Case c(f, PoissonMethod::cosine);
    EXPECT_THROW(FaceProjection(c.domain, *c.solver), std::invalid_argument);
}
