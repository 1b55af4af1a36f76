#pragma once
// Whole-file replacement for small files (CSV rewrites, XDMF index, wisdom): readers see either
// the old or the new contents, never a mix, even across a crash.
#include <filesystem>
#include <string_view>

namespace fieldkit::io {

// Writes a hidden temporary in the same directory, fsyncs it, renames it over `path` and fsyncs
// the directory. Throws RunError naming the path and strerror; the temporary is removed then.
void atomicWriteFile(const std::filesystem::path& path, std::string_view contents);

} // namespace fieldkit::io
