// vortex3d: vortex-in-cell and covector (impulse) methods on a periodic box (METHODS.md §5).
// Each step of vic: Runge-Kutta stages that spread the particles' circulation with M4', solve
// for u and ∇u by FFT, move the particles and stretch their circulation; then remesh, with the
// vorticity projected solenoidal, dealiased and diffused. Each step of covector: the backward
// flow map, the pull-back u* = (∇Φ)ᵀ u(Φ), then the FFT projection with the viscous factor.
// With -parallel under mpirun each rank steps its z slab (and, for vic, its particles), see
// docs/SCALING.md.
#include <omp.h>

#include "VortexSolver.hpp"
#include "VortexSolverSettings.hpp"
#include "applications/Registry.hpp"
#include "applications/vortex3d/Vortex3dCase.hpp"
#include "case/Case.hpp"
#include "case/CommandLine.hpp"
#include "parallel/RankMain.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "run/Main.hpp"
#include "run/Solver.hpp"
#include "run/SolverRun.hpp"
#include "spectral/FftwMpi.hpp"

using namespace fieldkit;
using namespace fieldkit::vortex;
using namespace fieldkit::vortex3d;

namespace {

Application vortex3dApplication() {
    Application app = caseApplication(
        "vortex3d", "Vortex-in-cell and covector (impulse) fluid, velocity from vorticity by FFT, "
                    "on a periodic box.");
    app.dictionaries.push_back(vortex3dDictSchema());
    app.acceptsParallel = true;
    return app;
}

// The run on one process, or on this rank's z slab of a parallel run (comm from -parallel).
int runVortex3d(const CommandLine& commandLine, const parallel::Communicator& comm) {
    const Case vcase(commandLine, "vortex3d");
    const Settings settings = readSettings(vcase);
    const parallel::SlabDecomposition slabs(vcase.grid(), comm); // serially the whole grid

    Log log(parallel::rootOutput(comm));
    log.header("vortex3d", commandLine.invocation, vcase.dir().string(), comm.size(),
               omp_get_max_threads());
    SolverRun run(vcase, "vortex3d", log, comm);
    VortexSolver solver(vcase, settings, slabs, run, log);
    runTimeLoop(run, solver);
    return 0;
}

} // namespace

int main(int argc, char* argv[]) {
    return runMain("vortex3d", [&] {
        const CommandLine commandLine = parseCommandLine(argc, argv, vortex3dApplication());
        const parallel::MpiSession mpi(argc, argv, commandLine.parallel);
        const fftw::MpiSession fftwMpi(mpi.communicator());
        return parallel::runOnRanks("vortex3d", mpi,
                                    [&] { return runVortex3d(commandLine, mpi.communicator()); });
    });
}
