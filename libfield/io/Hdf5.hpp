#pragma once
// Internal to libfield/io (includes hdf5.h; not for solvers): RAII handles, HDF5 errors turned
// into exceptions naming file and object, and the conventions shared by fields.h5 and
// particles.h5: v1.10 format, the grid attributes, chunking and filters.
//
// Files are serial (default driver) for now. The shape is the MPI-IO one: datasets have the
// global shape and each process selects its own hyperslab (the Grid's local() box), so a
// collective z-slab write needs only an mpio file access list (made in fileAccess(), Hdf5.cpp)
// and a collective transfer list (passed in write() and read()).
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "core/Grid.hpp"
#include "io/FileMeta.hpp"

namespace fieldkit::io::h5 {

class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
    Handle(Handle&& other) noexcept
        : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
    Handle& operator=(Handle&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, H5I_INVALID_HID);
            closer_ = other.closer_;
        }
        return *this;
    }
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    ~Handle() { reset(); }

    hid_t get() const { return id_; }
    // Closes now and returns HDF5's status (a file close flushes, so it can fail).
    herr_t close() {
        const herr_t status = id_ >= 0 ? closer_(id_) : 0;
        id_ = H5I_INVALID_HID;
        return status;
    }

private:
    void reset() {
        if (id_ >= 0) closer_(id_);
        id_ = H5I_INVALID_HID;
    }
    hid_t id_ = H5I_INVALID_HID;
    Closer closer_ = nullptr;
};

// Which file a failure belongs to, and how to report it: a file being read is user input
// (InputError), a file being written fails at run time (RunError).
struct Context {
    std::string file;
    bool reading = false;
    // Throws "<file>: <what> (<innermost HDF5 error message>)".
    [[noreturn]] void fail(const std::string& what) const;
};

// The most specific message on HDF5's error stack, which is then cleared.
std::string takeErrorMessage();
// An id or status from HDF5, or ctx.fail(what) for a failure.
Handle checked(hid_t id, Handle::Closer closer, const Context& ctx, const std::string& what);
void checked(herr_t status, const Context& ctx, const std::string& what);
// "float64", "uint8", "string": for messages.
std::string typeName(hid_t type);

using Dims = std::vector<hsize_t>;
inline constexpr hsize_t anyExtent = std::numeric_limits<hsize_t>::max(); // "N" in an expectation
std::string toString(const Dims& dims);

// The stored element type of a field and its native memory type.
struct ElementType {
    hid_t file;
    hid_t memory;
    H5T_class_t typeClass;
    std::size_t size;
    const char* name;
};
template <class T>
ElementType elementType();
template <>
ElementType elementType<double>();
template <>
ElementType elementType<float>();
template <>
ElementType elementType<std::uint8_t>();

Handle createFile(const std::filesystem::path& path);
// Checks the path names an HDF5 file (signature at offset 0) before libhdf5 parses it.
Handle openFile(const std::filesystem::path& path);
// The same file opened to add datasets (read-write).
Handle openFileForWriting(const std::filesystem::path& path);

void writeMeta(hid_t file, const Context& ctx, const Grid& grid, const FileMeta& meta);
// Reads time, step and solver, and checks cells, origin and spacing against `expected`.
FileMeta readMeta(hid_t file, const Context& ctx, const Grid& expected);

// Attributes on an object (the file's root group here). Writing an existing name is a
// std::invalid_argument; reading checks class and element count.
void writeAttribute(hid_t obj, const Context& ctx, const std::string& name, hid_t fileType,
                    hid_t memType, const Dims& dims, const void* data);
void writeStringAttribute(hid_t obj, const Context& ctx, const std::string& name,
                          const std::string& value);
bool hasAttribute(hid_t obj, const Context& ctx, const std::string& name);
// `count` 0 accepts any length; 1 also accepts a scalar dataspace.
std::vector<double> readDoubles(hid_t obj, const Context& ctx, const std::string& name,
                                std::size_t count);
std::vector<std::int64_t> readInt64s(hid_t obj, const Context& ctx, const std::string& name,
                                     std::size_t count);
std::vector<std::uint64_t> readUInt64s(hid_t obj, const Context& ctx, const std::string& name,
                                       std::size_t count);
std::string readString(hid_t obj, const Context& ctx, const std::string& name,
                       bool readVariableLength = true);

// Dataset names are plain link names in the root group.
void checkName(const std::string& name);
// Chunk of at most chunkBytes, whole trailing axes first (a few z-planes of a field).
Dims chunkShape(const Dims& dims, std::size_t elementSize);
// Chunked, shuffle + deflate + Fletcher32, no timestamps. `extendible` makes axis 0 unlimited
// (particle counts, including 0).
Handle createDataset(hid_t file, const Context& ctx, const std::string& name,
                     const ElementType& type, const Dims& dims, bool extendible = false);
// Opens a dataset and checks its type and shape (anyExtent matches any size on that axis).
Handle openDataset(hid_t file, const Context& ctx, const std::string& name, const ElementType& type,
                   const Dims& expected);
Dims datasetDims(hid_t dataset);
bool hasDataset(hid_t file, const Context& ctx, const std::string& name);
std::vector<std::string> datasetNames(hid_t file, const Context& ctx);

// A dataspace of `dims` with the block [start, start + count) selected.
Handle selectBlock(const Dims& dims, const Dims& start, const Dims& count);
// Counted by the write-fault hook.
void write(hid_t dataset, const Context& ctx, const std::string& name, hid_t memType,
           hid_t memSpace, hid_t fileSpace, const void* data);
void read(hid_t dataset, const Context& ctx, const std::string& name, hid_t memType, hid_t memSpace,
          hid_t fileSpace, void* data);

} // namespace fieldkit::io::h5
