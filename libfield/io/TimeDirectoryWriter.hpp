#pragma once
// Writes one time directory so that it appears whole or not at all: files go into a hidden
// temporary `.<name>.tmp.<pid>` beside it, and commit() fsyncs them and renames the directory
// into place. A crash or a failed write leaves only the hidden temporary (ignored by listTimes,
// removed by removeStaleTemporaries), never a partial time.
#include <filesystem>
#include <string>

#include "io/Temporaries.hpp"

namespace fieldkit::io {

class TimeDirectoryWriter {
public:
    // Creates the hidden temporary for time `time` (named by timeName(time, precision)) in
    // `caseDir`, which must exist. Throws RunError naming the path and strerror.
    TimeDirectoryWriter(const std::filesystem::path& caseDir, double time, int precision = 6);
    // The same for a directory named `name` (a solver run's name for its time: SolverRun).
    TimeDirectoryWriter(const std::filesystem::path& caseDir, std::string name);
    // Without commit (an exception on the way), removes the temporary and what was written.
    ~TimeDirectoryWriter();
    TimeDirectoryWriter(const TimeDirectoryWriter&) = delete;
    TimeDirectoryWriter& operator=(const TimeDirectoryWriter&) = delete;

    // The directory to write this time's files into (the hidden temporary until commit).
    const std::filesystem::path& path() const { return temp_.path(); }
    const std::string& name() const { return name_; }
    const std::filesystem::path& target() const { return target_; }

    // fsyncs every file and directory in the temporary, renames it to `<caseDir>/<name>`
    // (an existing one is swapped out atomically and then removed, so files of the old write
    // that the new one lacks are gone) and fsyncs the case directory. Counts as one write for
    // the write-fault hook. Call once.
    void commit();

private:
    std::filesystem::path caseDir_;
    std::string name_;
    std::filesystem::path target_;
    LiveTemporary temp_;
    bool committed_ = false;
};

} // namespace fieldkit::io
