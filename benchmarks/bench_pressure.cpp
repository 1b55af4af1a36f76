// The pressure solves at 128³ (issue 17's targets), run by hand, alone on the machine:
//   build/bin/benchmarks/bench_pressure [n] [repeats]                      one rank
//   mpirun -np 2 build/bin/benchmarks/bench_pressure [n] [repeats]        two ranks
// (mpirun as root needs --allow-run-as-root --oversubscribe). Rows:
//   multigrid: a closed box (walls on every face) with a ball obstacle of diameter n/4 cells at
//     its centre, b uniform random (the mean removed: every frequency, the hardest right-hand
//     side), solved to ‖r‖/‖b‖ ≤ 1e-6 from p = 0: the first call (hypre's set-up was done in the
//     constructor, timed apart), then warm solves (the median of `repeats`), and the iterations;
//   cosine: the same box without the obstacle, the solve against its two transforms alone.
// OpenMP threads: whatever OMP_NUM_THREADS gives (hypre in Debian has no OpenMP; FFTW uses them).
#include <mpi.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <vector>

#include "core/Allocation.hpp"
#include "core/Loop.hpp"
#include "parallel/MpiSession.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "pressure/MultigridPoisson.hpp"
#include "pressure/TransformPoisson.hpp"
#include "spectral/FftwMpi.hpp"

using namespace fieldkit;
using namespace fieldkit::pressure;

namespace {

double now(const parallel::Communicator& comm) {
    comm.barrier();
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

ScalarField randomRightHandSide(const Grid& g, const PressureDomain& d) {
    ScalarField b(g, 1, 0, "b");
    loopSerial(b.interior(), [&](int i, int j, int k) { // seeded by the global cell: any ranks
        std::mt19937 rng(unsigned((k * g.cells(1) + j) * g.cells(0) + i));
        b(i, j, k) = d.fluid(i, j, k) ? std::uniform_real_distribution<double>(-1, 1)(rng) : 0.0;
    });
    d.removeFluidMean(b);
    return b;
}

} // namespace

int main(int argc, char** argv) {
    keepLargeBlocksForReuse();
    parallel::MpiSession mpi(argc, argv, true);
    const fftw::MpiSession fftwMpi(mpi.communicator());
    const auto& comm = mpi.communicator();
    const int n = argc > 1 ? std::atoi(argv[1]) : 128;
    const int repeats = argc > 2 ? std::atoi(argv[2]) : 5;
    std::array<FaceCondition, 6> walls;
    for (auto& f : walls) f.kind = BoundaryKind::wall;
    const Grid grid({n, n, n}, Vec3::Zero(), Vec3::Ones(), walls);
    const parallel::SlabDecomposition slabs(grid, comm);
    const Grid& g = slabs.localGrid();
    if (comm.isRoot())
        std::printf("# %d^3, %d rank(s), %d OpenMP thread(s) per rank\n", n, comm.size(),
                    omp_get_max_threads());

    CellKinds kinds(g, 1, 0, "kinds");
    loopSerial(kinds.interior(), [&](int i, int j, int k) {
        const bool ball = (g.cellCentre(i, j, k) - g.centre()).norm() < 0.125;
        kinds(i, j, k) = std::uint8_t(ball ? CellKind::solid : CellKind::fluid);
    });
    {
        const PressureDomain domain(slabs, comm, kinds);
        const ScalarField b = randomRightHandSide(g, domain);
        ScalarField p(g, 1, 0, "p");
        double t0 = now(comm);
        MultigridPoisson solver(domain, {1e-6, 200});
        const double setup = now(comm) - t0;
        t0 = now(comm);
        PoissonReport r = solver.solve(b, p);
        const double first = now(comm) - t0;
        std::vector<double> warm;
        for (int rep = 0; rep < repeats; ++rep) {
            p.fill(0.0);
            t0 = now(comm);
            r = solver.solve(b, p);
            warm.push_back(now(comm) - t0);
        }
        if (comm.isRoot())
            std::printf("multigrid  set-up %.3f s, first solve %.3f s, warm solve %.3f s "
                        "(median of %d), %d iterations, residual %.2e\n",
                        setup, first, median(warm), repeats, r.iterations, *r.relativeResidual);
    }
    {
        const PressureDomain domain(slabs, comm);
        const ScalarField b = randomRightHandSide(g, domain);
        ScalarField p(g, 1, 0, "p"), q(g, 1, 0, "q");
        TransformPoisson solver(domain);
        solver.solve(b, p);
        solver.roundTripUnnormalised(b, q);
        std::vector<double> solve, transforms;
        const double residual = domain.relativeResidual(b, p); // measured once, not timed
        for (int rep = 0; rep < repeats; ++rep) {              // interleaved
            double t0 = now(comm);
            solver.solve(b, p);
            solve.push_back(now(comm) - t0);
            t0 = now(comm);
            solver.roundTripUnnormalised(b, q);
            transforms.push_back(now(comm) - t0);
        }
        if (comm.isRoot())
            std::printf("cosine     solve %.4f s, its transforms %.4f s, ratio %.2f, residual "
                        "%.1e\n",
                        median(solve), median(transforms), median(solve) / median(transforms),
                        residual);
    }
    return 0;
}
