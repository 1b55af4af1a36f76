#pragma once
// Thin POSIX helpers for the io module (not for solvers): an owning file descriptor, whole
// writes that pass the write-fault hook, fsync of files and directories, and RunErrors that
// name the path and strerror.
#include <filesystem>
#include <string_view>

namespace fieldkit::io::posix {

// "<path>: <what>: <strerror(err)>", or "<path>: <strerror(err)>" without `what`.
[[noreturn]] void throwErrno(const std::filesystem::path& path, int err,
                             std::string_view what = {});

class UniqueFd {
public:
    UniqueFd() = default;
    explicit UniqueFd(int fd) : fd_(fd) {}
    UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
    UniqueFd& operator=(UniqueFd&& other) noexcept;
    UniqueFd(const UniqueFd&) = delete;
    UniqueFd& operator=(const UniqueFd&) = delete;
    ~UniqueFd();

    int get() const { return fd_; }
    int release() {
        const int fd = fd_;
        fd_ = -1;
        return fd;
    }
    // Closes now and reports a failed close (it can carry a deferred write error).
    void close(const std::filesystem::path& path);

private:
    int fd_ = -1;
};

UniqueFd open(const std::filesystem::path& path, int flags, unsigned mode = 0666);
// Writes all of `bytes` (one counted write for the fault hook), retrying short writes.
void writeAll(int fd, const std::filesystem::path& path, std::string_view bytes);
void fsync(int fd, const std::filesystem::path& path);
// fsyncs a file or directory by path; directories that cannot be fsynced (EINVAL) are skipped.
void fsyncPath(const std::filesystem::path& path);
void rename(const std::filesystem::path& from, const std::filesystem::path& to);
// Swaps two existing paths atomically; returns false where the filesystem cannot (NFS, Lustre).
bool exchange(const std::filesystem::path& a, const std::filesystem::path& b);

} // namespace fieldkit::io::posix
