#include "io/TimeDirectories.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

#include "core/Error.hpp"
#include "io/Temporaries.hpp"

namespace fieldkit::io {

namespace fs = std::filesystem;

namespace {

std::optional<double> parseTime(const std::string& name) {
    double t = 0;
    const char* end = name.data() + name.size();
    const auto [ptr, ec] = std::from_chars(name.data(), end, t);
    if (ec != std::errc() || ptr != end || !std::isfinite(t)) return std::nullopt;
    return t;
}

[[noreturn]] void cannotRead(const fs::path& dir, const std::error_code& ec) {
    throw InputError(dir.string() + ": cannot list directory (" + ec.message() + ")");
}

void removeStale(const fs::path& p) {
    std::error_code ec;
    fs::remove_all(p, ec);
    if (ec) throw RunError(p.string() + ": cannot remove stale temporary: " + ec.message());
}

} // namespace

std::vector<TimeEntry> listTimes(const fs::path& caseDir) {
    std::vector<TimeEntry> times;
    std::error_code ec;
    for (fs::directory_iterator it(caseDir, ec), end; !ec && it != end; it.increment(ec)) {
        std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue;
        const auto t = parseTime(name);
        std::error_code typeError;
        if (!t || !it->is_directory(typeError)) continue;
        times.push_back({*t, std::move(name), it->path()});
    }
    if (ec) cannotRead(caseDir, ec);
    std::sort(times.begin(), times.end(), [](const TimeEntry& a, const TimeEntry& b) {
        return a.value < b.value || (a.value == b.value && a.name < b.name);
    });
    return times;
}

std::optional<TimeEntry> latestTime(const fs::path& caseDir) {
    auto times = listTimes(caseDir);
    if (times.empty()) return std::nullopt;
    return std::move(times.back());
}

void removeStaleTemporaries(const fs::path& caseDir) {
    std::vector<fs::path> stale;
    std::error_code ec;
    for (fs::directory_iterator it(caseDir, ec), end; !ec && it != end; it.increment(ec))
        if (isStaleTemporary(it->path())) stale.push_back(it->path());
    if (ec) cannotRead(caseDir, ec);

    const fs::path post = caseDir / "postProcessing";
    if (fs::is_directory(post)) {
        for (fs::recursive_directory_iterator it(post, ec), end; !ec && it != end;
             it.increment(ec)) {
            if (!isStaleTemporary(it->path())) continue;
            stale.push_back(it->path());
            it.disable_recursion_pending();
        }
        if (ec) cannotRead(post, ec);
    }
    for (const fs::path& p : stale) removeStale(p);
}

} // namespace fieldkit::io
