#include "spectral/Wisdom.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <sstream>
#include <vector>

#include "core/Error.hpp"
#include "spectral/Fftw.hpp"

namespace fieldkit::fftw {

namespace {
[[noreturn]] void fail(const std::filesystem::path& file, const char* what) {
    throw RunError("wisdom file " + printable(file.string()) + ": " + what + ": " +
                   std::strerror(errno));
}

// Closes a POSIX descriptor on every exit path.
struct Descriptor {
    int fd = -1;
    ~Descriptor() {
        if (fd >= 0) ::close(fd);
    }
};

void writeAll(int fd, std::string_view text, const std::filesystem::path& file) {
    while (!text.empty()) {
        const ssize_t n = ::write(fd, text.data(), text.size());
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) fail(file, "write failed");
        text.remove_prefix(std::size_t(n));
    }
}
// FFTW exports its entries in hash-table order, which changes across an import; the same set
// of lines is the same wisdom.
std::vector<std::string_view> sortedLines(std::string_view text) {
    std::vector<std::string_view> lines;
    while (!text.empty()) {
        const std::size_t end = std::min(text.find('\n'), text.size());
        lines.push_back(text.substr(0, end));
        text.remove_prefix(std::min(end + 1, text.size()));
    }
    std::sort(lines.begin(), lines.end());
    return lines;
}
} // namespace

std::optional<std::string> importWisdomFile(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return std::nullopt;
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError("wisdom file " + printable(file.string()) + ": cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    if (fftw_import_wisdom_from_string(s.c_str()) == 0)
        throw InputError("wisdom file " + printable(file.string()) +
                         ": not FFTW wisdom (delete it to plan afresh)");
    return s;
}

void exportWisdomFile(const std::filesystem::path& file,
                      const std::optional<std::string>& previous) {
    const std::unique_ptr<char, decltype(&std::free)> text(fftw_export_wisdom_to_string(),
                                                           &std::free);
    if (!text) throw RunError("wisdom file " + printable(file.string()) + ": export failed");
    if (previous && sortedLines(*previous) == sortedLines(text.get())) return; // unchanged
    writeFileAtomically(file, text.get());
}

void writeFileAtomically(const std::filesystem::path& file, std::string_view text) {
    const std::filesystem::path folder =
        file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
    std::string tmp = (folder / (file.filename().string() + ".tmp.XXXXXX")).string();
    Descriptor out{::mkstemp(tmp.data())};
    if (out.fd < 0) fail(file, "cannot create a temporary file");
    try {
        if (::fchmod(out.fd, 0644) != 0) fail(file, "chmod failed"); // mkstemp makes it 0600
        writeAll(out.fd, text, file);
        if (::fsync(out.fd) != 0) fail(file, "fsync failed");
        const int fd = out.fd;
        out.fd = -1;
        if (::close(fd) != 0) fail(file, "close failed");
        if (std::rename(tmp.c_str(), file.c_str()) != 0) fail(file, "rename failed");
    } catch (...) {
        ::unlink(tmp.c_str());
        throw;
    }
    // The rename is durable only once the folder entry is on disk.
    Descriptor dir{::open(folder.c_str(), O_RDONLY | O_DIRECTORY)};
    if (dir.fd >= 0) ::fsync(dir.fd);
}

} // namespace fieldkit::fftw
