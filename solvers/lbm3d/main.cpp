// lbm3d: lattice Boltzmann flow (METHODS.md section 4) on D3Q19 or D3Q27 with BGK, TRT,
// regularized or no collision. Each step: stream and collide fused (moments with ρu = Σ c f + F/2,
// relaxation towards f^eq, Guo forcing), then the boundary links: periodic images, half-way
// bounce-back on walls and lids, velocity inlets, pressure outlets, and half-way or interpolated
// bounce-back on obstacles (with momentum exchange). With -parallel under mpirun each rank steps
// its z slab and exchanges the populations that stream across the slab faces with its
// neighbours (docs/SCALING.md): the populations are the serial run's bit for bit.
#include <chrono>
#include <iostream>
#include <omp.h>
#include <sstream>

#include "LbmFiles.hpp"
#include "LbmOutput.hpp"
#include "LbmSetup.hpp"
#include "case/CommandLine.hpp"
#include "case/SolverDictionaries.hpp"
#include "parallel/RankMain.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "run/Main.hpp"
#include "run/SolverRun.hpp"
#include "spectral/FftwMpi.hpp"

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
    app.acceptsParallel = true;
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

// The run on one process, or on this rank's z slab of a parallel run (comm from -parallel).
int runLbm3d(const CommandLine& commandLine, const parallel::Communicator& comm) {
    const Case lcase(commandLine, "lbm3d");
    const Setup setup = readSetup(lcase);
    const Grid& grid = lcase.grid();
    const parallel::SlabDecomposition slabs(grid, comm); // serially the whole grid
    const Grid& slab = slabs.localGrid();

    Log log(parallel::rootOutput(comm));
    log.header("lbm3d", commandLine.invocation, lcase.dir().string(), comm.size(),
               omp_get_max_threads());
    SolverRun run(lcase, "lbm3d", log, comm);

    const auto fields = fieldsFile(run.start());
    Field<std::uint8_t> solid;
    const bool obstacles = readSolid(fields, slab, solid, comm);
    std::optional<ScalarField> solidDistance;
    if (obstacles && setup.interpolatedObstacles)
        solidDistance = readSolidDistance(fields, slab, comm);
    const ScalarField* distance = solidDistance ? &*solidDistance : nullptr;
    auto lbm = lbm::LatticeBoltzmann::create(slabs, comm, setup.faces, obstacles ? &solid : nullptr,
                                             setup.lattice, distance);
    const Start start = readStart(fields, slab, setup, *lbm, comm);
    const MachCheck mach = checkMach(lcase, setup, start.fastestSpeed);

    run.startClock(start.time, start.step);
    run.clock() = TimeControl(setup.control, start.time, start.step);
    log.info("Starting from time " + run.start().name +
             (start.fromPopulations ? " (populations)" : " (equilibrium of U and rho)"));
    log.info(describe(setup, mach.mach));
    if (obstacles)
        log.info(distance ? "Obstacles: interpolated bounce-back (Bouzidi, linear) on solidDistance"
                          : "Obstacles: half-way bounce-back on the solid mask");
    std::ostringstream memory;
    memory << "Populations take " << double(lbm->populationBytes()) / (1 << 20) << " MiB";
    if (comm.isParallel())
        memory << " on rank 0; population halo " << lbm->haloBytesPerStep()
               << " bytes sent per step by rank 0";
    log.info(memory.str());
    if (setup.tauGiven) log.info("tau from lbm3dDict fixes deltaT; controlDict deltaT is not used");
    if (setup.streamingByDefault)
        log.info("Note: streaming = inPlace is now the default (it was twoLattice: the results "
                 "are the same bit for bit, in half the memory); lbm3dDict streaming = twoLattice "
                 "keeps two lattices");
    if (mach.warning) log.warning(*mach.warning);
    log.info("");

    Output output(lcase, setup, obstacles, slabs, comm);
    Diagnostics d;
    if (!run.restarted())
        d = output.sample(run.clock().time(), run.clock().step(), *lbm);
    else
        output.continueEnergyHistory();

    const auto loopStart = std::chrono::steady_clock::now();
    std::int64_t steps = 0;
    while (run.clock().running()) {
        lbm->step(); // stream, collide, boundaries, population halo
        ++steps;
        // Read the stop flag once (on every rank alike): a signal arriving later in the step is
        // served by the next.
        const bool stopping = run.stopRequested();
        const bool writeNow = run.clock().advance(setup.control.deltaT) || stopping;
        if (writeNow || run.clock().step() % setup.diagnosticsInterval == 0)
            d = output.sample(run.clock().time(), run.clock().step(), *lbm);
        if (writeNow) {
            output.flush();
            run.writeTime([&](const std::filesystem::path& dir, const io::FileMeta& meta) {
                writeTimeFiles(dir, meta, slab, setup, *lbm, obstacles ? &solid : nullptr, distance,
                               comm);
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
            << " MLUPS (writes and diagnostics included";
    if (comm.isParallel()) closing << "; all cells of " << comm.size() << " ranks";
    closing << ")";
    run.finish(closing.str());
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
