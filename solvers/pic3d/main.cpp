// pic3d: hybrid particle-grid fluid on a periodic box (METHODS.md sections 1-3).
// Each step: advect the particles, particles to grid, body force and viscosity, pressure
// projection by FFT, grid to particles (PIC, FLIP, their blend or APIC).
// With -parallel under mpirun each rank steps its z slab and the particles in it, which migrate
// between the ranks after each advection (docs/SCALING.md).
#include <omp.h>

#include "PicSettings.hpp"
#include "PicSolver.hpp"
#include "applications/Registry.hpp"
#include "case/Case.hpp"
#include "case/CommandLine.hpp"
#include "parallel/RankMain.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "run/Main.hpp"
#include "run/Solver.hpp"
#include "run/SolverRun.hpp"
#include "spectral/FftwMpi.hpp"

using namespace fieldkit;
using namespace fieldkit::pic3d;

namespace {

Application pic3dApplication() {
    Application app = caseApplication(
        "pic3d",
        "PIC, FLIP, PIC/FLIP blend and APIC fluid with FFT pressure projection on a periodic box.");
    app.dictionaries.push_back(pic3dDictSchema());
    app.acceptsParallel = true;
    return app;
}

// -parallel needs the distributed FFT, so every face periodic; with walls pic3d runs only with
// projection = none (PicSettings.cpp), serially.
void requirePeriodicForParallel(const Case& c) {
    if (!c.grid().fullyPeriodic())
        throw InputError((c.dir() / "system/meshDict").string() +
                         ": expected every face periodic with -parallel (pic3d's parallel run "
                         "projects by the distributed FFT; a box with walls runs serially with "
                         "projection = none)");
}

// The run on one process, or on this rank's z slab of a parallel run (comm from -parallel).
int runPic3d(const CommandLine& commandLine, const parallel::Communicator& comm) {
    const Case pcase(commandLine, "pic3d");
    if (comm.isParallel()) requirePeriodicForParallel(pcase);
    const Settings settings = readSettings(pcase);
    const parallel::SlabDecomposition slabs(pcase.grid(), comm); // serially the whole grid

    Log log(parallel::rootOutput(comm));
    log.header("pic3d", commandLine.invocation, pcase.dir().string(), comm.size(),
               omp_get_max_threads());
    SolverRun run(pcase, "pic3d", log, comm);
    PicSolver solver(pcase, settings, slabs, run, log);
    runTimeLoop(run, solver);
    return 0;
}

} // namespace

int main(int argc, char* argv[]) {
    return runMain("pic3d", [&] {
        const CommandLine commandLine = parseCommandLine(argc, argv, pic3dApplication());
        const parallel::MpiSession mpi(argc, argv, commandLine.parallel);
        const fftw::MpiSession fftwMpi(mpi.communicator());
        return parallel::runOnRanks("pic3d", mpi,
                                    [&] { return runPic3d(commandLine, mpi.communicator()); });
    });
}
