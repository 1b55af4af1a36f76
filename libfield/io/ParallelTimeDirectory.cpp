#include "io/ParallelTimeDirectory.hpp"

#include "parallel/OnRoot.hpp"

namespace fieldkit::io {

using parallel::onRootThenShare;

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
