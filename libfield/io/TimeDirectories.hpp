#pragma once
// The time directories of a case, OpenFOAM style: every directory whose whole name is a finite
// number ("0", "0.5", "1e-05") is a time; everything else (system, constant, postProcessing,
// VTK, hidden temporaries) is not.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "io/TimeDirectoryWriter.hpp"
#include "io/TimeName.hpp"

namespace fieldkit::io {

struct TimeEntry {
    double value = 0;
    std::string name;
    std::filesystem::path path;
};

// The case's times sorted by value ("10" after "9"). Throws InputError if caseDir cannot be read.
std::vector<TimeEntry> listTimes(const std::filesystem::path& caseDir);
std::optional<TimeEntry> latestTime(const std::filesystem::path& caseDir);

// Removes hidden temporaries `.<name>.tmp.<pid>` (directories or files) left by a crashed
// writer, in the case directory and anywhere under postProcessing/. Temporaries of a live
// process, and those this process is writing now, are kept.
void removeStaleTemporaries(const std::filesystem::path& caseDir);

} // namespace fieldkit::io
