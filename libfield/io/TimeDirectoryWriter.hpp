#pragma once
// Writes one time directory so that it appears whole or not at all: files go into a hidden
// temporary `.<name>.tmp.<pid>` beside it, and commit() fsyncs them and renames the directory
// into place. A crash or a failed write leaves only the hidden temporary (ignored by listTimes,
// removed by removeStaleTemporaries), never a partial time.
//
// One writer for one rank and for many: on the ranks of a parallel run (a parallel
// communicator) rank 0 creates the temporary and tells every rank its path, all ranks write
// their files into it (collective HDF5 files, or rank 0's CSV-like files), and commit() waits
// until every rank is done (a barrier) before rank 0 fsyncs and renames. A failure on rank 0 is
// a RunError on every rank, so no rank waits forever and none believes the time was written.
// With Communicator::serial() no MPI call is made.
#include <filesystem>
#include <memory>
#include <string>

#include "io/Temporaries.hpp"
#include "parallel/Communicator.hpp"

namespace fieldkit::io {

class TimeDirectoryWriter {
public:
    // Creates the hidden temporary for time `time` (named by timeName(time, precision)) in
    // `caseDir`, which must exist. Throws RunError naming the path and strerror. Collective
    // when comm is parallel, as is commit().
    TimeDirectoryWriter(const std::filesystem::path& caseDir, double time, int precision = 6,
                        const parallel::Communicator& comm = parallel::Communicator::serial());
    // The same for a directory named `name` (a solver run's name for its time: SolverRun), the
    // same on every rank.
    TimeDirectoryWriter(const std::filesystem::path& caseDir, std::string name,
                        const parallel::Communicator& comm = parallel::Communicator::serial());
    // Without commit (an exception on the way), rank 0 removes the temporary and what was
    // written.
    ~TimeDirectoryWriter();
    TimeDirectoryWriter(const TimeDirectoryWriter&) = delete;
    TimeDirectoryWriter& operator=(const TimeDirectoryWriter&) = delete;

    // The directory to write this time's files into (the hidden temporary until commit), the
    // same on every rank.
    const std::filesystem::path& path() const { return path_; }
    const std::string& name() const { return name_; }
    const std::filesystem::path& target() const { return target_; }

    // Call after every rank closed its files. fsyncs every file and directory in the
    // temporary, renames it to `<caseDir>/<name>` (an existing one is swapped out atomically
    // and then removed, so files of the old write that the new one lacks are gone) and fsyncs
    // the case directory. Counts as one write for the write-fault hook. Call once.
    void commit();

private:
    void commitOnRoot();

    std::filesystem::path caseDir_;
    std::string name_;
    std::filesystem::path target_;
    parallel::Communicator comm_;
    std::unique_ptr<LiveTemporary> temp_; // rank 0's
    std::filesystem::path path_;
    bool committed_ = false;
};

} // namespace fieldkit::io
