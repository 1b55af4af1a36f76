#include "io/AtomicFile.hpp"

#include <fcntl.h>
#include <unistd.h>

#include "io/Posix.hpp"
#include "io/Temporaries.hpp"

namespace fieldkit::io {

void atomicWriteFile(const std::filesystem::path& path, std::string_view contents) {
    const LiveTemporary temp(temporaryFor(path));
    try {
        posix::UniqueFd fd = posix::open(temp.path(), O_WRONLY | O_CREAT | O_TRUNC);
        posix::writeAll(fd.get(), temp.path(), contents);
        posix::fsync(fd.get(), temp.path());
        fd.close(temp.path());
        posix::rename(temp.path(), path);
    } catch (...) {
        ::unlink(temp.path().c_str());
        throw;
    }
    const std::filesystem::path dir = path.parent_path();
    posix::fsyncPath(dir.empty() ? std::filesystem::path(".") : dir);
}

} // namespace fieldkit::io
