// The pressure solves on slabs (-parallel, 1-3 ranks) against the same solve on the whole grid of
// one rank (Communicator::serial(), MPI_COMM_SELF for hypre).
//
// Tolerances: the transforms compute one exact expression with different FFT factorisations;
// their round-off, ε log₂N relative, is amplified by L's condition number κ ≈ (2n/π)² ≤ 100 on
// these grids, so |p_slab − p_serial| ≤ 1e-12 max|p| (κ ε log₂N ≈ 3e-13). Multigrid to
// relative residual τ is within κ τ of the exact answer on both sides, so the two agree within
// 2 κ τ = 2e-8 max|p| for τ = 1e-10.
#include <gtest/gtest.h>

#include <cmath>

#include "MpiTest.hpp"
#include "core/Field.hpp"
#include "core/Loop.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "pressure/FaceProjection.hpp"
#include "pressure/MultigridPoisson.hpp"
#include "pressure/TransformPoisson.hpp"

using namespace fieldkit;
using namespace fieldkit::pressure;
using fieldkit::test::world;

namespace {

std::array<FaceCondition, 6> faces(BoundaryKind x, BoundaryKind y, BoundaryKind z) {
    std::array<FaceCondition, 6> f;
    const BoundaryKind kinds[3] = {x, y, z};
    for (int a = 0; a < 3; ++a) f[2 * a].kind = f[2 * a + 1].kind = kinds[a];
    return f;
}

double rough(int i, int j, int k) {
    const double x = std::sin(12.9898 * i + 78.233 * j + 37.719 * k) * 43758.5453;
    return x - std::floor(x) - 0.5 + 0.3 * std::cos(0.7 * i + 1.3 * k);
}

CellKinds kindsOn(const Grid& g, bool obstacle) {
    CellKinds kinds(g, 1, 0, "kinds");
    loopSerial(kinds.interior(), [&](int i, int j, int k) {
        const bool ball = obstacle && (g.cellCentre(i, j, k) - g.centre()).norm() < 0.3;
        kinds(i, j, k) = std::uint8_t(ball ? CellKind::solid : CellKind::fluid);
    });
    return kinds;
}

// p from b = rough on the slabs of `comm` (serial: the whole grid).
ScalarField solveOn(const Grid& global, const parallel::Communicator& comm, bool obstacle,
                    bool multigrid, PoissonReport* report) {
    const parallel::SlabDecomposition slabs(global, comm);
    const Grid& g = slabs.localGrid();
    const PressureDomain domain(slabs, comm, kindsOn(g, obstacle));
    ScalarField b(g, 1, 0, "b"), p(g, 1, 0, "p");
    loopSerial(b.interior(), [&](int i, int j, int k) {
        b(i, j, k) = domain.fluid(i, j, k) ? rough(i, j, k) : 0.0;
    });
    std::unique_ptr<PoissonSolver> solver;
    if (multigrid)
        solver = std::make_unique<MultigridPoisson>(domain, SolverControls{1e-10, 200});
    else
        solver = std::make_unique<TransformPoisson>(domain);
    *report = solver->solve(b, p);
    return p;
}

void expectSlabsEqualSerial(const std::array<FaceCondition, 6>& f, bool obstacle, bool multigrid,
                            double relativeBound) {
    const Grid global({16, 12, 12}, Vec3::Zero(), Vec3(1.0, 0.9, 0.8), f);
    PoissonReport slabReport, serialReport;
    const ScalarField slab = solveOn(global, world(), obstacle, multigrid, &slabReport);
    const ScalarField serial =
        solveOn(global, parallel::Communicator::serial(), obstacle, multigrid, &serialReport);
    double worst = 0, peak = 0;
    loopSerial(slab.interior(), [&](int i, int j, int k) {
        worst = std::max(worst, std::abs(slab(i, j, k) - serial(i, j, k)));
    });
    loopSerial(serial.interior(),
               [&](int i, int j, int k) { peak = std::max(peak, std::abs(serial(i, j, k))); });
    worst = world().max(worst);
    EXPECT_LE(worst, relativeBound * peak) << "on " << world().size() << " rank(s)";
    EXPECT_TRUE(slabReport.converged);
    if (multigrid) {
        EXPECT_LE(*slabReport.relativeResidual, 1e-10);
        EXPECT_LE(slabReport.iterations, serialReport.iterations + 2);
    }
}

const auto P = BoundaryKind::periodic;
const auto W = BoundaryKind::wall;
const auto O = BoundaryKind::outlet;

} // namespace

TEST(DistributedPressure, TransformsEqualTheSerialSolveToRoundOff) {
    expectSlabsEqualSerial(faces(P, P, P), false, false, 1e-12);
    expectSlabsEqualSerial(faces(W, W, W), false, false, 1e-12);
    expectSlabsEqualSerial(faces(W, O, P), false, false, 1e-12);
    expectSlabsEqualSerial(faces(P, W, O), false, false, 1e-12);
}

TEST(DistributedPressure, MultigridAgreesWithTheSerialSolveWithinItsTolerance) {
    expectSlabsEqualSerial(faces(W, W, W), true, true, 2e-8);
    expectSlabsEqualSerial(faces(P, W, P), true, true, 2e-8);
    expectSlabsEqualSerial(faces(W, W, O), false, true, 2e-8);
}

namespace {

// The staggered projection (pressure/FaceProjection.hpp) of a rough face field on the slabs of
// `comm`; the projected u and the largest |D u| after it.
VectorField projectOn(const Grid& global, const parallel::Communicator& comm, bool obstacle,
                      bool multigrid, double* divergence) {
    const parallel::SlabDecomposition slabs(global, comm);
    const Grid& g = slabs.localGrid();
    const PressureDomain domain(slabs, comm, kindsOn(g, obstacle));
    std::unique_ptr<PoissonSolver> solver;
    if (multigrid)
        solver = std::make_unique<MultigridPoisson>(domain, SolverControls{1e-10, 200});
    else
        solver = std::make_unique<TransformPoisson>(domain);
    VectorField u(g, 3, 0, "U");
    ScalarField p(g, 1, 0, "p");
    loopSerial(u.interior(), [&](int i, int j, int k) {
        for (int c = 0; c < 3; ++c) u(i, j, k, c) = rough(i + 5 * c, j, k);
    });
    const FaceProjection projection(domain, *solver);
    projection.project(u, p, 1.0, 0.1);
    *divergence = projection.maxDivergence(u);
    return u;
}

void expectProjectionsEqual(const std::array<FaceCondition, 6>& f, bool obstacle, bool multigrid,
                            double bound) {
    const Grid global({16, 12, 12}, Vec3::Zero(), Vec3(1.0, 0.9, 0.8), f);
    double slabDiv = 0, serialDiv = 0;
    const VectorField slab = projectOn(global, world(), obstacle, multigrid, &slabDiv);
    const VectorField serial =
        projectOn(global, parallel::Communicator::serial(), obstacle, multigrid, &serialDiv);
    double worst = 0, peak = 0;
    loopSerial(slab.interior(), [&](int i, int j, int k) {
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(slab(i, j, k, c) - serial(i, j, k, c)));
    });
    for (std::int64_t n = 0; n < serial.size(); ++n)
        peak = std::max(peak, std::abs(serial.data()[n]));
    EXPECT_LE(world().max(worst), bound * peak) << "on " << world().size() << " rank(s)";
    if (!multigrid) {
        EXPECT_LE(slabDiv, 1e-11 * peak / global.spacing(0));
    }
}

} // namespace

// The face velocities differ from serial as p does (a gradient of p's round-off, κ ε relative:
// 1e-12 with the transforms, 2 κ τ with multigrid).
TEST(DistributedFaceProjection, EqualsTheSerialProjection) {
    expectProjectionsEqual(faces(P, P, P), false, false, 1e-12);
    expectProjectionsEqual(faces(W, W, W), false, false, 1e-12);
    expectProjectionsEqual(faces(P, W, W), true, true, 2e-8);
}
