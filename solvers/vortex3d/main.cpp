// vortex3d: vortex-in-cell and covector (impulse) methods on a periodic box (METHODS.md §5).
// Each step of vic: Runge-Kutta stages that spread the particles' circulation with M4', solve
// for u and ∇u by FFT, move the particles and stretch their circulation; then remesh, with the
// vorticity projected solenoidal, dealiased and diffused. Each step of covector: the backward
// flow map, the pull-back u* = (∇Φ)ᵀ u(Φ), then the FFT projection with the viscous factor.
// With -parallel under mpirun each rank steps its z slab (and, for vic, its particles), see
// docs/SCALING.md.
#include "VortexSolver.hpp"
#include "VortexSolverSettings.hpp"
#include "applications/Registry.hpp"
#include "applications/vortex3d/Vortex3dCase.hpp"
#include "case/Case.hpp"
#include "case/CommandLine.hpp"
#include "run/SolverMain.hpp"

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

// The solver's own settings from the case (bad input stops here, before the log), then the
// solver on this rank's slabs.
SolverFactory vortex3dSetup(const Case& c, const parallel::Communicator&) {
    const Settings settings = readSettings(c);
    return [&c, settings](const parallel::SlabDecomposition& slabs, SolverRun& run, Log& log) {
        return std::make_unique<VortexSolver>(c, settings, slabs, run, log);
    };
}

} // namespace

int main(int argc, char* argv[]) {
    return solverMain(argc, argv, vortex3dApplication(), vortex3dSetup);
}
