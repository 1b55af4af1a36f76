#pragma once
// What every solver does around its time loop: find the start time (startTime or the newest
// complete time), clear a crashed run's temporaries, cut postProcessing/*.csv back to the start
// time on a restart, catch SIGINT/SIGTERM, and write each time directory atomically with the
// case's XDMF index refreshed after it.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "case/Case.hpp"
#include "io/FileMeta.hpp"
#include "io/TimeDirectories.hpp"
#include "run/Log.hpp"
#include "run/TimeControl.hpp"

namespace fieldkit {

class SolverRun {
public:
    SolverRun(const Case& c, std::string solver, Log& log);

    const Case& caseDir() const { return *case_; }
    const io::TimeEntry& start() const { return start_; }
    // True when the run continues from a time after controlDict's startTime.
    bool restarted() const { return restarted_; }
    io::FileMeta metaNow() const;

    // Starts the clock at the start directory's time and step (read by the solver from it).
    void startClock(double time, std::int64_t step);
    TimeControl& clock() { return *clock_; }
    const TimeControl& clock() const { return *clock_; }

    // Writes the current time directory: writeFiles(dir, meta) puts its files into dir, a hidden
    // temporary renamed into place only when all are written.
    using FileWriter =
        std::function<void(const std::filesystem::path& dir, const io::FileMeta& meta)>;
    void writeTime(const FileWriter& writeFiles);

    // The log lines and progress bar of one step: every step on the bar, a "Time =" line at writes.
    void reportStep(const std::string& summary, bool written);
    // Ends the run: the final timing and "End".
    void finish(const std::string& closing = {});

private:
    const Case* case_;
    std::string solver_;
    Log* log_;
    io::TimeEntry start_;
    bool restarted_ = false;
    std::unique_ptr<TimeControl> clock_;
    std::unique_ptr<ProgressBar> progress_;
};

// The start directory for controlDict's startFrom, or an InputError saying what is missing.
io::TimeEntry findStartTime(const Case& c);

} // namespace fieldkit
