// pic3d: hybrid particle-grid fluid on a periodic box (METHODS.md sections 1-3).
// Each step: advect the particles, particles to grid, body force and viscosity, pressure
// projection by FFT, grid to particles (PIC, FLIP, their blend or APIC).
// With -parallel under mpirun each rank steps its z slab and the particles in it, which migrate
// between the ranks after each advection (docs/SCALING.md).
#include <iostream>
#include <memory>
#include <omp.h>
#include <sstream>

#include "PicFiles.hpp"
#include "PicSettings.hpp"
#include "PicSteps.hpp"
#include "case/Case.hpp"
#include "case/CommandLine.hpp"
#include "diagnostics/EnergyRate.hpp"
#include "output/DiagnosticsCsv.hpp"
#include "parallel/RankMain.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "particles/Kernels.hpp"
#include "run/Main.hpp"
#include "run/SolverRun.hpp"
#include "spectral/FftwMpi.hpp"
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
    app.acceptsParallel = true;
    return app;
}

// METHODS §6 from the particles (the ranks' partial sums combined under -parallel).
Diagnostics diagnosticsOf(const State& s, const Case& c, const Settings& settings,
                          Spectral* spectral, const parallel::SlabDecomposition& slabs,
                          const parallel::Communicator& comm) {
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
    return computeDiagnostics(in, slabs, comm);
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
    const Grid& grid = pcase.grid();
    const PhysicalProperties& physics = pcase.physics();
    const parallel::SlabDecomposition slabs(grid, comm); // serially the whole grid

    Log log(parallel::rootOutput(comm));
    log.header("pic3d", commandLine.invocation, pcase.dir().string(), comm.size(),
               omp_get_max_threads());
    SolverRun run(pcase, "pic3d", log, comm);

    const FftPlanner planner = pcase.fftwMeasure() ? FftPlanner::measure : FftPlanner::estimate;
    std::unique_ptr<Spectral> spectral;
    if (grid.fullyPeriodic())
        spectral = std::make_unique<Spectral>(slabs, comm, planner, pcase.fftwWisdomFile());
    else if (physics.nu > 0)
        throw InputError(
            (pcase.dir() / "constant/physicalProperties").string() +
            ": key 'nu': expected 0 on a box with walls (viscosity is the spectral factor)");

    State s(slabs.localGrid(), comm.isParallel() ? transferGhostPlanes : 0);
    const Start start = readStartTime(pcase, settings, run.start(), s, slabs, comm);
    run.startClock(start.time, start.step);
    const std::int64_t particles = comm.sum(std::int64_t(s.particles.size()));
    log.info("Starting from time " + run.start().name + " with " + std::to_string(particles) +
             " particles" + (start.seeded ? " seeded from U" : "") + "; transfer " +
             std::string(toString(settings.transfer)) + ", kernel " +
             std::string(toString(settings.kernel)));
    if (physics.g.squaredNorm() > 0 && settings.projection != Projection::none)
        log.info("Note: on the periodic box the body force g only accelerates the mean flow "
                 "(METHODS 3)");
    if (!pcase.control().maxCo) {
        const double co = courantNumber(s, grid, pcase.control().deltaT, comm);
        if (co > 1)
            throw pcase.controlDict().error("deltaT", "a step with Courant number <= 1; it gives " +
                                                          std::to_string(co) +
                                                          " on the fastest particle");
        log.info("Fixed deltaT: writes happen at the step nearest each write time");
    }
    log.info("");

    const auto csvPath = pcase.postProcessing() / "diagnostics.csv";
    std::unique_ptr<DiagnosticsCsv> diagnostics; // rank 0's
    if (comm.isRoot())
        diagnostics = std::make_unique<DiagnosticsCsv>(
            csvPath, grid, false, std::vector<std::string>{"dissipationFromEnergy"});
    EnergyRate energyRate; // −dE/dt from the rows so far (METHODS §6)
    if (run.restarted()) energyRate.restoreFromCsv(csvPath, comm);
    auto writeRow = [&](const Diagnostics& row) {
        const double rate = energyRate.add(run.clock().time(), row.kineticEnergy);
        if (diagnostics) diagnostics->write(run.clock().time(), row, {rate});
    };
    Diagnostics d = diagnosticsOf(s, pcase, settings, spectral.get(), slabs, comm);
    const double initialEnergy = d.kineticEnergy;
    if (!run.restarted()) writeRow(d);

    while (run.clock().running()) {
        const double dt = run.clock().deltaT(courantDeltaT(s, grid, pcase.control().maxCo, comm));
        const double courant = courantNumber(s, grid, dt, comm);
        // On slabs the ghost planes serve a Courant number up to 1 (advectionGhostPlanes).
        if (comm.isParallel() && courant > 1)
            throw pcase.controlDict().error(
                pcase.control().maxCo ? "maxCo" : "deltaT",
                "a step with Courant number <= 1 with -parallel (the ghost planes of a slab "
                "serve particles moving up to one cell per step); it gives " +
                    std::to_string(courant));
        advectParticles(s, settings, dt, slabs, comm);           // 1
        transferToGrid(s, settings, slabs, comm);                // 2
        applyForces(s, physics, spectral.get(), dt);                   // 3
        projectVelocity(s, settings, spectral.get(), physics.rho, dt); // 4
        transferToParticles(s, settings, slabs, comm);           // 5

        // Read the stop flag once (on every rank alike): a signal arriving later in the step is
        // served by the next.
        const bool stopping = run.stopRequested();
        const bool writeNow = run.clock().advance(dt) || stopping;
        const bool sample = writeNow || run.clock().step() % settings.diagnosticsInterval == 0;
        if (sample) {
            d = diagnosticsOf(s, pcase, settings, spectral.get(), slabs, comm);
            checkHealthy(d, initialEnergy, run, courant);
            writeRow(d);
        }
        if (writeNow) {
            if (diagnostics) diagnostics->flush();
            run.writeTime([&](const std::filesystem::path& dir, const io::FileMeta& meta) {
                writeTimeFiles(dir, meta, pcase, s, comm);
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
