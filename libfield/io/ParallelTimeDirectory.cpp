#include "io/ParallelTimeDirectory.hpp"

#include "io/TimeName.hpp"
#include "parallel/OnRoot.hpp"

namespace fieldkit::io {

using parallel::onRootThenShare;

ParallelTimeDirectory::ParallelTimeDirectory(const std::filesystem::path& caseDir, double time,
                                             int precision, const parallel::Communicator& comm)
    : ParallelTimeDirectory(caseDir, timeName(time, precision), comm) {}

ParallelTimeDirectory::ParallelTimeDirectory(const std::filesystem::path& caseDir,
                                             const std::string& name,
                                             const parallel::Communicator& comm)
    : comm_(comm), name_(name) {
    std::string path;
    onRootThenShare(comm_, [&] {
        writer_ = std::make_unique<TimeDirectoryWriter>(caseDir, name);
        path = writer_->path().string();
    });
    comm_.broadcast(path);
    path_ = path;
}

ParallelTimeDirectory::~ParallelTimeDirectory() = default;

void ParallelTimeDirectory::commit() {
    comm_.barrier(); // every rank's files are closed
    onRootThenShare(comm_, [&] { writer_->commit(); });
}

} // namespace fieldkit::io
