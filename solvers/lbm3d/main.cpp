// lbm3d: lattice Boltzmann flow (METHODS.md section 4) on D3Q19 or D3Q27 with BGK, TRT,
// regularized or no collision. Each step: stream and collide fused (moments with ρu = Σ c f + F/2,
// relaxation towards f^eq, Guo forcing), then the boundary links: periodic images, half-way
// bounce-back on walls and lids, velocity inlets, pressure outlets, and half-way or interpolated
// bounce-back on obstacles (with momentum exchange). With -parallel under mpirun each rank steps
// its z slab and exchanges the populations that stream across the slab faces with its
// neighbours (docs/SCALING.md): the populations are the serial run's bit for bit.
#include <omp.h>

#include "LbmSetup.hpp"
#include "LbmSolver.hpp"
#include "applications/Registry.hpp"
#include "applications/lbm3d/Lbm3dCase.hpp"
#include "case/CommandLine.hpp"
#include "parallel/RankMain.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "run/Main.hpp"
#include "run/Solver.hpp"
#include "run/SolverRun.hpp"
#include "spectral/FftwMpi.hpp"

using namespace fieldkit;
using namespace fieldkit::lbm3d;

namespace {

Application lbm3dApplication() {
    Application app = caseApplication(
        "lbm3d", "Lattice Boltzmann flow (D3Q19/D3Q27; BGK, TRT, regularized, collisionless) "
                 "with walls, lids, inlets, outlets, obstacles and body forces.");
    app.dictionaries.push_back(lbm3dDictSchema());
    app.acceptsParallel = true;
    return app;
}

// The run on one process, or on this rank's z slab of a parallel run (comm from -parallel).
int runLbm3d(const CommandLine& commandLine, const parallel::Communicator& comm) {
    const Case lcase(commandLine, "lbm3d");
    const Setup setup = readSetup(lcase);
    const parallel::SlabDecomposition slabs(lcase.grid(), comm); // serially the whole grid

    Log log(parallel::rootOutput(comm));
    log.header("lbm3d", commandLine.invocation, lcase.dir().string(), comm.size(),
               omp_get_max_threads());
    SolverRun run(lcase, "lbm3d", log, comm);
    LbmSolver solver(lcase, setup, slabs, run, log);
    runTimeLoop(run, solver);
    return 0;
}

} // namespace

int main(int argc, char* argv[]) {
    return runMain("lbm3d", [&] {
        const CommandLine commandLine = parseCommandLine(argc, argv, lbm3dApplication());
        const parallel::MpiSession mpi(argc, argv, commandLine.parallel);
        const fftw::MpiSession fftwMpi(mpi.communicator());
        return parallel::runOnRanks("lbm3d", mpi,
                                    [&] { return runLbm3d(commandLine, mpi.communicator()); });
    });
}
