#include "run/SolverMain.hpp"

#include <omp.h>

#include "parallel/RankMain.hpp"
#include "run/Main.hpp"
#include "spectral/FftwMpi.hpp"

namespace fieldkit {

int solverMain(int argc, char* argv[], const Application& app, const SolverSetup& setup) {
    const char* name = app.name.c_str();
    return runMain(name, [&] {
        const CommandLine commandLine = parseCommandLine(argc, argv, app);
        const parallel::MpiSession mpi(argc, argv, commandLine.parallel);
        const fftw::MpiSession fftwMpi(mpi.communicator());
        return parallel::runOnRanks(name, mpi, [&] {
            const parallel::Communicator& comm = mpi.communicator();
            const Case c(commandLine, app.name);
            const SolverFactory makeSolver = setup(c, comm);
            const parallel::SlabDecomposition slabs(c.grid(), comm);

            Log log(parallel::rootOutput(comm));
            log.header(app.name, commandLine.invocation, c.dir().string(), comm.size(),
                       omp_get_max_threads());
            SolverRun run(c, app.name, log, comm);
            const std::unique_ptr<Solver> solver = makeSolver(slabs, run, log);
            FunctionSource source;
            source.fields = [&](std::string_view field) { return solver->field(field); };
            if (solver->hasObstacles())
                source.load = [&](const Vec3& centre) { return solver->obstacleLoad(centre); };
            source.reference = [&] { return solver->forceReference(); };
            FunctionObjects functions(c, c.functions(), slabs, comm, source, run.clock().time(),
                                      run.start().path);
            for (const auto& line : functions.describe()) log.info("Function object " + line);
            runTimeLoop(run, *solver, functions);
            return 0;
        });
    });
}

} // namespace fieldkit
