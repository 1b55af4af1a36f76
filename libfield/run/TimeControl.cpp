#include "run/TimeControl.hpp"

#include <algorithm>
#include <cmath>

namespace fieldkit {

TimeControl::TimeControl(const ControlSettings& control, double time, std::int64_t step)
    : control_(control), time_(time), step_(step), lastWritten_(writtenIndex(time)) {}

long TimeControl::writtenIndex(double t) const {
    // advance() writes time k at the first step within half a step of it (fixed deltaT) or on
    // it (maxCo), so a run at t has written every k with writeTime(k) < t + reach. A time
    // written on a signal late in an interval has not written the next one.
    const double reach = adaptive() ? 1e-9 * control_.writeInterval
                                    : 0.5 * control_.deltaT + 1e-12 * control_.deltaT;
    long k = long(std::floor((t + reach - control_.startTime) / control_.writeInterval));
    while (writeTime(k + 1) < t + reach) ++k;
    while (writeTime(k) >= t + reach && writeTime(k) > control_.startTime) --k;
    return k;
}

bool TimeControl::running() const {
    // A fixed step ends at the step nearest endTime, so accumulated round-off (60 / (1/1920)
    // is 115200 steps that sum to a little less than 60) never adds a step. With maxCo the last
    // step lands on endTime; the margin only absorbs a start from a rounded time.
    if (!adaptive()) return time_ < control_.endTime - 0.5 * control_.deltaT;
    return time_ < control_.endTime - 1e-9 * control_.deltaT;
}

double TimeControl::deltaT(std::optional<double> stableDeltaT) const {
    const double remaining = control_.endTime - time_;
    if (!adaptive()) return control_.deltaT;
    double dt = control_.deltaT;
    if (stableDeltaT) dt = std::min(dt, *stableDeltaT);
    const double toWrite = writeTime(lastWritten_ + 1) - time_;
    // Land on write times exactly; stretch by up to 1e-6 rather than take a sliver of a step.
    if (toWrite > 0 && dt >= toWrite * (1 - 1e-6)) dt = toWrite;
    if (dt >= remaining * (1 - 1e-6)) dt = remaining;
    return dt;
}

bool TimeControl::advance(double dt) {
    const double before = time_;
    time_ += dt;
    // A step that deltaT() shortened to land on endTime or a write time lands on it exactly:
    // t + (T − t) can miss T by an ulp when t < T/2.
    if (adaptive()) {
        if (dt == control_.endTime - before)
            time_ = control_.endTime;
        else if (dt == writeTime(lastWritten_ + 1) - before)
            time_ = writeTime(lastWritten_ + 1);
    }
    ++step_;
    if (!running()) return true;
    const long k = writtenIndex(time_);
    if (k <= lastWritten_) return false;
    lastWritten_ = k;
    return true;
}

} // namespace fieldkit
