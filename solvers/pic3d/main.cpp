// pic3d: hybrid particle-grid fluid on the staggered grid of a periodic box or a closed one
// (METHODS.md sections 1-3a). Each step: advect the particles, particles to the faces, body
// force and viscosity, pressure projection (FFT, cosine transforms or multigrid), faces to
// particles (PIC, FLIP, their blend or APIC).
// With -parallel under mpirun each rank steps its z slab and the particles in it, which migrate
// between the ranks after each advection (docs/SCALING.md).
#include "PicSettings.hpp"
#include "PicSolver.hpp"
#include "applications/Registry.hpp"
#include "case/Case.hpp"
#include "case/CommandLine.hpp"
#include "initial/SetFieldsDict.hpp"
#include "run/SolverMain.hpp"

using namespace fieldkit;
using namespace fieldkit::pic3d;

namespace {

Application pic3dApplication() {
    Application app = caseApplication(
        "pic3d",
        "PIC, FLIP, PIC/FLIP blend and APIC fluid on the staggered grid, projected by FFT on a "
        "periodic box and by cosine transforms or multigrid in a box with walls.");
    app.dictionaries.push_back(pic3dDictSchema());
    // Its solid regions give forceCoefficients' default area, centre and length.
    app.dictionaries.push_back(setFieldsDictSchema());
    app.acceptsParallel = true;
    return app;
}

// The solver's own settings from the case (bad input stops here, before the log), then the
// solver on this rank's slabs.
SolverFactory pic3dSetup(const Case& c, const parallel::Communicator&) {
    const Settings settings = readSettings(c);
    return [&c, settings](const parallel::SlabDecomposition& slabs, SolverRun& run, Log& log) {
        return std::make_unique<PicSolver>(c, settings, slabs, run, log);
    };
}

} // namespace

int main(int argc, char* argv[]) { return solverMain(argc, argv, pic3dApplication(), pic3dSetup); }
