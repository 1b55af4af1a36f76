#pragma once
// Which stored times a post-processing utility works on, as OpenFOAM's timeSelector: `-time
// RANGES` (a comma- or space-separated list of values `1`, closed ranges `0:0.5` and open ones
// `0.5:`, `:0.5`), `-latestTime`, or, with neither, every time. Values match a time directory
// when they name the same time at the case's timePrecision (as the directory names are written),
// so `-time 0.1` finds the directory `0.1` whatever its binary value.
#include <optional>
#include <string>
#include <vector>

#include "case/CommandLine.hpp"
#include "io/TimeDirectories.hpp"

namespace fieldkit {

// One item of a -time list: [lo, hi], either end open when absent (a value is lo == hi).
struct TimeRange {
    std::optional<double> lo;
    std::optional<double> hi;
};

class TimeSelection {
public:
    TimeSelection() = default; // every time

    // Parses OpenFOAM's RANGES; InputError naming the bad item and what was expected.
    static TimeSelection parse(const std::string& ranges);
    static TimeSelection latest();

    bool latestOnly() const { return latest_; }
    bool all() const { return !latest_ && ranges_.empty(); }
    const std::vector<TimeRange>& ranges() const { return ranges_; }
    // As the user wrote it, for messages ("-time '0:1'", "-latestTime", "all times").
    const std::string& description() const { return description_; }

    // Whether time t falls in a range (ends compared at `precision` significant digits).
    bool matches(double t, int precision) const;
    // The selected entries of `times` (sorted as given); latestOnly gives the last one.
    std::vector<io::TimeEntry> select(const std::vector<io::TimeEntry>& times, int precision) const;

private:
    bool latest_ = false;
    std::vector<TimeRange> ranges_;
    std::string description_ = "all times";
};

// True when a and b have the same time name at `precision` significant digits.
bool sameTime(double a, double b, int precision);

// Adds -time RANGES and -latestTime to a utility's options.
void addTimeSelectionOptions(Application& app);
// The selection the command line asks for (InputError for both flags, or bad RANGES).
TimeSelection timeSelectionFrom(const CommandLine& commandLine);

// The case's selected time directories, never empty: InputError naming the case directory and
// the selection (and the times there are) when nothing matches.
std::vector<io::TimeEntry> selectTimes(const std::filesystem::path& caseDir,
                                       const TimeSelection& selection, int precision);

} // namespace fieldkit
