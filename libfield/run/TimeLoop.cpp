// runTimeLoop: the loop every solver's main calls (run/Solver.hpp).
#include <chrono>
#include <vector>

#include "run/Solver.hpp"

namespace fieldkit {

void runTimeLoop(SolverRun& run, Solver& solver) {
    TimeControl& clock = run.clock();
    const auto loopStart = std::chrono::steady_clock::now();
    std::int64_t steps = 0;
    run.beginLoop();
    while (clock.running()) {
        const double dt = clock.deltaT(solver.maxDeltaT());
        solver.step(dt);
        ++steps;
        // Read the stop flag once (on every rank alike): a signal arriving later in the step is
        // served by the next.
        const bool stopping = run.stopRequested();
        const bool writeNow = clock.advance(dt) || stopping;
        if (writeNow || clock.step() % solver.diagnosticsInterval() == 0) solver.sample();
        if (writeNow) {
            solver.flush();
            run.writeTime([&](const std::filesystem::path& dir, const io::FileMeta& meta) {
                solver.write(dir, meta);
            });
        }
        run.reportStep(solver.summary(dt), writeNow);
        if (stopping) break;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - loopStart).count();
    std::vector<std::string> closing{solver.closing(steps, seconds), solver.stages().summary()};
    run.finish(closing);
}

} // namespace fieldkit
