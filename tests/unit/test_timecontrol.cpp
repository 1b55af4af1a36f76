// The run's clock: fixed steps write at the step nearest each write time, adaptive steps land
// on write times exactly, the end time is reached without a sliver step, and a clock restarted
// from a written time takes the same steps as the uninterrupted one.
#include <gtest/gtest.h>

#include <vector>

#include "run/TimeControl.hpp"

using namespace fieldkit;

namespace {

ControlSettings control(double deltaT, double writeInterval, double endTime,
                        std::optional<double> maxCo = {}) {
    ControlSettings c;
    c.application = "pic3d";
    c.startTime = 0;
    c.endTime = endTime;
    c.deltaT = deltaT;
    c.writeInterval = writeInterval;
    c.maxCo = maxCo;
    return c;
}

struct Trace {
    std::vector<double> times;   // every step's time
    std::vector<double> written; // the times written
};

Trace run(TimeControl clock, std::optional<double> stable = {}) {
    Trace t;
    while (clock.running()) {
        const bool write = clock.advance(clock.deltaT(stable));
        t.times.push_back(clock.time());
        if (write) t.written.push_back(clock.time());
    }
    return t;
}

} // namespace

TEST(TimeControl, FixedStepWritesAtTheStepNearestEachWriteTime) {
    // writeInterval 0.25 with deltaT 0.1: nearest steps to 0.25, 0.5, 0.75, 1 are 0.2 (tie:
    // earlier), 0.5, 0.7 (0.8 is 0.05 away too: tie goes to the earlier), 1.0.
    const auto t = run(TimeControl(control(0.1, 0.25, 1.0), 0.0, 0));
    ASSERT_EQ(t.written.size(), 4u);
    EXPECT_NEAR(t.written[0], 0.2, 1e-12);
    EXPECT_NEAR(t.written[1], 0.5, 1e-12);
    EXPECT_NEAR(t.written[2], 0.7, 1e-12);
    EXPECT_NEAR(t.written[3], 1.0, 1e-12);
    EXPECT_EQ(t.times.size(), 10u); // no extra step from round-off at the end
}

TEST(TimeControl, AdaptiveStepLandsOnWriteTimesAndTheEnd) {
    const auto t = run(TimeControl(control(0.3, 0.25, 1.1, 0.5), 0.0, 0), 0.07);
    ASSERT_EQ(t.written.size(), 5u);
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(t.written[std::size_t(k)], 0.25 * (k + 1), 1e-14);
    EXPECT_NEAR(t.written.back(), 1.1, 1e-14);
    for (std::size_t n = 1; n < t.times.size(); ++n)
        EXPECT_LE(t.times[n] - t.times[n - 1], 0.07 + 1e-15);
}

TEST(TimeControl, AdaptiveStepNeverExceedsDeltaT) {
    const auto t = run(TimeControl(control(0.01, 0.25, 0.5, 0.5), 0.0, 0), 1.0);
    for (std::size_t n = 1; n < t.times.size(); ++n)
        EXPECT_LE(t.times[n] - t.times[n - 1], 0.01 + 1e-15);
}

TEST(TimeControl, RestartFromAWrittenTimeTakesBitIdenticalSteps) {
    const ControlSettings c = control(0.1, 0.3, 2.0);
    TimeControl full(c, 0.0, 0);
    std::vector<double> times;
    double restartTime = 0;
    std::int64_t restartStep = 0;
    while (full.running()) {
        const bool write = full.advance(full.deltaT());
        times.push_back(full.time());
        if (write && restartStep == 0) {
            restartTime = full.time();
            restartStep = full.step();
        }
    }
    ASSERT_GT(restartStep, 0);
    const auto resumed = run(TimeControl(c, restartTime, restartStep));
    ASSERT_EQ(resumed.times.size(), times.size() - std::size_t(restartStep));
    for (std::size_t n = 0; n < resumed.times.size(); ++n)
        EXPECT_EQ(resumed.times[n], times[n + std::size_t(restartStep)]); // bit-identical
}
