// pic3d: hybrid particle-grid fluid on a periodic box (METHODS.md sections 1-3).
// Each step: advect the particles, particles to grid, body force and viscosity, pressure
// projection by FFT, grid to particles (PIC, FLIP, their blend or APIC).
// With -parallel under mpirun each rank steps its z slab and the particles in it, which migrate
// between the ranks after each advection (docs/SCALING.md).
#include "PicSettings.hpp"
#include "PicSolver.hpp"
#include "applications/Registry.hpp"
#include "case/Case.hpp"
#include "case/CommandLine.hpp"
#include "run/SolverMain.hpp"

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

// The solver's own settings from the case (bad input stops here, before the log), then the
// solver on this rank's slabs.
SolverFactory pic3dSetup(const Case& c, const parallel::Communicator& comm) {
    if (comm.isParallel()) requirePeriodicForParallel(c);
    const Settings settings = readSettings(c);
    return [&c, settings](const parallel::SlabDecomposition& slabs, SolverRun& run, Log& log) {
        return std::make_unique<PicSolver>(c, settings, slabs, run, log);
    };
}

} // namespace

int main(int argc, char* argv[]) { return solverMain(argc, argv, pic3dApplication(), pic3dSetup); }
