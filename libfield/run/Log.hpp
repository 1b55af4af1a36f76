#pragma once
// OpenFOAM-style log on stdout (header, "Time = ...", step summaries, ExecutionTime, End) and a
// progress bar on stderr only when stderr is a terminal.
#include <chrono>
#include <iosfwd>
#include <string>

namespace fieldkit {

class Log {
public:
    explicit Log(std::ostream& out);
    // The banner: application, the command as typed, case, host, ranks x threads.
    void header(const std::string& application, const std::string& invocation,
                const std::string& caseDir, int ranks, int threads);
    void time(const std::string& timeName); // "Time = 0.1"
    void info(const std::string& line);     // a line of its own
    void executionTime();                   // "ExecutionTime = 1.2 s  ClockTime = 2 s"
    void warning(const std::string& line);  // "--> FIELDKIT Warning : ..."
    void end();                             // "End"
    void flush();                           // what was logged so far, out now
    double elapsedSeconds() const;          // wall time since construction

private:
    std::ostream& out_;
    std::chrono::steady_clock::time_point start_;
};

class ProgressBar {
public:
    ProgressBar(double start, double end); // draws only when stderr is a terminal
    ~ProgressBar();
    void update(double time);
    void finish();

private:
    double start_, end_;
    bool enabled_;
    int lastPercent_ = -1;
};

} // namespace fieldkit
