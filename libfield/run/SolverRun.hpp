#pragma once
// What every solver does around its time loop: find the start time (startTime or the newest
// complete time), clear a crashed run's temporaries, cut postProcessing/*.csv back to the start
// time's recorded value on a restart, catch SIGINT/SIGTERM, and write each time directory
// atomically with the case's XDMF index refreshed after it, under a name no other time of the
// run has (OpenFOAM's rule: more digits than timePrecision where two times would share one).
//
// On the ranks of a parallel run (a Communicator from parallel::MpiSession) every rank makes the
// SolverRun: rank 0 alone clears temporaries, cuts the CSVs, prints the log and progress and
// writes the XDMF index; every rank writes its part of a time directory (a TimeDirectoryWriter
// on the ranks' communicator) and rank 0 commits it; the stop flag is or-ed over the ranks once
// per step. With the serial stand-in (the default) nothing differs from a run without MPI.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "case/Case.hpp"
#include "io/FileMeta.hpp"
#include <chrono>

#include "io/TimeDirectories.hpp"
#include "parallel/Communicator.hpp"
#include "run/Log.hpp"
#include "run/TimeControl.hpp"

namespace fieldkit {

class SolverRun {
public:
    // Collective when comm is parallel.
    SolverRun(const Case& c, std::string solver, Log& log,
              const parallel::Communicator& comm = parallel::Communicator::serial());

    const parallel::Communicator& communicator() const { return comm_; }

    const Case& caseDir() const { return *case_; }
    const io::TimeEntry& start() const { return start_; }
    // True when the run continues from a time after controlDict's startTime.
    bool restarted() const { return restarted_; }
    io::FileMeta metaNow() const;

    // Starts the clock at the start directory's recorded time and step (read by the solver from
    // it), and cuts postProcessing/*.csv after that time: a restart keeps every row up to and
    // including its start (the name is rounded to timePrecision; the recorded time is exact).
    // A solver whose step the case's controlDict does not set alone (lbm3d: deltaT from the
    // lattice units) passes the settings its clock runs on.
    void startClock(double time, std::int64_t step);
    void startClock(double time, std::int64_t step, const ControlSettings& control);
    TimeControl& clock() { return *clock_; }
    const TimeControl& clock() const { return *clock_; }

    // Writes the current time directory: writeFiles(dir, meta) puts its files into dir, a hidden
    // temporary renamed into place only when all are written. Collective when parallel: every
    // rank's writeFiles gets the same dir and writes its part (collective HDF5 files).
    using FileWriter =
        std::function<void(const std::filesystem::path& dir, const io::FileMeta& meta)>;
    void writeTime(const FileWriter& writeFiles);
    // The name of the time directory writeTime is writing (for files elsewhere named by it).
    const std::string& writingName() const { return writingName_; }

    // Whether SIGINT/SIGTERM asked the run to stop: read once per step, after the step, so every
    // rank (or-ed over the ranks: collective when parallel) stops after the same step.
    bool stopRequested();

    // The start-up lines out before the first step (a redirected log shows them at once).
    void beginLoop();
    // The log lines and progress bar of one step: every step on the bar, a "Time =" line at
    // writes, and when stdout is not a terminal a progress line (flushed) whenever
    // controlDict.progressInterval seconds of wall time have passed without a log line.
    void reportStep(const std::string& summary, bool written);
    // Ends the run: the closing lines (empty ones skipped), the final timing and "End".
    void finish(const std::vector<std::string>& closing);
    void finish(const std::string& closing = {}) { finish(std::vector<std::string>{closing}); }

private:
    void writeTimeFiles(const FileWriter& writeFiles);
    // The directory name of time t: timeName at timePrecision digits, with more digits while
    // that name is the start's or an earlier write's of another time.
    std::string directoryName(double t) const;

    const Case* case_;
    parallel::Communicator comm_;
    bool stopping_ = false; // what stopRequested() last returned
    std::string solver_;
    Log* log_;
    io::TimeEntry start_;
    bool restarted_ = false;
    std::unique_ptr<TimeControl> clock_;
    std::map<std::string, double> namedTimes_; // the start's and this run's directory names
    std::string lastName_;                     // of the last time written
    std::string writingName_;                  // of the time being written
    // The time loop's clocks, from startClock: wall and process CPU time, and the part of
    // both spent in writeTime, for finish's "Time loop" line (what scripts/scaling reads).
    std::int64_t startStep_ = 0;
    std::chrono::steady_clock::time_point loopStart_;
    double loopCpuStart_ = 0, writeWall_ = 0, writeCpu_ = 0;
    std::unique_ptr<ProgressBar> progress_;
    double loopStartTime_ = 0;                          // the simulated time the loop began at
    std::chrono::steady_clock::time_point lastLogLine_; // of the last write or progress line
    bool stdoutIsTerminal_ = false;
};

// The start directory for controlDict's startFrom, or an InputError saying what is missing.
io::TimeEntry findStartTime(const Case& c);

} // namespace fieldkit
