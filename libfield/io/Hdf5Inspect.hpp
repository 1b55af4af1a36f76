#pragma once
// Where a chunked dataset's bytes lie in its file, as `h5ls -v` would list them: for tests that
// damage stored data on purpose, and for tools that report storage.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace fieldkit::io {

struct StoredChunk {
    std::uint64_t offset = 0; // byte offset in the file
    std::uint64_t size = 0;   // stored (filtered) bytes
};

// InputError naming the file and dataset if it cannot be read or the dataset is not chunked.
std::vector<StoredChunk> storedChunks(const std::filesystem::path& file,
                                      const std::string& dataset);

} // namespace fieldkit::io
