#include "io/Temporaries.hpp"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <limits>
#include <mutex>
#include <set>
#include <signal.h>
#include <unistd.h>

namespace fieldkit::io {

namespace {

constexpr std::string_view marker = ".tmp.";

std::mutex liveMutex;
std::multiset<std::filesystem::path>& livePaths() {
    static std::multiset<std::filesystem::path> paths;
    return paths;
}

bool processAlive(long pid) { return ::kill(pid_t(pid), 0) == 0 || errno != ESRCH; }

// One spelling per file, however the caller named it (relative, through a symlinked case dir).
std::filesystem::path key(const std::filesystem::path& p) {
    std::error_code ec;
    std::filesystem::path k = std::filesystem::weakly_canonical(p, ec);
    return ec ? std::filesystem::absolute(p).lexically_normal() : k;
}

} // namespace

std::filesystem::path temporaryFor(const std::filesystem::path& target) {
    std::filesystem::path dir = target.parent_path();
    std::string hidden = ".";
    hidden.append(target.filename().string()).append(marker).append(std::to_string(::getpid()));
    return dir.empty() ? std::filesystem::path(hidden) : dir / hidden;
}

std::optional<TemporaryName> parseTemporary(std::string_view fileName) {
    if (fileName.size() < 2 || fileName[0] != '.') return std::nullopt;
    const std::size_t at = fileName.rfind(marker);
    if (at == std::string_view::npos || at < 2) return std::nullopt;
    const std::string_view digits = fileName.substr(at + marker.size());
    if (digits.empty() ||
        !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return std::nullopt;
    TemporaryName t;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), t.pid);
    if (ec != std::errc() || end != digits.data() + digits.size() || t.pid <= 0 ||
        t.pid > std::numeric_limits<pid_t>::max())
        return std::nullopt;
    t.name = std::string(fileName.substr(1, at - 1));
    return t;
}

bool isStaleTemporary(const std::filesystem::path& path) {
    const auto t = parseTemporary(path.filename().string());
    if (!t) return false;
    if (t->pid != ::getpid()) return !processAlive(t->pid);
    std::lock_guard lock(liveMutex);
    return livePaths().count(key(path)) == 0;
}

LiveTemporary::LiveTemporary(std::filesystem::path path)
    : path_(std::move(path)), key_(key(path_)) {
    std::lock_guard lock(liveMutex);
    livePaths().insert(key_);
}

LiveTemporary::~LiveTemporary() {
    std::lock_guard lock(liveMutex);
    auto& paths = livePaths();
    if (auto it = paths.find(key_); it != paths.end()) paths.erase(it);
}

} // namespace fieldkit::io
