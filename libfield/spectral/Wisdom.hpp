#pragma once
// FFTW wisdom kept in a file, so that a restarted run plans exactly the transforms of the first
// run (FFTW_MEASURE otherwise picks by timing, and a different plan rounds differently).
// Callers hold fftw::plannerLock().
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace fieldkit::fftw {

// Imports the wisdom of the file and returns its text; nullopt when the file does not exist.
// Throws InputError when the file cannot be read or is not FFTW wisdom.
std::optional<std::string> importWisdomFile(const std::filesystem::path& file);

// Writes FFTW's current wisdom to the file when it differs from `previous` (the text imported
// before planning, nullopt if there was none).
void exportWisdomFile(const std::filesystem::path& file,
                      const std::optional<std::string>& previous);

// Replaces the file's content atomically: a temporary file in the same folder is written,
// fsync'd and renamed over it, then the folder is fsync'd. Throws RunError on failure.
void writeFileAtomically(const std::filesystem::path& file, std::string_view text);

} // namespace fieldkit::fftw
