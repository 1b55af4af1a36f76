#include "case/TimeSelection.hpp"

#include <charconv>
#include <cmath>

#include "core/Error.hpp"
#include "io/TimeName.hpp"

namespace po = boost::program_options;

namespace fieldkit {

namespace {

const char* const expectedRanges =
    "expected RANGES such as '0:0.5,1' (values, A:B, A: or :B, separated by commas or spaces)";

// 'text', built without `"'" + std::string` (GCC 12 warns falsely about it: -Wrestrict).
std::string quoted(const std::string& text) {
    std::string q(1, '\'');
    q += printable(text);
    q += '\'';
    return q;
}

[[noreturn]] void badRanges(const std::string& ranges, const std::string& why) {
    throw InputError("-time '" + printable(ranges) + "': " + why + "; " + expectedRanges);
}

double parseNumber(const std::string& text, const std::string& ranges) {
    double value = 0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value))
        badRanges(ranges, quoted(text) + " is not a number");
    return value;
}

std::vector<std::string> items(const std::string& ranges) {
    std::vector<std::string> out;
    std::string current;
    for (char ch : ranges) {
        if (ch == ',' || ch == ' ' || ch == '\t') {
            if (!current.empty()) out.push_back(current);
            current.clear();
        } else {
            current += ch;
        }
    }
    if (!current.empty()) out.push_back(current);
    return out;
}

} // namespace

bool sameTime(double a, double b, int precision) {
    return io::timeName(a, precision) == io::timeName(b, precision);
}

TimeSelection TimeSelection::parse(const std::string& ranges) {
    TimeSelection s;
    s.description_ = "-time '" + printable(ranges) + "'";
    for (const std::string& item : items(ranges)) {
        const auto colon = item.find(':');
        TimeRange r;
        if (colon == std::string::npos) {
            r.lo = r.hi = parseNumber(item, ranges);
        } else {
            if (item.find(':', colon + 1) != std::string::npos)
                badRanges(ranges, quoted(item) + " has more than one ':'");
            const std::string lo = item.substr(0, colon);
            const std::string hi = item.substr(colon + 1);
            if (lo.empty() && hi.empty()) badRanges(ranges, "':' needs a start or an end");
            if (!lo.empty()) r.lo = parseNumber(lo, ranges);
            if (!hi.empty()) r.hi = parseNumber(hi, ranges);
            if (r.lo && r.hi && *r.lo > *r.hi)
                badRanges(ranges, quoted(item) + " ends before it starts");
        }
        s.ranges_.push_back(r);
    }
    if (s.ranges_.empty()) badRanges(ranges, "no time given");
    return s;
}

TimeSelection TimeSelection::latest() {
    TimeSelection s;
    s.latest_ = true;
    s.description_ = "-latestTime";
    return s;
}

bool TimeSelection::matches(double t, int precision) const {
    if (all() || latest_) return true;
    for (const TimeRange& r : ranges_) {
        const bool aboveLo = !r.lo || t >= *r.lo || sameTime(t, *r.lo, precision);
        const bool belowHi = !r.hi || t <= *r.hi || sameTime(t, *r.hi, precision);
        if (aboveLo && belowHi) return true;
    }
    return false;
}

std::vector<io::TimeEntry> TimeSelection::select(const std::vector<io::TimeEntry>& times,
                                                 int precision) const {
    if (latest_) {
        if (times.empty()) return {};
        return {times.back()};
    }
    std::vector<io::TimeEntry> out;
    for (const auto& t : times)
        if (matches(t.value, precision)) out.push_back(t);
    return out;
}

void addTimeSelectionOptions(Application& app) {
    app.options.add_options()("time", po::value<std::string>()->value_name("RANGES"),
                              "times to process, e.g. '0:0.5,1' (values, A:B, A:, :B); "
                              "default: every time")("latestTime", "process the latest time only");
}

TimeSelection timeSelectionFrom(const CommandLine& commandLine) {
    const bool ranges = commandLine.has("time");
    const bool latest = commandLine.has("latestTime");
    if (ranges && latest)
        throw InputError("command line: -time and -latestTime exclude each other; give one");
    if (latest) return TimeSelection::latest();
    if (ranges) return TimeSelection::parse(commandLine.options["time"].as<std::string>());
    return {};
}

std::vector<io::TimeEntry> selectTimes(const std::filesystem::path& caseDir,
                                       const TimeSelection& selection, int precision) {
    const auto times = io::listTimes(caseDir);
    if (times.empty())
        throw InputError(caseDir.string() +
                         ": no time directories; run setFields (and a solver) first");
    auto chosen = selection.select(times, precision);
    if (chosen.empty()) {
        std::string names;
        for (const auto& t : times) names += (names.empty() ? "" : " ") + t.name;
        throw InputError(caseDir.string() + ": no time matches " + selection.description() +
                         "; the times are: " + printable(names, 400));
    }
    return chosen;
}

} // namespace fieldkit
