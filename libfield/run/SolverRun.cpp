#include "run/SolverRun.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <time.h>

#include "io/Csv.hpp"
#include "io/TimeDirectoryWriter.hpp"
#include "io/TimeName.hpp"
#include "output/XdmfIndex.hpp"
#include "parallel/OnRoot.hpp"
#include "parallel/Traffic.hpp"
#include "run/Signals.hpp"
#include "run/StopFlag.hpp"

namespace fieldkit {

namespace {
double processCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
} // namespace

io::TimeEntry findStartTime(const Case& c) {
    const auto& control = c.control();
    if (control.startFromLatest) {
        auto latest = io::latestTime(c.dir());
        if (!latest)
            throw InputError(c.dir().string() +
                             ": no time directory to start from (startFrom = latestTime); run "
                             "setFields first");
        return *latest;
    }
    const std::string name = io::timeName(control.startTime, control.timePrecision);
    for (const auto& t : io::listTimes(c.dir()))
        if (t.name == name ||
            std::abs(t.value - control.startTime) <= 1e-12 * std::max(1.0, std::abs(t.value)))
            return t;
    throw c.controlDict().error("startTime",
                                "a time with a directory " + (c.dir() / name).string() +
                                    " (run setFields first, or startFrom = latestTime)");
}

SolverRun::SolverRun(const Case& c, std::string solver, Log& log,
                     const parallel::Communicator& comm)
    : case_(&c), comm_(comm), solver_(std::move(solver)), log_(&log) {
    // Rank 0 clears the temporaries before any rank lists the times, so all find the same start
    // (or all throw the same InputError).
    if (comm_.isRoot()) io::removeStaleTemporaries(c.dir());
    comm_.barrier();
    start_ = findStartTime(c);
    restarted_ = start_.value > c.control().startTime;
    installStopHandlers();
}

void SolverRun::startClock(double time, std::int64_t step) {
    startClock(time, step, case_->control());
}

void SolverRun::startClock(double time, std::int64_t step, const ControlSettings& control) {
    // Rows after the start time belong to a run being replaced. A run that is not a restart
    // writes the start time's row itself, so that row goes too (else a run killed before its
    // first write, then run again, would leave the start row twice).
    const double margin = restarted_ ? 0.0 : 1e-9 * std::max(1.0, std::abs(time));
    if (comm_.isRoot()) io::truncatePostProcessing(case_->dir(), time - margin);
    namedTimes_ = {{start_.name, time}};
    lastName_ = start_.name;
    clock_ = std::make_unique<TimeControl>(control, time, step);
    startStep_ = step;
    loopStart_ = std::chrono::steady_clock::now();
    lastLogLine_ = loopStart_;
    loopStartTime_ = time;
    stdoutIsTerminal_ = ::isatty(STDOUT_FILENO) == 1;
    loopCpuStart_ = processCpuSeconds();
    if (comm_.isRoot()) progress_ = std::make_unique<ProgressBar>(time, case_->control().endTime);
}

io::FileMeta SolverRun::metaNow() const {
    io::FileMeta meta;
    meta.time = clock_->time();
    meta.step = clock_->step();
    meta.solver = solver_;
    return meta;
}

void SolverRun::writeTime(const FileWriter& writeFiles) {
    const auto wallStart = std::chrono::steady_clock::now();
    const double cpuStart = processCpuSeconds();
    writeTimeFiles(writeFiles);
    writeWall_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
    writeCpu_ += processCpuSeconds() - cpuStart;
}

std::string SolverRun::directoryName(double t) const {
    // 17 significant digits tell every two doubles apart.
    for (int digits = case_->control().timePrecision;; ++digits) {
        const std::string name = io::timeName(t, digits);
        const auto known = namedTimes_.find(name);
        if (known == namedTimes_.end() || known->second == t || digits >= 17) return name;
    }
}

void SolverRun::writeTimeFiles(const FileWriter& writeFiles) {
    const double t = clock_->time();
    const std::string name = directoryName(t);
    const std::string rounded = io::timeName(t, case_->control().timePrecision);
    if (comm_.isRoot() && name != rounded)
        log_->info("Time " + name + ": its name at timePrecision would be " + rounded +
                   ", that of the time " + io::timeName(namedTimes_.at(rounded), 17) +
                   " (more digits, OpenFOAM's rule)");
    io::TimeDirectoryWriter dir(case_->dir(), name, comm_);
    writingName_ = name;
    writeFiles(dir.path(), metaNow());
    dir.commit();
    parallel::onRootThenShare(comm_, [&] { writeXdmfIndex(case_->dir(), case_->grid()); });
    namedTimes_[name] = t;
    lastName_ = name;
}

bool SolverRun::stopRequested() {
    stopping_ = stopRequestedOnAnyRank(comm_);
    return stopping_;
}

void SolverRun::beginLoop() {
    if (comm_.isRoot()) log_->flush();
}

namespace {
// "2 min 5 s", "3 h 10 min", "12 s".
std::string duration(double seconds) {
    const long s = std::lround(std::max(seconds, 0.0));
    std::ostringstream o;
    if (s >= 3600)
        o << s / 3600 << " h " << (s % 3600) / 60 << " min";
    else if (s >= 60)
        o << s / 60 << " min " << s % 60 << " s";
    else
        o << s << " s";
    return o.str();
}
} // namespace

void SolverRun::reportStep(const std::string& summary, bool written) {
    if (!comm_.isRoot()) return;
    const auto now = std::chrono::steady_clock::now();
    if (written) {
        if (progress_) progress_->finish();
        log_->time(lastName_);
        log_->info(summary);
        log_->executionTime();
        progress_ =
            std::make_unique<ProgressBar>(case_->control().startTime, case_->control().endTime);
        lastLogLine_ = now;
    } else if (!stdoutIsTerminal_ && std::chrono::duration<double>(now - lastLogLine_).count() >=
                                         case_->control().progressInterval) {
        const double wall = std::chrono::duration<double>(now - loopStart_).count();
        const double t = clock_->time(), end = case_->control().endTime;
        const std::int64_t steps = clock_->step() - startStep_;
        std::ostringstream o;
        o.precision(4);
        o << "Progress: step " << clock_->step() << ", time " << t << " of " << end << ", "
          << (steps > 0 ? wall / double(steps) : 0.0) << " s per step";
        if (t > loopStartTime_)
            o << ", about " << duration(wall * (end - t) / (t - loopStartTime_)) << " left";
        log_->info(o.str());
        log_->flush();
        lastLogLine_ = now;
    }
    if (progress_) progress_->update(clock_->time());
}

namespace {

// "Time loop: N steps in W s (writes w s), CPU C s over R ranks (writes c s); S s per step
// without writes"; collective. CPU time is the process's, all threads, summed over the ranks.
std::string timeLoopSummary(const parallel::Communicator& comm, std::int64_t steps, double wall,
                            double cpu, double writeWall, double writeCpu) {
    const double cpuAll = comm.sum(cpu), writeCpuAll = comm.sum(writeCpu);
    const double writeWallMost = comm.max(writeWall);
    std::ostringstream o;
    o.precision(4);
    o << "Time loop: " << steps << " steps in " << wall << " s (writes " << writeWallMost
      << " s), CPU " << cpuAll << " s over " << comm.size() << " rank"
      << (comm.size() > 1 ? "s" : "") << " (writes " << writeCpuAll << " s); "
      << (steps > 0 ? (wall - writeWallMost) / double(steps) : 0.0) << " s per step without writes";
    return o.str();
}

// "Communication per step and rank (mean/max over ranks): halo …, particles …, FFT
// transposes …" for the kinds a run used; collective.
std::string communicationSummary(const parallel::Communicator& comm, std::int64_t steps) {
    const auto sent = parallel::bytesSent();
    static const char* names[] = {"halo", "particles", "FFT transposes"};
    std::ostringstream o;
    o.precision(4);
    o << "Communication per step and rank (mean / max over " << comm.size() << " ranks):";
    bool any = false;
    for (int k = 0; k < parallel::trafficKinds; ++k) {
        const double perStep =
            double(sent[std::size_t(k)]) / double(std::max<std::int64_t>(1, steps));
        const double mean = comm.sum(perStep) / comm.size(), most = comm.max(perStep);
        if (most == 0) continue;
        o << (any ? "," : "") << " " << names[k] << " " << mean / 1024 << " / " << most / 1024
          << " KiB";
        any = true;
    }
    return any ? o.str() : std::string();
}

} // namespace

void SolverRun::finish(const std::vector<std::string>& closing) {
    const std::string communication = comm_.isParallel() && clock_
                                          ? communicationSummary(comm_, clock_->step() - startStep_)
                                          : std::string();
    const std::string timeLoop =
        clock_ ? timeLoopSummary(
                     comm_, clock_->step() - startStep_,
                     std::chrono::duration<double>(std::chrono::steady_clock::now() - loopStart_)
                         .count(),
                     processCpuSeconds() - loopCpuStart_, writeWall_, writeCpu_)
               : std::string();
    if (!comm_.isRoot()) return;
    if (progress_) progress_->finish();
    // Serially the flag itself (as before: also a signal after the last step's check).
    if (stopping_ || (!comm_.isParallel() && fieldkit::stopRequested()))
        log_->info("Stopped by signal: wrote time " + lastName_);
    for (const std::string& line : closing)
        if (!line.empty()) log_->info(line);
    if (!timeLoop.empty()) log_->info(timeLoop);
    if (!communication.empty()) log_->info(communication);
    log_->executionTime();
    log_->end();
}

} // namespace fieldkit
