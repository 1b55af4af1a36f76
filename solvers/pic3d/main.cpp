// pic3d: hybrid particle-grid fluid on a periodic box (METHODS.md sections 1-3).
// Each step: advect the particles, particles to grid, body force and viscosity, pressure
// projection by FFT, grid to particles (PIC, FLIP, their blend or APIC).
#include <iostream>
#include <memory>
#include <omp.h>
#include <sstream>

#include "PicFiles.hpp"
#include "PicSettings.hpp"
#include "PicSteps.hpp"
#include "case/Case.hpp"
#include "case/CommandLine.hpp"
#include "diagnostics/DiagnosticsCsv.hpp"
#include "particles/Kernels.hpp"
#include "run/Main.hpp"
#include "run/Signals.hpp"
#include "run/SolverRun.hpp"
#include "spectral/Spectral.hpp"

using namespace fieldkit;
using namespace fieldkit::pic3d;

namespace {

Application pic3dApplication() {
    Application app;
    app.name = "pic3d";
    app.synopsis =
        "PIC, FLIP, PIC/FLIP blend and APIC fluid with FFT pressure projection on a periodic box.";
    app.dictionaries = {controlDictSchema(), meshDictSchema(), physicalPropertiesSchema(),
                        pic3dDictSchema()};
    return app;
}

Diagnostics diagnosticsOf(const State& s, const Case& c, const Settings& settings,
                          Spectral* spectral) {
    DiagnosticsInput in;
    in.grid = &c.grid();
    in.U = &s.gridVelocity;
    in.rho0 = c.physics().rho;
    in.nu = c.physics().nu;
    in.particles = &s.particles;
    in.spectral = spectral;
    const KernelType kernel = settings.kernel;
    const Grid& g = c.grid();
    if (settings.transfer == TransferScheme::apic)
        in.inertia = [kernel, &g](const Vec3& x) { return kernelInertia(kernel, g, x); };
    return computeDiagnostics(in);
}

// Stops a run that has blown up before anything bad is written.
void checkHealthy(const Diagnostics& d, double initialEnergy, const SolverRun& run,
                  double courant) {
    const auto step = std::to_string(run.clock().step());
    if (!std::isfinite(d.kineticEnergy) || !std::isfinite(d.momentum.squaredNorm()))
        throw RunError("step " + step + ": non-finite velocity (Courant number " +
                       std::to_string(courant) +
                       "); the time step is likely too large: reduce deltaT or maxCo");
    if (initialEnergy > 0 && d.kineticEnergy > 100 * initialEnergy)
        throw RunError("step " + step +
                       ": kinetic energy grew more than 100-fold (Courant number " +
                       std::to_string(courant) +
                       "); the time step is likely too large: reduce deltaT or maxCo");
}

} // namespace

int main(int argc, char* argv[]) {
    return runMain("pic3d", [&] {
        const CommandLine commandLine = parseCommandLine(argc, argv, pic3dApplication());
        const Case pcase(commandLine, "pic3d");
        const Settings settings = readSettings(pcase);
        const Grid& grid = pcase.grid();
        const PhysicalProperties& physics = pcase.physics();

        Log log(std::cout);
        log.header("pic3d", commandLine.invocation, pcase.dir().string(), 1, omp_get_max_threads());
        SolverRun run(pcase, "pic3d", log);

        std::unique_ptr<Spectral> spectral;
        if (grid.fullyPeriodic())
            spectral = std::make_unique<Spectral>(
                grid, pcase.fftwMeasure() ? FftPlanner::measure : FftPlanner::estimate,
                pcase.fftwWisdomFile());
        else if (physics.nu > 0)
            throw InputError(
                (pcase.dir() / "constant/physicalProperties").string() +
                ": key 'nu': expected 0 on a box with walls (viscosity is the spectral factor)");

        State s(grid);
        const Start start = readStartTime(pcase, settings, run.start(), s);
        run.startClock(start.time, start.step);
        log.info("Starting from time " + run.start().name + " with " +
                 std::to_string(s.particles.size()) + " particles" +
                 (start.seeded ? " seeded from U" : "") + "; transfer " +
                 std::string(toString(settings.transfer)) + ", kernel " +
                 std::string(toString(settings.kernel)));
        if (physics.g.squaredNorm() > 0 && settings.projection != Projection::none)
            log.info("Note: on the periodic box the body force g only accelerates the mean flow "
                     "(METHODS 3)");
        if (!pcase.control().maxCo) {
            const double co = courantNumber(s, grid, pcase.control().deltaT);
            if (co > 1)
                throw pcase.controlDict().error(
                    "deltaT", "a step with Courant number <= 1; it gives " + std::to_string(co) +
                                  " on the fastest particle");
            log.info("Fixed deltaT: writes happen at the step nearest each write time");
        }
        log.info("");

        DiagnosticsCsv diagnostics(pcase.postProcessing() / "diagnostics.csv", grid, false);
        Diagnostics d = diagnosticsOf(s, pcase, settings, spectral.get());
        const double initialEnergy = d.kineticEnergy;
        if (!run.restarted()) diagnostics.write(run.clock().time(), d);

        while (run.clock().running()) {
            const double dt = run.clock().deltaT(courantDeltaT(s, grid, pcase.control().maxCo));
            const double courant = courantNumber(s, grid, dt);
            advectParticles(s, settings, dt);                              // 1
            transferToGrid(s, settings);                                   // 2
            applyForces(s, physics, spectral.get(), dt);                   // 3
            projectVelocity(s, settings, spectral.get(), physics.rho, dt); // 4
            transferToParticles(s, settings);                              // 5

            // Read the stop flag once: a signal arriving later in the step is served by the next.
            const bool stopping = stopRequested();
            const bool writeNow = run.clock().advance(dt) || stopping;
            const bool sample = writeNow || run.clock().step() % settings.diagnosticsInterval == 0;
            if (sample) {
                d = diagnosticsOf(s, pcase, settings, spectral.get());
                checkHealthy(d, initialEnergy, run, courant);
                diagnostics.write(run.clock().time(), d);
            }
            if (writeNow) {
                diagnostics.flush();
                run.writeTime([&](const std::filesystem::path& dir, const io::FileMeta& meta) {
                    writeTimeFiles(dir, meta, pcase, settings, s);
                });
            }
            std::ostringstream summary;
            summary << "deltaT = " << dt << "  Courant max = " << courant
                    << "  kineticEnergy = " << d.kineticEnergy
                    << "  maxDivergence = " << d.maxDivergence;
            run.reportStep(summary.str(), writeNow);
            if (stopping) break;
        }
        run.finish();
        return 0;
    });
}
