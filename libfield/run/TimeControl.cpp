#include "run/TimeControl.hpp"

#include <algorithm>
#include <cmath>

namespace fieldkit {

TimeControl::TimeControl(const ControlSettings& control, double time, std::int64_t step)
    : control_(control), time_(time), step_(step), lastWritten_(writeIndex(time)) {}

long TimeControl::writeIndex(double t) const {
    return std::lround((t - control_.startTime) / control_.writeInterval);
}

bool TimeControl::running() const {
    // Stop within a small fraction of a step of the end, so round-off cannot add a step.
    return time_ < control_.endTime - 1e-9 * control_.deltaT;
}

double TimeControl::deltaT(std::optional<double> stableDeltaT) const {
    const double remaining = control_.endTime - time_;
    if (!adaptive()) return control_.deltaT;
    double dt = control_.deltaT;
    if (stableDeltaT) dt = std::min(dt, *stableDeltaT);
    const double nextWrite = control_.startTime + double(lastWritten_ + 1) * control_.writeInterval;
    const double toWrite = nextWrite - time_;
    // Land on write times exactly; stretch by up to 1e-6 rather than take a sliver of a step.
    if (toWrite > 0 && dt >= toWrite * (1 - 1e-6)) dt = toWrite;
    if (dt >= remaining * (1 - 1e-6)) dt = remaining;
    return dt;
}

bool TimeControl::advance(double dt) {
    time_ += dt;
    ++step_;
    if (!running()) return true;
    const long k = writeIndex(time_);
    if (k <= lastWritten_) return false;
    const double writeTime = control_.startTime + double(k) * control_.writeInterval;
    // The nearest step to the write time: within half a step (ties go to the earlier step).
    if (adaptive() ? std::abs(time_ - writeTime) <= 1e-9 * control_.writeInterval
                   : time_ - writeTime > -0.5 * dt - 1e-12 * dt) {
        lastWritten_ = k;
        return true;
    }
    return false;
}

} // namespace fieldkit
