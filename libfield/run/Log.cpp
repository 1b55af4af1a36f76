#include "run/Log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <unistd.h>

namespace fieldkit {

Log::Log(std::ostream& out) : out_(out), start_(std::chrono::steady_clock::now()) {}

void Log::header(const std::string& application, const std::string& invocation,
                 const std::string& caseDir, int ranks, int threads) {
    char host[256] = "unknown";
    ::gethostname(host, sizeof host - 1);
    const std::time_t now = std::time(nullptr);
    char date[64];
    std::strftime(date, sizeof date, "%b %d %Y %H:%M:%S", std::localtime(&now));
    std::error_code ec;
    const auto absCase = std::filesystem::absolute(caseDir, ec).lexically_normal().string();
    out_ << "/*---------------------------------------------------------------------------*\\\n"
         << "  fieldkit 0.1 | " << application << "\n"
         << "\\*---------------------------------------------------------------------------*/\n"
         << "Exec   : " << invocation << "\n"
         << "Date   : " << date << "\n"
         << "Host   : " << host << "\n"
         << "PID    : " << ::getpid() << "\n"
         << "Case   : " << absCase << "\n"
         << "nProcs : " << ranks << " rank" << (ranks == 1 ? "" : "s") << " x " << threads
         << " thread" << (threads == 1 ? "" : "s") << "\n\n";
    out_.flush();
}

void Log::time(const std::string& timeName) { out_ << "Time = " << timeName << "\n\n"; }

void Log::info(const std::string& line) { out_ << line << "\n"; }

void Log::warning(const std::string& line) { out_ << "--> FIELDKIT Warning : " << line << "\n"; }

double Log::elapsedSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Log::executionTime() {
    const double s = elapsedSeconds();
    out_ << "ExecutionTime = " << std::fixed << std::setprecision(2) << s
         << " s  ClockTime = " << std::lround(s) << " s\n\n"
         << std::defaultfloat;
    out_.flush();
}

void Log::flush() { out_.flush(); }

void Log::end() {
    out_ << "End\n";
    out_.flush();
}

ProgressBar::ProgressBar(double start, double end)
    : start_(start), end_(end), enabled_(::isatty(STDERR_FILENO) == 1) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(double time) {
    if (!enabled_) return;
    const double f = end_ > start_ ? std::clamp((time - start_) / (end_ - start_), 0.0, 1.0) : 1.0;
    const int percent = int(f * 100);
    if (percent == lastPercent_) return;
    lastPercent_ = percent;
    constexpr int width = 40;
    const int filled = int(f * width);
    std::fprintf(stderr, "\r[%.*s%*s] %3d%%  t = %-12g", filled,
                 "########################################", width - filled, "", percent, time);
    std::fflush(stderr);
}

void ProgressBar::finish() {
    if (enabled_ && lastPercent_ >= 0) std::fputc('\n', stderr);
    enabled_ = false;
}

} // namespace fieldkit
