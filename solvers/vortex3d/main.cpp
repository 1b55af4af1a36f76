// vortex3d: vortex-in-cell and covector (impulse) methods on a periodic box (METHODS.md §5).
// Each step of vic: Runge-Kutta stages that spread the particles' circulation with M4', solve
// for u and ∇u by FFT, move the particles and stretch their circulation; then remesh, with the
// vorticity projected solenoidal, dealiased and diffused. Each step of covector: the backward
// flow map, the pull-back u* = (∇Φ)ᵀ u(Φ), then the FFT projection with the viscous factor.
// With -parallel under mpirun each rank steps its z slab (and, for vic, its particles), see
// docs/SCALING.md.
#include <cmath>
#include <iostream>
#include <omp.h>
#include <sstream>

#include "VortexFiles.hpp"
#include "VortexSolverSettings.hpp"
#include "case/Case.hpp"
#include "case/CommandLine.hpp"
#include "case/SolverDictionaries.hpp"
#include "output/DiagnosticsCsv.hpp"
#include "parallel/RankMain.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "run/Main.hpp"
#include "run/SolverRun.hpp"
#include "spectral/Spectral.hpp"
#include "spectral/FftwMpi.hpp"
#include "vortex/VortexTransfer.hpp"

using namespace fieldkit;
using namespace fieldkit::vortex;
using namespace fieldkit::vortex3d;

namespace {

Application vortex3dApplication() {
    Application app;
    app.name = "vortex3d";
    app.synopsis = "Vortex-in-cell and covector (impulse) fluid, velocity from vorticity by FFT, "
                   "on a periodic box.";
    app.dictionaries = {controlDictSchema(), meshDictSchema(), physicalPropertiesSchema(),
                        vortex3dDictSchema()};
    app.acceptsParallel = true;
    return app;
}

const std::vector<std::string> extraColumns{"dissipationFromEnergy", "centroid_x", "centroid_y",
                                            "centroid_z"};

// METHODS §6 of the solver's U and omega (collective).
Diagnostics diagnosticsOf(SolverState& s, const Case& c, const parallel::SlabDecomposition& slabs,
                          const parallel::Communicator& comm) {
    DiagnosticsInput in;
    in.grid = &c.grid();
    in.U = &s.U();
    in.omega = &s.omega();
    in.rho0 = c.physics().rho;
    in.nu = c.physics().nu;
    return computeDiagnostics(in, slabs, comm);
}

// One diagnostics row: METHODS §6, −dE/dt and the centroid. The CSV is rank 0's (null on the
// other ranks).
void sampleDiagnostics(SolverState& s, const Case& c, const parallel::SlabDecomposition& slabs,
                       const parallel::Communicator& comm, double time, DiagnosticsCsv* csv,
                       Diagnostics& d) {
    d = diagnosticsOf(s, c, slabs, comm);
    const double rate = s.energyRate.add(time, d.kineticEnergy);
    const Vec3 centre = s.centroid.update(s.omega(), comm);
    if (csv) csv->write(time, d, {rate, centre[0], centre[1], centre[2]});
}

// The largest step allowed by maxCo (velocity CFL) and by Δt ‖∇u‖∞ ≤ lagrangianCfl.
std::optional<double> stableDeltaT(const StepLimits& limits, std::optional<double> maxCo,
                                   double lagrangianCfl) {
    std::optional<double> dt;
    auto lower = [&](double v) { dt = dt ? std::min(*dt, v) : v; };
    if (maxCo && limits.maxSpeedOverDx > 0) lower(*maxCo / limits.maxSpeedOverDx);
    if (limits.maxGradient > 0) lower(lagrangianCfl / limits.maxGradient);
    return dt;
}

// Stops a run that has blown up before anything bad is written. Without forcing, kinetic energy
// cannot grow (dE/dt = -2 nu enstrophy, METHODS 6): remeshing, interpolation and dealiasing change
// it by discretisation error only, far below the factor 2 that marks an unstable step.
void checkHealthy(const Diagnostics& d, double initialEnergy, std::int64_t step, double time) {
    const std::string where =
        "step " + std::to_string(step) + " (time " + std::to_string(time) + ")";
    const std::string hint = "; the time step is likely too large: reduce deltaT, maxCo or "
                             "lagrangianCfl; the last written time is kept";
    if (!std::isfinite(d.kineticEnergy) || !std::isfinite(d.enstrophy))
        throw RunError(where + ": non-finite velocity" + hint);
    if (initialEnergy > 0 && d.kineticEnergy > 2 * initialEnergy)
        throw RunError(where + ": kinetic energy " + std::to_string(d.kineticEnergy) +
                       " grew to more than twice its initial " + std::to_string(initialEnergy) +
                       hint);
}

// The run on one process, or on this rank's z slab of a parallel run (comm from -parallel).
int runVortex3d(const CommandLine& commandLine, const parallel::Communicator& comm) {
    const Case vcase(commandLine, "vortex3d");
    const Settings settings = readSettings(vcase);
    const Grid& grid = vcase.grid();
    const parallel::SlabDecomposition slabs(grid, comm); // serially the whole grid
    const double nu = settings.diffusion == Diffusion::none ? 0.0 : vcase.physics().nu;
    const double rho = vcase.physics().rho;

    Log log(parallel::rootOutput(comm));
    log.header("vortex3d", commandLine.invocation, vcase.dir().string(), comm.size(),
               omp_get_max_threads());
    SolverRun run(vcase, "vortex3d", log, comm);
    Spectral spectral(slabs, comm,
                      vcase.fftwMeasure() ? FftPlanner::measure : FftPlanner::estimate,
                      vcase.fftwWisdomFile());

    SolverState s;
    const Start start = readStartTime(vcase, settings, run.start(), spectral, s);
    run.startClock(start.time, start.step);
    const bool vic = settings.method == Method::vic;
    log.info("Starting from time " + run.start().name + " with " + std::string(start.from) +
             "; method " + (vic ? "vic" : "covector") + ", " +
             (settings.dealias ? "2/3-rule dealiasing" : "no dealiasing"));
    if (vcase.physics().nu > 0 && settings.diffusion == Diffusion::none)
        log.warning("diffusion = none: the run is inviscid although nu > 0");
    const StepLimits initial = stepLimits(s.U(), s.gradU(), comm);
    if (!vcase.control().maxCo) {
        const double dt = vcase.control().deltaT;
        if (dt * initial.maxSpeedOverDx > 1)
            throw vcase.controlDict().error("deltaT",
                                            "a step with Courant number <= 1; it gives " +
                                                std::to_string(dt * initial.maxSpeedOverDx));
        if (dt * initial.maxGradient > settings.lagrangianCfl)
            throw vcase.controlDict().error(
                "deltaT",
                "deltaT max|grad u| <= lagrangianCfl = " + std::to_string(settings.lagrangianCfl) +
                    "; it gives " + std::to_string(dt * initial.maxGradient));
    }
    log.info("");

    std::unique_ptr<DiagnosticsCsv> diagnostics; // rank 0's
    if (comm.isRoot())
        diagnostics = std::make_unique<DiagnosticsCsv>(vcase.postProcessing() / "diagnostics.csv",
                                                       grid, true, extraColumns);
    Diagnostics d;
    if (!run.restarted())
        sampleDiagnostics(s, vcase, slabs, comm, run.clock().time(), diagnostics.get(), d);
    const double initialEnergy = diagnosticsOf(s, vcase, slabs, comm).kineticEnergy;

    while (run.clock().running()) {
        const StepLimits limits = stepLimits(s.U(), s.gradU(), comm);
        const double dt =
            run.clock().deltaT(stableDeltaT(limits, vcase.control().maxCo, settings.lagrangianCfl));
        if (comm.isParallel() && dt * limits.maxSpeedOverDx > 1)
            throw vcase.controlDict().error(
                vcase.control().maxCo ? "maxCo" : "deltaT",
                std::string("a step with Courant number <= 1 with -parallel (the ") +
                    (vic ? "particle stencils read " : "back-trace reads ") +
                    std::to_string(vic ? vicGhostPlanes()
                                       : slabGhostPlanes(settings.interpolation)) +
                    " ghost planes across a slab face); it gives " +
                    std::to_string(dt * limits.maxSpeedOverDx));
        const std::int64_t step = run.clock().step() + 1;
        if (vic)
            vicStep(*s.vic, spectral, settings, nu, rho, dt, step % settings.remeshInterval == 0);
        else
            covectorStep(*s.covector, spectral, settings, nu, dt);

        // Read the stop flag once (on every rank alike): a signal arriving later in the step is
        // served by the next.
        const bool stopping = run.stopRequested();
        const bool writeNow = run.clock().advance(dt) || stopping;
        if (writeNow || step % settings.diagnosticsInterval == 0) {
            sampleDiagnostics(s, vcase, slabs, comm, run.clock().time(), diagnostics.get(), d);
            checkHealthy(d, initialEnergy, step, run.clock().time());
        }
        if (writeNow) {
            if (diagnostics) diagnostics->flush();
            run.writeTime([&](const std::filesystem::path& dir, const io::FileMeta& meta) {
                writeTimeFiles(dir, meta, vcase, settings, s, comm);
            });
        }
        std::ostringstream summary;
        summary << "deltaT = " << dt << "  Courant = " << dt * limits.maxSpeedOverDx
                << "  deltaT |grad u| = " << dt * limits.maxGradient
                << "  kineticEnergy = " << d.kineticEnergy << "  enstrophy = " << d.enstrophy;
        run.reportStep(summary.str(), writeNow);
        if (stopping) break;
    }
    run.finish();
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
