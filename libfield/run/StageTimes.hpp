#pragma once
// The wall time of each named stage of a solver's step (waLBerla's sweeps, OpenFOAM's
// solver phases), summed over the run, for the log's last lines: where the step's time goes.
#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace fieldkit {

class StageTimes {
public:
    // Runs work() and adds its wall time to stage `name` (stages listed in first-run order).
    template <class Work>
    void time(const char* name, Work&& work) {
        const auto start = std::chrono::steady_clock::now();
        work();
        add(name, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    void add(const char* name, double seconds);
    // "Stages: advect 12.0 %, ... of 3.2 s in the steps", or empty when no stage was timed.
    std::string summary() const;

private:
    std::vector<std::pair<std::string, double>> seconds_;
};

} // namespace fieldkit
