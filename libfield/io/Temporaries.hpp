#pragma once
// Hidden temporaries `.<name>.tmp.<pid>` that writes go to before their rename into place: their
// naming, their recognition, and a registry of those this process is writing now, so that a
// clean-up of stale ones never removes a live one.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace fieldkit::io {

// The hidden sibling `<dir>/.<name>.tmp.<pid>` of `<dir>/<name>`.
std::filesystem::path temporaryFor(const std::filesystem::path& target);

struct TemporaryName {
    std::string name; // the target's file name
    long pid = 0;     // the process that wrote it
};
std::optional<TemporaryName> parseTemporary(std::string_view fileName);

// True for a temporary no live writer owns: its process is gone, or it is this process's and no
// object here holds it (a process started with a crashed one's pid, common in containers).
bool isStaleTemporary(const std::filesystem::path& path);

// Marks a temporary as being written by this process while the object lives.
class LiveTemporary {
public:
    explicit LiveTemporary(std::filesystem::path path);
    ~LiveTemporary();
    LiveTemporary(const LiveTemporary&) = delete;
    LiveTemporary& operator=(const LiveTemporary&) = delete;

    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
    std::filesystem::path key_; // the registry's spelling, fixed at construction
};

} // namespace fieldkit::io
