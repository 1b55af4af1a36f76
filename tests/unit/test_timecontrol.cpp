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

// Issue 16: with a fixed deltaT the run ends at the step nearest endTime (OpenFOAM's rule),
// however the accumulated time rounds: 1/1920 is not a binary fraction and 115200 of them sum
// to a little less than 60, which used to cost a 115201st step.
TEST(TimeControl, FixedStepEndsAtTheStepNearestEndTime) {
    const struct {
        double deltaT, endTime;
        std::size_t steps;
    } cases[] = {{1.0 / 1920, 60, 115200}, {0.0025, 60, 24000}, {0.0025, 150, 60000},
                 {0.1, 1.0, 10},           {0.3, 1.0, 3},       {0.3, 1.1, 4}};
    for (const auto& c : cases) {
        const auto t = run(TimeControl(control(c.deltaT, 1.0, c.endTime), 0.0, 0));
        EXPECT_EQ(t.times.size(), c.steps) << "deltaT " << c.deltaT << ", endTime " << c.endTime;
        EXPECT_LE(std::abs(t.times.back() - c.endTime), 0.5 * c.deltaT);
        EXPECT_EQ(t.written.back(), t.times.back()); // the end is written
    }
}

// The step nearest each write time is written, and only it: one write per interval.
TEST(TimeControl, FixedStepWritesEveryIntervalOnceToTheEnd) {
    const auto t = run(TimeControl(control(1.0 / 1920, 1.0, 60), 0.0, 0));
    ASSERT_EQ(t.written.size(), 60u);
    for (std::size_t k = 0; k < 60; ++k)
        EXPECT_NEAR(t.written[k], double(k + 1), 0.5 / 1920) << "write " << k;
}

// A maxCo run ends exactly at endTime and hits every write time exactly, whatever the steps.
TEST(TimeControl, AdaptiveRunEndsExactlyAtEndTime) {
    for (const double stable : {0.07, 0.3, 0.6, 1.0 / 3, 0.0123456789}) {
        const auto t = run(TimeControl(control(1.0, 0.7, 2.3, 0.5), 0.0, 0), stable);
        EXPECT_EQ(t.times.back(), 2.3) << "stable step " << stable;
        for (std::size_t k = 0; k + 1 < t.written.size(); ++k)
            EXPECT_EQ(t.written[k], 0.7 * double(k + 1)) << "stable step " << stable;
    }
}

// A restart from a time written on a signal in the second half of an interval writes the next
// regular time (a stop at 103.8525 with writeInterval 1 writes 104 next), fixed and adaptive.
TEST(TimeControl, RestartFromASignalTimeWritesTheNextWriteTime) {
    for (const bool adaptive : {false, true}) {
        const ControlSettings c =
            control(0.0025, 1.0, 106, adaptive ? std::optional<double>(0.5) : std::nullopt);
        TimeControl full(c, 0.0, 0);
        std::vector<double> written;
        double signalTime = 0;
        std::int64_t signalStep = 0;
        while (full.running()) {
            if (full.advance(full.deltaT(0.0025))) written.push_back(full.time());
            if (full.step() == 41541) signalTime = full.time(), signalStep = full.step();
        }
        ASSERT_NEAR(signalTime, 103.8525, 1e-9);
        const auto rest = run(TimeControl(c, signalTime, signalStep), 0.0025);
        const std::vector<double> after(written.end() - std::ptrdiff_t(rest.written.size()),
                                        written.end());
        EXPECT_EQ(rest.written, after) << (adaptive ? "maxCo" : "fixed deltaT");
        ASSERT_FALSE(rest.written.empty());
        EXPECT_NEAR(rest.written.front(), 104, 0.00125);
    }
}

// A restart from the end of a run that over-stepped (a directory 150.0025 written by the old
// rule) continues with the write after it; a clock started past endTime takes no step.
TEST(TimeControl, RestartPastAWriteTimeWritesTheNextOne) {
    const ControlSettings c = control(0.0025, 1.0, 152);
    const auto rest = run(TimeControl(c, 150.0025, 60001));
    ASSERT_EQ(rest.written.size(), 2u);
    EXPECT_NEAR(rest.written[0], 151, 0.00125);
    EXPECT_NEAR(rest.written[1], 152, 0.00125);
    EXPECT_TRUE(run(TimeControl(control(0.0025, 1.0, 150), 150.0025, 60001)).times.empty());
}
