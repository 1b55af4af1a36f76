#include "io/TimeDirectoryWriter.hpp"

#include <cerrno>
#include <stdexcept>
#include <sys/stat.h>
#include <utility>

#include "io/Posix.hpp"
#include "io/TimeName.hpp"
#include "io/WriteFault.hpp"
#include "parallel/OnRoot.hpp"

namespace fieldkit::io {

namespace fs = std::filesystem;

TimeDirectoryWriter::TimeDirectoryWriter(const fs::path& caseDir, double time, int precision,
                                         const parallel::Communicator& comm)
    : TimeDirectoryWriter(caseDir, timeName(time, precision), comm) {}

TimeDirectoryWriter::TimeDirectoryWriter(const fs::path& caseDir, std::string name,
                                         const parallel::Communicator& comm)
    : caseDir_(caseDir), name_(std::move(name)), target_(caseDir_ / name_), comm_(comm) {
    std::string path;
    parallel::onRootThenShare(comm_, [&] {
        temp_ = std::make_unique<LiveTemporary>(temporaryFor(target_));
        std::error_code ignored;
        fs::remove_all(temp_->path(), ignored); // left by a crashed process that had our pid
        if (::mkdir(temp_->path().c_str(), 0777) != 0)
            posix::throwErrno(temp_->path(), errno, "cannot create directory");
        path = temp_->path().string();
    });
    comm_.broadcast(path);
    path_ = path;
}

TimeDirectoryWriter::~TimeDirectoryWriter() {
    if (committed_ || !temp_) return;
    std::error_code ignored;
    fs::remove_all(temp_->path(), ignored);
}

void TimeDirectoryWriter::commit() {
    if (committed_) throw std::logic_error("TimeDirectoryWriter::commit called twice");
    comm_.barrier(); // every rank's files are closed
    parallel::onRootThenShare(comm_, [&] { commitOnRoot(); });
    committed_ = true;
}

void TimeDirectoryWriter::commitOnRoot() {
    for (const auto& entry : fs::recursive_directory_iterator(path()))
        if (entry.is_regular_file() || entry.is_directory()) posix::fsyncPath(entry.path());
    posix::fsyncPath(path());

    beforeWrite(target_);
    if (!fs::exists(fs::symlink_status(target_))) {
        posix::rename(path(), target_);
    } else if (!posix::exchange(path(), target_)) {
        // No atomic swap on this filesystem: a crash between the two renames loses this time
        // (both versions stay behind as hidden temporaries) but never shows a partial one.
        const LiveTemporary aside(temporaryFor(caseDir_ / (name_ + ".old")));
        posix::rename(target_, aside.path());
        posix::rename(path(), target_);
        posix::rename(aside.path(), path());
    }
    posix::fsyncPath(caseDir_);
    committed_ = true;

    // The temporary now holds the replaced time, if there was one.
    std::error_code ignored;
    fs::remove_all(path(), ignored);
}

} // namespace fieldkit::io
