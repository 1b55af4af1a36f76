#include "pressure/MultigridPoisson.hpp"

#include <HYPRE_struct_ls.h>

#include <cmath>
#include <string>
#include <vector>

#include "core/Error.hpp"
#include "core/Loop.hpp"
#include "parallel/LibraryMpi.hpp"

namespace fieldkit::pressure {

namespace {
void checkHypre(HYPRE_Int code, const char* what) {
    if (code == 0) return;
    HYPRE_ClearAllErrors();
    throw RunError(std::string("Poisson: hypre's ") + what + " failed (error " +
                   std::to_string(code) + ")");
}

// PFMG halves one axis per level. Coarsening an axis down to one cell makes the coarsest
// operator of a singular problem (no Dirichlet face, no air) zero, and its relaxation divides
// by that zero: CG then stalls (measured: a 16³ closed box stalls at ‖r‖/‖b‖ ≈ 5e-5 with 13
// levels, converges with 10). So every axis keeps at least two cells: 1 + Σ (⌊log₂ n_a⌋ − 1).
int multigridLevels(const Grid& g) {
    int levels = 1;
    for (int a = 0; a < 3; ++a)
        if (g.cells(a) > 1) levels += int(std::floor(std::log2(double(g.cells(a))))) - 1;
    return levels;
}

void initHypreOnce() {
    static const HYPRE_Int code = HYPRE_Init();
    checkHypre(code, "HYPRE_Init");
}
} // namespace

struct MultigridPoisson::Hypre {
    HYPRE_StructGrid grid = nullptr;
    HYPRE_StructStencil stencil = nullptr;
    HYPRE_StructMatrix matrix = nullptr;
    HYPRE_StructVector rhs = nullptr, solution = nullptr;
    HYPRE_StructSolver pcg = nullptr, pfmg = nullptr;
    HYPRE_Int lower[3]{}, upper[3]{};
    std::vector<double> values; // one value per cell of the slab, x fastest

    ~Hypre() {
        if (pfmg) HYPRE_StructPFMGDestroy(pfmg);
        if (pcg) HYPRE_StructPCGDestroy(pcg);
        if (solution) HYPRE_StructVectorDestroy(solution);
        if (rhs) HYPRE_StructVectorDestroy(rhs);
        if (matrix) HYPRE_StructMatrixDestroy(matrix);
        if (stencil) HYPRE_StructStencilDestroy(stencil);
        if (grid) HYPRE_StructGridDestroy(grid);
    }
};

MultigridPoisson::MultigridPoisson(const PressureDomain& domain, const SolverControls& controls)
    : domain_(domain), controls_(controls), hypre_(std::make_unique<Hypre>()) {
    if (!(controls.tolerance > 0) || controls.maxIterations < 1)
        throw std::invalid_argument("MultigridPoisson: tolerance > 0 and maxIterations >= 1");
    const MPI_Comm comm = parallel::libraryCommunicator(domain.communicator());
    initHypreOnce();
    Hypre& h = *hypre_;
    const Grid& g = domain.grid();
    const Box slab = g.local();
    for (int a = 0; a < 3; ++a) h.lower[a] = slab.lo[a], h.upper[a] = slab.hi[a];

    checkHypre(HYPRE_StructGridCreate(comm, 3, &h.grid), "StructGridCreate");
    checkHypre(HYPRE_StructGridSetExtents(h.grid, h.lower, h.upper), "StructGridSetExtents");
    HYPRE_Int period[3]{};
    for (int a = 0; a < 3; ++a)
        period[a] =
            domain.face(Face(2 * a)) == FaceRule::periodic && g.cells(a) > 1 ? g.cells(a) : 0;
    checkHypre(HYPRE_StructGridSetPeriodic(h.grid, period), "StructGridSetPeriodic");
    checkHypre(HYPRE_StructGridAssemble(h.grid), "StructGridAssemble");

    // Symmetric storage: the cell and its lower neighbours (−x, −y, −z); hypre mirrors them, so
    // a matrix-vector product reads 4 coefficients per cell instead of 7.
    HYPRE_Int offsets[4][3] = {{0, 0, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
    checkHypre(HYPRE_StructStencilCreate(3, 4, &h.stencil), "StructStencilCreate");
    for (int e = 0; e < 4; ++e)
        checkHypre(HYPRE_StructStencilSetElement(h.stencil, e, offsets[e]), "StencilSetElement");

    checkHypre(HYPRE_StructMatrixCreate(comm, h.grid, h.stencil, &h.matrix), "StructMatrixCreate");
    checkHypre(HYPRE_StructMatrixSetSymmetric(h.matrix, 1), "StructMatrixSetSymmetric");
    checkHypre(HYPRE_StructMatrixInitialize(h.matrix), "StructMatrixInitialize");
    const std::int64_t cells = slab.count();
    std::vector<double> coefficients(std::size_t(cells) * 4);
    std::int64_t m = 0;
    loopSerial(slab, [&](int i, int j, int k) {
        double* c = &coefficients[std::size_t(m++) * 4];
        if (!domain.fluid(i, j, k)) { // an identity row: p = 0
            c[0] = 1;
            c[1] = c[2] = c[3] = 0;
            return;
        }
        const CellStencil s = domain.stencil(i, j, k); // of L; the matrix is −L
        c[0] = -s.diagonal;
        for (int a = 0; a < 3; ++a) c[a + 1] = -s.neighbour[std::size_t(2 * a)];
    });
    HYPRE_Int entries[4] = {0, 1, 2, 3};
    checkHypre(
        HYPRE_StructMatrixSetBoxValues(h.matrix, h.lower, h.upper, 4, entries, coefficients.data()),
        "StructMatrixSetBoxValues");
    checkHypre(HYPRE_StructMatrixAssemble(h.matrix), "StructMatrixAssemble");

    for (HYPRE_StructVector* v : {&h.rhs, &h.solution}) {
        checkHypre(HYPRE_StructVectorCreate(comm, h.grid, v), "StructVectorCreate");
        checkHypre(HYPRE_StructVectorInitialize(*v), "StructVectorInitialize");
        checkHypre(HYPRE_StructVectorAssemble(*v), "StructVectorAssemble");
    }
    h.values.assign(std::size_t(cells), 0.0);

    checkHypre(HYPRE_StructPCGCreate(comm, &h.pcg), "StructPCGCreate");
    HYPRE_StructPCGSetTol(h.pcg, controls.tolerance);
    HYPRE_StructPCGSetMaxIter(h.pcg, controls.maxIterations);
    HYPRE_StructPCGSetTwoNorm(h.pcg, 1); // ‖r‖₂/‖b‖₂, PressureDomain's measure
    HYPRE_StructPCGSetRelChange(h.pcg, 0);
    HYPRE_StructPCGSetLogging(h.pcg, 1);
    checkHypre(HYPRE_StructPFMGCreate(comm, &h.pfmg), "StructPFMGCreate");
    HYPRE_StructPFMGSetMaxIter(h.pfmg, 1); // one V-cycle per CG iteration
    HYPRE_StructPFMGSetTol(h.pfmg, 0.0);
    HYPRE_StructPFMGSetZeroGuess(h.pfmg);
    // Weighted Jacobi, one sweep before and after, skipping relaxation on alternate levels of
    // an isotropic problem (PFMG's defaults, spelled out): symmetric, as CG needs, and measured
    // fastest at 128³ with a ball (bench_pressure on 2 ranks: 10 iterations, against 12 with
    // symmetric red-black Gauss-Seidel, 14 with non-Galerkin coarse operators, 8 but 50 % more
    // time with two sweeps; docs/PERFORMANCE.md).
    HYPRE_StructPFMGSetRelaxType(h.pfmg, 1);
    HYPRE_StructPFMGSetSkipRelax(h.pfmg, 1);
    HYPRE_StructPFMGSetNumPreRelax(h.pfmg, 1);
    HYPRE_StructPFMGSetNumPostRelax(h.pfmg, 1);
    HYPRE_StructPFMGSetMaxLevels(h.pfmg, multigridLevels(g));
    HYPRE_StructPFMGSetRAPType(h.pfmg, 0); // Galerkin coarse operators: robust around obstacles //
                                           // Galerkin coarse operators: robust around obstacles
    HYPRE_StructPCGSetPrecond(h.pcg, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, h.pfmg);
    checkHypre(HYPRE_StructPCGSetup(h.pcg, h.matrix, h.rhs, h.solution), "StructPCGSetup");
}

MultigridPoisson::~MultigridPoisson() = default;

PoissonReport MultigridPoisson::solve(const ScalarField& b, ScalarField& p) {
    Hypre& h = *hypre_;
    const Box slab = domain_.grid().local();
    const double mean = domain_.singular() ? domain_.fluidMean(b) : 0.0;
    const auto bv = b.view();
    auto pv = p.view();
    const auto kinds = domain_.kinds().view();
    const auto fluid = [&](int i, int j, int k) { return kinds(i, j, k) == 0; };
    double* values = h.values.data();
    const int nx = slab.size(0), ny = slab.size(1);
    const auto at = [&](int i, int j, int k) {
        return std::size_t((std::int64_t(k - slab.lo[2]) * ny + (j - slab.lo[1])) * nx +
                           (i - slab.lo[0]));
    };
    parallelFor(slab, [&](int i, int j, int k) { // −L p = −b
        values[at(i, j, k)] = fluid(i, j, k) ? mean - bv(i, j, k) : 0.0;
    });
    checkHypre(HYPRE_StructVectorSetBoxValues(h.rhs, h.lower, h.upper, values),
               "StructVectorSetBoxValues");
    parallelFor(slab, [&](int i, int j, int k) {
        values[at(i, j, k)] = fluid(i, j, k) ? pv(i, j, k) : 0.0;
    });
    checkHypre(HYPRE_StructVectorSetBoxValues(h.solution, h.lower, h.upper, values),
               "StructVectorSetBoxValues");

    const HYPRE_Int code = HYPRE_StructPCGSolve(h.pcg, h.matrix, h.rhs, h.solution);
    PoissonReport report;
    report.converged = !(code & HYPRE_ERROR_CONV);
    if (code & ~HYPRE_Int(HYPRE_ERROR_CONV)) checkHypre(code, "StructPCGSolve");
    if (code) HYPRE_ClearAllErrors();
    HYPRE_Int iterations = 0;
    HYPRE_StructPCGGetNumIterations(h.pcg, &iterations);
    report.iterations = int(iterations);

    checkHypre(HYPRE_StructVectorGetBoxValues(h.solution, h.lower, h.upper, values),
               "StructVectorGetBoxValues");
    parallelFor(slab, [&](int i, int j, int k) {
        pv(i, j, k) = fluid(i, j, k) ? values[at(i, j, k)] : 0.0;
    });
    if (domain_.singular()) domain_.removeFluidMean(p);
    double residual = 0;
    HYPRE_StructPCGGetFinalRelativeResidualNorm(h.pcg, &residual);
    report.relativeResidual = residual;
    return report;
}

} // namespace fieldkit::pressure
