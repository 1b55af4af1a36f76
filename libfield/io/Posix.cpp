#include "io/Posix.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <string>
#include <sys/syscall.h>
#include <unistd.h>

#include "core/Error.hpp"
#include "io/WriteFault.hpp"

namespace fieldkit::io::posix {

void throwErrno(const std::filesystem::path& path, int err, std::string_view what) {
    std::string msg = path.string() + ": ";
    if (!what.empty()) msg.append(what).append(": ");
    throw RunError(msg + std::strerror(err));
}

UniqueFd& UniqueFd::operator=(UniqueFd&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = other.release();
    }
    return *this;
}

UniqueFd::~UniqueFd() {
    if (fd_ >= 0) ::close(fd_);
}

void UniqueFd::close(const std::filesystem::path& path) {
    if (fd_ < 0) return;
    const int fd = release();
    if (::close(fd) != 0 && errno != EINTR) throwErrno(path, errno, "cannot close");
}

UniqueFd open(const std::filesystem::path& path, int flags, unsigned mode) {
    int fd;
    do fd = ::open(path.c_str(), flags | O_CLOEXEC, mode);
    while (fd < 0 && errno == EINTR);
    if (fd < 0) throwErrno(path, errno, "cannot open");
    return UniqueFd(fd);
}

void writeAll(int fd, const std::filesystem::path& path, std::string_view bytes) {
    beforeWrite(path);
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR) continue;
            throwErrno(path, errno);
        }
        bytes.remove_prefix(std::size_t(n));
    }
}

void fsync(int fd, const std::filesystem::path& path) {
    if (::fsync(fd) != 0) throwErrno(path, errno, "cannot fsync");
}

void fsyncPath(const std::filesystem::path& path) {
    UniqueFd fd = open(path, O_RDONLY);
    if (::fsync(fd.get()) != 0 && !(errno == EINVAL && std::filesystem::is_directory(path)))
        throwErrno(path, errno, "cannot fsync");
}

void rename(const std::filesystem::path& from, const std::filesystem::path& to) {
    if (::rename(from.c_str(), to.c_str()) != 0)
        throwErrno(from, errno, "cannot rename to " + to.string());
}

bool exchange(const std::filesystem::path& a, const std::filesystem::path& b) {
#ifdef RENAME_EXCHANGE // glibc >= 2.28 declares renameat2
    const int rc = ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE);
#else
    const int rc = int(::syscall(SYS_renameat2, AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), 1 << 1));
#endif
    if (rc == 0) return true;
    if (errno == EINVAL || errno == ENOSYS || errno == ENOTSUP) return false;
    throwErrno(a, errno, "cannot exchange with " + b.string());
}

} // namespace fieldkit::io::posix
