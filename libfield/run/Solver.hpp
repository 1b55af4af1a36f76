#pragma once
// The one time loop of every solver, in the manner of OpenFOAM's foamRun over solver.H: a
// solver says what its step is (Solver), runTimeLoop owns the clock's use and the order of
// everything around the step (step size, step, stop flag, advance, sample, write, log line).
// A -parallel run calls every member on every rank (the members are collective there).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "core/Field.hpp"
#include "core/Vec3.hpp"
#include "functions/FunctionObjects.hpp"
#include "io/FileMeta.hpp"
#include "run/SolverRun.hpp"
#include "run/StageTimes.hpp"

namespace fieldkit {

class Solver {
public:
    virtual ~Solver() = default;

    // The largest step the solver's stability limit allows now (maxCo), if it has one; the
    // clock takes it for an adaptive step and ignores it for a fixed one.
    virtual std::optional<double> maxDeltaT() = 0;
    // One step of size dt from the clock's time (the clock advances after it). Its stages time
    // themselves through stages().
    virtual void step(double dt) = 0;
    // The diagnostics of the time just reached: computed, checked (a blow-up is a RunError
    // before anything is written) and added to postProcessing.
    virtual void sample() = 0;
    // Makes what sample() wrote durable, before a time directory is written.
    virtual void flush() = 0;
    // The solver's files of the time directory dir.
    virtual void write(const std::filesystem::path& dir, const io::FileMeta& meta) = 0;
    // The log line of a step of size dt (printed at writes).
    virtual std::string summary(double dt) const = 0;
    // Steps between diagnostics rows (a row is also taken at every write).
    virtual int diagnosticsInterval() const = 0;
    // A line for the end of the log from the loop's steps and wall seconds (lbm3d's MLUPS).
    virtual std::string closing(std::int64_t steps, double seconds) const {
        (void)steps;
        (void)seconds;
        return {};
    }

    // What function objects read (functions/): a field of the current state by its fields.h5
    // name (null when the solver has none of that name), the load on the obstacles of the last
    // step about a point (collective; nothing without obstacles), and the reference values
    // forceCoefficients takes by default.
    virtual const Field<double>* field(std::string_view name) const {
        (void)name;
        return nullptr;
    }
    virtual std::optional<ObstacleLoad> obstacleLoad(const Vec3& centre) {
        (void)centre;
        return std::nullopt;
    }
    virtual bool hasObstacles() const { return false; }
    virtual ForceReference forceReference() const { return {}; }
    // Brings what field() returns to the time just reached, at a step without a sample (lbm3d
    // derives U, rho and p from its populations when it samples).
    virtual void updateFields() {}

    StageTimes& stages() { return stages_; }
    const StageTimes& stages() const { return stages_; }

private:
    StageTimes stages_;
};

// Steps the solver from the clock's start to its end (or a signal), with the case's function
// objects (sampled after the steps they are due at, written into each time directory), then ends
// the log with the solver's closing line and the stages' shares of the step time. The clock must
// have been started (SolverRun::startClock).
void runTimeLoop(SolverRun& run, Solver& solver, FunctionObjects& functions);

} // namespace fieldkit
