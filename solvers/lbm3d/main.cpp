// lbm3d: lattice Boltzmann flow (METHODS.md section 4) on D3Q19 or D3Q27 with BGK, TRT,
// regularized or no collision. Each step: stream and collide fused (moments with ρu = Σ c f + F/2,
// relaxation towards f^eq, Guo forcing), then the boundary links: periodic images, half-way
// bounce-back on walls and lids, velocity inlets, pressure outlets, and half-way or interpolated
// bounce-back on obstacles (with momentum exchange). With -parallel under mpirun each rank steps
// its z slab and exchanges the populations that stream across the slab faces with its
// neighbours (docs/SCALING.md): the populations are the serial run's bit for bit.
#include "LbmSetup.hpp"
#include "LbmSolver.hpp"
#include "applications/Registry.hpp"
#include "applications/lbm3d/Lbm3dCase.hpp"
#include "case/CommandLine.hpp"
#include "initial/SetFieldsDict.hpp"
#include "run/SolverMain.hpp"

using namespace fieldkit;
using namespace fieldkit::lbm3d;

namespace {

Application lbm3dApplication() {
    Application app = caseApplication(
        "lbm3d", "Lattice Boltzmann flow (D3Q19/D3Q27; BGK, TRT, regularized, collisionless) "
                 "with walls, lids, inlets, outlets, obstacles and body forces.");
    app.dictionaries.push_back(lbm3dDictSchema());
    // Its solid regions give forceCoefficients' default area, centre and length.
    app.dictionaries.push_back(setFieldsDictSchema());
    app.acceptsParallel = true;
    return app;
}

// The solver's own settings from the case (bad input stops here, before the log), then the
// solver on this rank's slabs.
SolverFactory lbm3dSetup(const Case& c, const parallel::Communicator&) {
    const Setup setup = readSetup(c);
    return [&c, setup](const parallel::SlabDecomposition& slabs, SolverRun& run, Log& log) {
        return std::make_unique<LbmSolver>(c, setup, slabs, run, log);
    };
}

} // namespace

int main(int argc, char* argv[]) { return solverMain(argc, argv, lbm3dApplication(), lbm3dSetup); }
