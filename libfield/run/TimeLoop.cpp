// runTimeLoop: the loop every solver's main calls (run/Solver.hpp).
#include <chrono>
#include <vector>

#include "run/Solver.hpp"

namespace fieldkit {

void runTimeLoop(SolverRun& run, Solver& solver, FunctionObjects& functions) {
    TimeControl& clock = run.clock();
    const auto loopStart = std::chrono::steady_clock::now();
    std::int64_t steps = 0;
    const auto state = [&] {
        return FunctionState{clock.time(), clock.step(),
                             [&](std::string_view name) { return solver.field(name); },
                             [&](const Vec3& centre) { return solver.obstacleLoad(centre); }};
    };
    // A fresh start's first rows (a restart has them from the run it continues).
    if (!run.restarted()) functions.sample(state(), true);
    run.beginLoop();
    while (clock.running()) {
        const double dt = clock.deltaT(solver.maxDeltaT());
        solver.step(dt);
        ++steps;
        // Read the stop flag once (on every rank alike): a signal arriving later in the step is
        // served by the next.
        const bool stopping = run.stopRequested();
        const bool writeNow = clock.advance(dt) || stopping;
        const bool sampled = writeNow || clock.step() % solver.diagnosticsInterval() == 0;
        if (sampled) solver.sample();
        if (functions.sampleDue(clock.step(), clock.time())) {
            if (!sampled && functions.fieldsDue(clock.step(), clock.time())) solver.updateFields();
            functions.sample(state());
        }
        if (writeNow) {
            solver.flush();
            functions.flush();
            run.writeTime([&](const std::filesystem::path& dir, const io::FileMeta& meta) {
                solver.write(dir, meta);
                functions.write(dir, run.writingName(), state());
            });
        }
        run.reportStep(solver.summary(dt), writeNow);
        if (stopping) break;
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - loopStart).count();
    std::vector<std::string> closing{solver.closing(steps, seconds), solver.stages().summary()};
    for (const auto& line : functions.closing()) closing.push_back(line);
    run.finish(closing);
}

} // namespace fieldkit
