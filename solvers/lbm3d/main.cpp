// lbm3d: lattice Boltzmann flow (METHODS.md section 4) on D3Q19 or D3Q27 with BGK, TRT,
// regularized or no collision. Each step: stream and collide fused (moments with ρu = Σ c f + F/2,
// relaxation towards f^eq, Guo forcing), then the boundary links: periodic images, half-way
// bounce-back on walls, lids and obstacles (with momentum exchange), velocity inlets and
// pressure outlets.
#include <chrono>
#include <iostream>
#include <omp.h>
#include <sstream>

#include "LbmFiles.hpp"
#include "LbmOutput.hpp"
#include "LbmSetup.hpp"
#include "case/CommandLine.hpp"
#include "case/SolverDictionaries.hpp"
#include "run/Main.hpp"
#include "run/Signals.hpp"
#include "run/SolverRun.hpp"

using namespace fieldkit;
using namespace fieldkit::lbm3d;

namespace {

Application lbm3dApplication() {
    Application app;
    app.name = "lbm3d";
    app.synopsis = "Lattice Boltzmann flow (D3Q19/D3Q27; BGK, TRT, regularized, collisionless) "
                   "with walls, lids, inlets, outlets, obstacles and body forces.";
    app.dictionaries = {controlDictSchema(), meshDictSchema(), physicalPropertiesSchema(),
                        lbm3dDictSchema()};
    return app;
}

std::string describe(const Setup& s, double mach) {
    std::ostringstream o;
    o << lbm::latticeInfo(s.lattice.lattice).name << ", collision "
      << lbm::toString(s.lattice.collision) << ", "
      << (s.lattice.precision == lbm::Precision::float32 ? "float" : "double") << " populations, "
      << (s.lattice.streaming == lbm::Streaming::inPlace ? "in-place (AA) streaming"
                                                         : "two lattices")
      << "; tau = " << s.units.tau() << ", lattice viscosity " << s.units.nuLattice()
      << ", lattice Mach number " << mach << ", deltaT " << s.units.dt();
    return o.str();
}

} // namespace

int main(int argc, char* argv[]) {
    return runMain("lbm3d", [&] {
        const CommandLine commandLine = parseCommandLine(argc, argv, lbm3dApplication());
        const Case lcase(commandLine, "lbm3d");
        const Setup setup = readSetup(lcase);
        const Grid& grid = lcase.grid();

        Log log(std::cout);
        log.header("lbm3d", commandLine.invocation, lcase.dir().string(), 1, omp_get_max_threads());
        SolverRun run(lcase, "lbm3d", log);

        const auto fields = fieldsFile(run.start());
        Field<std::uint8_t> solid;
        const bool obstacles = readSolid(fields, grid, solid);
        auto lbm = lbm::LatticeBoltzmann::create(grid, setup.faces, obstacles ? &solid : nullptr,
                                                 setup.lattice);
        const Start start = readStart(fields, grid, setup, *lbm);
        const MachCheck mach = checkMach(lcase, setup, start.fastestSpeed);

        run.startClock(start.time, start.step);
        run.clock() = TimeControl(setup.control, start.time, start.step);
        log.info("Starting from time " + run.start().name +
                 (start.fromPopulations ? " (populations)" : " (equilibrium of U and rho)"));
        log.info(describe(setup, mach.mach));
        std::ostringstream memory;
        memory << "Populations take " << double(lbm->populationBytes()) / (1 << 20) << " MiB";
        log.info(memory.str());
        if (setup.tauGiven)
            log.info("tau from lbm3dDict fixes deltaT; controlDict deltaT is not used");
        if (mach.warning) log.warning(*mach.warning);
        log.info("");

        Output output(lcase, setup, obstacles);
        Diagnostics d;
        if (!run.restarted()) d = output.sample(run.clock().time(), run.clock().step(), *lbm);

        const auto loopStart = std::chrono::steady_clock::now();
        std::int64_t steps = 0;
        while (run.clock().running()) {
            lbm->step(); // stream, collide, boundaries
            ++steps;
            // Read the stop flag once: a signal arriving later in the step is served by the next.
            const bool stopping = stopRequested();
            const bool writeNow = run.clock().advance(setup.control.deltaT) || stopping;
            if (writeNow || run.clock().step() % setup.diagnosticsInterval == 0)
                d = output.sample(run.clock().time(), run.clock().step(), *lbm);
            if (writeNow) {
                output.flush();
                run.writeTime([&](const std::filesystem::path& dir, const io::FileMeta& meta) {
                    writeTimeFiles(dir, meta, grid, setup, *lbm, obstacles ? &solid : nullptr);
                });
            }
            std::ostringstream summary;
            summary << "mass = " << d.mass << "  kineticEnergy = " << d.kineticEnergy
                    << "  maxDivergence = " << d.maxDivergence;
            run.reportStep(summary.str(), writeNow);
            if (stopping) break;
        }
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - loopStart).count();
        std::ostringstream closing;
        closing << "Throughput: " << steps << " steps of " << grid.cellCount() << " cells in "
                << seconds << " s = "
                << (seconds > 0 ? double(steps) * double(grid.cellCount()) / seconds / 1e6 : 0.0)
                << " MLUPS (writes and diagnostics included)";
        run.finish(closing.str());
        return 0;
    });
}
