#pragma once
// The run's clock: the current time and step, the step size (fixed, or adaptive from maxCo
// and clipped so that write times and endTime are hit exactly), and when to write.
//
// With a fixed deltaT the run ends at the step nearest endTime (it steps while
// t < endTime − ½ deltaT, OpenFOAM's rule), and a write happens at the step nearest each write
// time startTime + k writeInterval. The time is accumulated step by step, and a restart
// continues from the stored time and step, so a restarted run takes bit-identical steps; its
// next write is the first write time after the stored time.
#include <cstdint>
#include <optional>

#include "case/Case.hpp"

namespace fieldkit {

class TimeControl {
public:
    TimeControl(const ControlSettings& control, double time, std::int64_t step);

    double time() const { return time_; }
    std::int64_t step() const { return step_; }
    double endTime() const { return control_.endTime; }
    bool adaptive() const { return control_.maxCo.has_value(); }
    // True while the end time has not been reached.
    bool running() const;

    // The next step's size. stableDeltaT: the largest step the Courant limit (maxCo) allows,
    // ignored for a fixed step.
    double deltaT(std::optional<double> stableDeltaT = std::nullopt) const;
    // Advances the clock by dt; returns true when the new time is a write time (or the end).
    bool advance(double dt);

private:
    long writtenIndex(double t) const; // index k of the last write time a run at t has written
    double writeTime(long k) const {
        return control_.startTime + double(k) * control_.writeInterval;
    }

    ControlSettings control_;
    double time_;
    std::int64_t step_;
    long lastWritten_;
};

} // namespace fieldkit
