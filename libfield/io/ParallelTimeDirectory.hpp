#pragma once
// The all-or-nothing time directory of TimeDirectoryWriter for a run on several ranks: rank 0
// creates the hidden temporary and tells every rank its path; all ranks write their files
// (collective HDF5 files, or rank 0's CSV-like files) into it; commit() waits until every rank
// is done (a barrier), then rank 0 fsyncs and renames it into place. A failure on rank 0 is a
// RunError on every rank, so no rank waits forever and none believes the time was written.
// With the serial stand-in it is exactly TimeDirectoryWriter.
#include <filesystem>
#include <memory>
#include <string>

#include "io/TimeDirectoryWriter.hpp"
#include "parallel/Communicator.hpp"

namespace fieldkit::io {

class ParallelTimeDirectory {
public:
    // Collective.
    ParallelTimeDirectory(const std::filesystem::path& caseDir, double time, int precision,
                          const parallel::Communicator& comm);
    // The same for a directory named `name`, the same on every rank (SolverRun's name).
    ParallelTimeDirectory(const std::filesystem::path& caseDir, const std::string& name,
                          const parallel::Communicator& comm);
    ~ParallelTimeDirectory(); // without commit, rank 0 removes the temporary
    ParallelTimeDirectory(const ParallelTimeDirectory&) = delete;
    ParallelTimeDirectory& operator=(const ParallelTimeDirectory&) = delete;

    // The same directory on every rank (the hidden temporary until commit).
    const std::filesystem::path& path() const { return path_; }
    const std::string& name() const { return name_; }

    // Collective: call after every rank closed its files.
    void commit();

private:
    parallel::Communicator comm_;
    std::unique_ptr<TimeDirectoryWriter> writer_; // rank 0 only
    std::filesystem::path path_;
    std::string name_;
};

} // namespace fieldkit::io
