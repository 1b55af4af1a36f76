#include "io/ParallelTimeDirectory.hpp"

#include "core/Error.hpp"

namespace fieldkit::io {

namespace {

// Runs `action` on rank 0 and turns its exception into the same RunError on every rank.
template <class Action>
void onRootThenShare(const parallel::Communicator& comm, Action&& action) {
    std::string error;
    if (comm.isRoot()) try {
            action();
        } catch (const std::exception& e) {
            error = e.what();
            if (error.empty()) error = "unknown error";
        }
    comm.broadcast(error);
    if (!error.empty()) throw RunError(error);
}

} // namespace

ParallelTimeDirectory::ParallelTimeDirectory(const std::filesystem::path& caseDir, double time,
                                             int precision, const parallel::Communicator& comm)
    : comm_(comm) {
    std::string path, name;
    onRootThenShare(comm_, [&] {
        writer_ = std::make_unique<TimeDirectoryWriter>(caseDir, time, precision);
        path = writer_->path().string();
        name = writer_->name();
    });
    comm_.broadcast(path);
    comm_.broadcast(name);
    path_ = path;
    name_ = name;
}

ParallelTimeDirectory::~ParallelTimeDirectory() = default;

void ParallelTimeDirectory::commit() {
    comm_.barrier(); // every rank's files are closed
    onRootThenShare(comm_, [&] { writer_->commit(); });
}

} // namespace fieldkit::io
