// The pressure solves (libfield/pressure): L p = b with PressureDomain's 7-point operator, by
// the transforms (spectral, cosine) and by hypre's PCG + PFMG (multigrid), on one rank.
//
// Tolerances. A manufactured solution p*, b = L p*, is recovered by the direct solves to
// round-off amplified by L's condition number, κ ≈ (2n/π)² ≈ 100-400 at n ≤ 32 (largest over
// smallest eigenvalue), so |p − p*| ≤ 1e-12 max|p*| (κ ε ≈ 1e-13); their relative residual is
// at round-off, ≤ 1e-13. An iterative solve to relative residual τ is within κ τ of p*
// (‖e‖ ≤ ‖L⁻¹‖ ‖r‖), so with τ = 1e-10 the bound is 1e-7 max|p*| at these sizes.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/Field.hpp"
#include "core/Grid.hpp"
#include "core/Loop.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "pressure/MultigridPoisson.hpp"
#include "pressure/PoissonSolver.hpp"
#include "pressure/TransformPoisson.hpp"

using namespace fieldkit;
using namespace fieldkit::pressure;

// These tests start MPI (hypre needs a communicator, MPI_COMM_SELF on one rank). In the
// sanitizer build LeakSanitizer must unwind Open MPI's allocations slowly (its libraries keep no
// frame pointers) for tests/lsan.supp to recognise them; AddressSanitizer reads this hook, other
// builds never call it, and ASAN_OPTIONS still overrides it.
extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }

namespace {

using Faces = std::array<FaceCondition, 6>;

Faces faces(BoundaryKind x, BoundaryKind y, BoundaryKind z) {
    Faces f;
    const BoundaryKind kinds[3] = {x, y, z};
    for (int a = 0; a < 3; ++a) f[2 * a].kind = f[2 * a + 1].kind = kinds[a];
    return f;
}

struct Problem {
    Grid grid;
    parallel::SlabDecomposition slabs;
    Problem(Index3 n, const Faces& f)
        : grid(n, Vec3::Zero(), Vec3(1.0, 1.3, 0.8), f),
          slabs(grid, parallel::Communicator::serial()) {}
    PressureDomain domain() const { return {slabs, parallel::Communicator::serial()}; }
    PressureDomain domain(const CellKinds& kinds) const {
        return {slabs, parallel::Communicator::serial(), kinds};
    }
};

// A smooth-plus-random p* on the fluid cells (0 elsewhere), fluid mean 0 when L is singular.
ScalarField manufactured(const PressureDomain& d, unsigned seed) {
    ScalarField p(d.grid(), 1, 0, "p");
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    auto v = p.view();
    loopSerial(p.interior(), [&](int i, int j, int k) {
        const Vec3 x = d.grid().cellCentre(i, j, k);
        v(i, j, k) =
            d.fluid(i, j, k) ? std::cos(3 * x[0]) * std::sin(2 * x[1] + x[2]) + 0.3 * u(rng) : 0.0;
    });
    if (d.singular()) d.removeFluidMean(p);
    return p;
}

double maxAbs(const ScalarField& f) {
    double m = 0;
    loopSerial(f.interior(), [&](int i, int j, int k) { m = std::max(m, std::abs(f(i, j, k))); });
    return m;
}

double maxDifference(const ScalarField& a, const ScalarField& b) {
    double m = 0;
    loopSerial(a.interior(),
               [&](int i, int j, int k) { m = std::max(m, std::abs(a(i, j, k) - b(i, j, k))); });
    return m;
}

// Solves L p = L p*: max|p − p*| / max|p*|, ‖b − L p‖/‖b‖ measured, and the solver's report.
struct Recovery {
    double error = 0;
    double residual = 0;
    PoissonReport report;
};
Recovery recover(PoissonSolver& solver, const PressureDomain& d, unsigned seed = 1) {
    const ScalarField exact = manufactured(d, seed);
    ScalarField b(d.grid(), 1, 0, "b");
    d.apply(exact, b);
    ScalarField p(d.grid(), 1, 0, "p");
    Recovery r;
    r.report = solver.solve(b, p);
    r.error = maxDifference(p, exact) / maxAbs(exact);
    r.residual = d.relativeResidual(b, p);
    return r;
}

// A ball of solid cells (an obstacle) in the middle of the box.
CellKinds withBall(const Grid& g, CellKind inside) {
    CellKinds kinds(g, 1, 0, "kinds");
    const Vec3 c = g.centre();
    const double r = 0.25 * g.length().minCoeff();
    loopSerial(kinds.interior(), [&](int i, int j, int k) {
        Vec3 x = g.cellCentre(i, j, k) - c;
        if (g.cells(2) == 1) x[2] = 0;
        kinds(i, j, k) = std::uint8_t(x.norm() < r ? inside : CellKind::fluid);
    });
    return kinds;
}

const auto P = BoundaryKind::periodic;
const auto W = BoundaryKind::wall;
const auto O = BoundaryKind::outlet;

} // namespace

// Every face combination of one axis (periodic, wall|wall, outlet|outlet, wall|outlet,
// outlet|wall) is solved exactly by its transform.
TEST(TransformPoisson, RecoversManufacturedSolutionForEveryFaceRule) {
    std::vector<Faces> cases = {faces(P, P, P), faces(W, W, W), faces(O, O, O), faces(W, P, O),
                                faces(P, W, W)};
    Faces mixed = faces(W, P, W);
    mixed[xmax].kind = O; // wall | outlet along x
    mixed[zmin].kind = O; // outlet | wall along z
    cases.push_back(mixed);
    for (const Faces& f : cases) {
        const Problem pr({12, 10, 8}, f);
        const PressureDomain d = pr.domain();
        TransformPoisson solver(d);
        const Recovery r = recover(solver, d);
        EXPECT_LE(r.error, 1e-12);
        EXPECT_LE(r.residual, 1e-13);
        EXPECT_EQ(r.report.iterations, 0);
        EXPECT_TRUE(r.report.converged);
        EXPECT_FALSE(r.report.relativeResidual); // direct: not measured by solve()
        EXPECT_EQ(solver.method(), f[0].kind == P && f[2].kind == P && f[4].kind == P
                                       ? PoissonMethod::spectral
                                       : PoissonMethod::cosine);
    }
}

// A 2D case (one cell along z) couples nothing along z.
TEST(TransformPoisson, TwoDimensionalCaseHasNoCouplingAlongTheSingleCell) {
    const Problem pr({16, 12, 1}, faces(W, W, P));
    const PressureDomain d = pr.domain();
    TransformPoisson solver(d);
    EXPECT_LE(recover(solver, d).error, 1e-12);
}

// With no Dirichlet face the mean of b is not seen and p comes back with mean zero.
TEST(TransformPoisson, SingularProblemIgnoresTheMeanOfTheRightHandSide) {
    const Problem pr({8, 8, 8}, faces(W, W, P));
    const PressureDomain d = pr.domain();
    ASSERT_TRUE(d.singular());
    TransformPoisson solver(d);
    const ScalarField exact = manufactured(d, 3);
    ScalarField b(d.grid(), 1, 0, "b"), shifted(d.grid(), 1, 0, "b1");
    d.apply(exact, b);
    loopSerial(b.interior(), [&](int i, int j, int k) { shifted(i, j, k) = b(i, j, k) + 2.5; });
    ScalarField p(d.grid(), 1, 0, "p"), q(d.grid(), 1, 0, "q");
    solver.solve(b, p);
    solver.solve(shifted, q);
    EXPECT_LE(maxDifference(p, q), 1e-12 * maxAbs(exact));
    EXPECT_LE(std::abs(d.fluidMean(p)), 1e-14 * maxAbs(exact));
}

// Multigrid on a box full of fluid reaches the tolerance and the transform's answer.
TEST(MultigridPoisson, ReachesToleranceOnEveryFaceRule) {
    for (const Faces& f : {faces(P, P, P), faces(W, W, W), faces(O, W, P), faces(W, W, P)}) {
        const Problem pr({16, 16, 16}, f);
        const PressureDomain d = pr.domain();
        MultigridPoisson solver(d, {1e-10, 100});
        const Recovery r = recover(solver, d);
        EXPECT_LE(r.error, 1e-7);
        EXPECT_TRUE(r.report.converged);
        ASSERT_TRUE(r.report.relativeResidual);
        EXPECT_LE(*r.report.relativeResidual, 1e-10);
        // CG's updated residual drifts from the true one by round-off times the iterations.
        EXPECT_LE(r.residual, 1e-10 + 1e-13);
        EXPECT_GT(r.report.iterations, 0);
        EXPECT_LT(r.report.iterations, 40);
    }
}

// An obstacle: solid cells are not unknowns (p = 0 there), Neumann on their faces.
TEST(MultigridPoisson, SolvesAroundAnObstacle) {
    for (const Index3 n : {Index3{24, 20, 16}, Index3{32, 24, 1}}) {
        const Problem pr(n, faces(W, W, n[2] == 1 ? P : W));
        const CellKinds kinds = withBall(pr.grid, CellKind::solid);
        const PressureDomain d = pr.domain(kinds);
        ASSERT_TRUE(d.singular());
        ASSERT_LT(d.fluidCells(), pr.grid.cellCount());
        MultigridPoisson solver(d, {1e-10, 200});
        const Recovery r = recover(solver, d);
        EXPECT_LE(r.error, 1e-7);
        EXPECT_TRUE(r.report.converged);
        EXPECT_LE(r.residual, 1e-10 + 1e-13);
        ScalarField b(d.grid(), 1, 0, "b"), p(d.grid(), 1, 0, "p");
        b.fill(1.0);
        p.fill(7.0); // a first guess that is nonzero on the solid cells too
        solver.solve(b, p);
        loopSerial(p.interior(), [&](int i, int j, int k) {
            if (!d.fluid(i, j, k)) {
                EXPECT_EQ(p(i, j, k), 0.0);
            }
        });
    }
}

// Air cells (p = 0 at their centres) make L definite: the fluid mean of b matters.
TEST(MultigridPoisson, AirCellsGiveADefiniteProblem) {
    const Problem pr({20, 20, 20}, faces(W, W, W));
    const PressureDomain d = pr.domain(withBall(pr.grid, CellKind::air));
    EXPECT_FALSE(d.singular());
    MultigridPoisson solver(d, {1e-10, 200});
    EXPECT_LE(recover(solver, d).error, 1e-7);
}

// A warm start from the answer needs no iteration; too few iterations are reported as such.
TEST(MultigridPoisson, ReportsIterationsAndNonConvergence) {
    const Problem pr({16, 16, 16}, faces(W, W, W));
    const PressureDomain d = pr.domain(withBall(pr.grid, CellKind::solid));
    const ScalarField exact = manufactured(d, 5);
    ScalarField b(d.grid(), 1, 0, "b");
    d.apply(exact, b);
    MultigridPoisson few(d, {1e-12, 2});
    ScalarField p(d.grid(), 1, 0, "p");
    const PoissonReport stopped = few.solve(b, p);
    EXPECT_FALSE(stopped.converged);
    EXPECT_EQ(stopped.iterations, 2);
    EXPECT_GT(*stopped.relativeResidual, 1e-12);
    EXPECT_GT(d.relativeResidual(b, p), 1e-12);
    MultigridPoisson enough(d, {1e-9, 100});
    ScalarField q(d.grid(), 1, 0, "q");
    const PoissonReport cold = enough.solve(b, q);
    ASSERT_TRUE(cold.converged);
    const PoissonReport warm = enough.solve(b, q); // q is already the answer
    EXPECT_TRUE(warm.converged);
    EXPECT_LT(warm.iterations, cold.iterations);
}

TEST(PoissonSolver, ChoosesTheExactSolveWhereOneApplies) {
    const Problem periodic({8, 8, 8}, faces(P, P, P));
    const Problem box({8, 8, 8}, faces(W, W, W));
    EXPECT_EQ(automaticMethod(periodic.domain()), PoissonMethod::spectral);
    EXPECT_EQ(automaticMethod(box.domain()), PoissonMethod::cosine);
    EXPECT_EQ(automaticMethod(box.domain(withBall(box.grid, CellKind::solid))),
              PoissonMethod::multigrid);
    EXPECT_EQ(automaticMethod(periodic.domain(withBall(periodic.grid, CellKind::solid))),
              PoissonMethod::multigrid);
    EXPECT_TRUE(cannotApply(PoissonMethod::spectral, box.domain()));
    EXPECT_TRUE(cannotApply(PoissonMethod::cosine, periodic.domain()));
    EXPECT_TRUE(
        cannotApply(PoissonMethod::cosine, box.domain(withBall(box.grid, CellKind::solid))));
    EXPECT_FALSE(cannotApply(PoissonMethod::multigrid, periodic.domain()));
    EXPECT_THROW(makePoissonSolver(PoissonMethod::spectral, box.domain()), std::invalid_argument);
    EXPECT_EQ(makePoissonSolver(PoissonMethod::multigrid, box.domain())->method(),
              PoissonMethod::multigrid);
}
