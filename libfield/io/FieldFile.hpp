#pragma once
// fields.h5 of a time directory: one dataset per field, interior cells only, with the grid and
// run attributes that let a restart check it reads the grid it wrote.
//
// Layout (h5ls, h5dump and h5py read it as is): file attributes time (float64), step (int64),
// cells (int32[3], x y z), origin and spacing (float64[3], x y z), solver (string). A
// one-component field is a dataset (nz, ny, nx); an n-component one (nz, ny, nx, n), the usual
// layout of tools; writeComponentMajor keeps the memory order (n, nz, ny, nx), e.g. for LBM
// populations. Every dataset is chunked and filtered (shuffle, deflate, Fletcher32) so that a
// damaged byte is an InputError on reading, never data.
//
// One writer for one rank and for many: on the ranks of a slab-decomposed run (a parallel
// communicator) the file is written collectively with the MPI-IO driver of parallel HDF5, every
// rank passing its slab Field and writing its hyperslab of the same global datasets (parallel
// HDF5 1.10 applies filters only in collective transfers, so every write is collective); the
// file is the same in content. With Communicator::serial() no MPI call is made. Reading needs
// no communicator: FieldFileReader::read into a slab Field (a Field on
// SlabDecomposition::localGrid()) reads just that slab, so a file written by any number of
// ranks is read back on any other number.
#include <concepts>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/Field.hpp"
#include "core/Grid.hpp"
#include "io/FileMeta.hpp"
#include "parallel/Communicator.hpp"

namespace fieldkit::io {

class FieldFileWriter {
public:
    // Creates (truncates) `path` and writes the file attributes; collective when comm is
    // parallel, as is every call below (attributes with the same value on every rank). The
    // file is written in place: put it under a TimeDirectoryWriter's path() to get an
    // all-or-nothing time directory. `grid` is this rank's grid (serially the whole grid; on
    // ranks its local box the rank's slab of whole z-planes). Failures throw RunError naming the
    // file (and dataset), as do all writes below.
    FieldFileWriter(const std::filesystem::path& path, const Grid& grid, const FileMeta& meta,
                    const parallel::Communicator& comm = parallel::Communicator::serial());
    // Opens an existing fields.h5 of `grid` to add datasets (function objects' derived fields);
    // a dataset written under a name the file has replaces it. Collective when comm is parallel.
    static FieldFileWriter
    append(const std::filesystem::path& path, const Grid& grid,
           const parallel::Communicator& comm = parallel::Communicator::serial());
    ~FieldFileWriter(); // closes if close() was not called, ignoring errors
    FieldFileWriter(FieldFileWriter&&) noexcept;
    FieldFileWriter& operator=(FieldFileWriter&&) noexcept;

    // The field's interior cells (ghosts are not written): the whole grid's, or this rank's
    // slab. Its grid must be the file's.
    void write(const std::string& name, const Field<double>& field);
    void write(const std::string& name, const Field<float>& field);
    void write(const std::string& name, const Field<std::uint8_t>& field); // e.g. a solid mask
    void writeComponentMajor(const std::string& name, const Field<double>& field);
    void writeComponentMajor(const std::string& name, const Field<float>& field);

    // Extra file attributes; a name already written is a std::invalid_argument.
    void writeAttribute(const std::string& name, double value);
    void writeAttribute(const std::string& name, std::int64_t value);
    void writeAttribute(const std::string& name, const std::string& value);
    void writeAttribute(const std::string& name, const std::vector<double>& values);
    void writeAttribute(const std::string& name, const std::vector<std::uint64_t>& values);
    template <std::integral I>
    requires(!std::same_as<I, bool> &&
             !std::same_as<I, std::int64_t>) void writeAttribute(const std::string& name, I value) {
        writeAttribute(name, std::int64_t(value));
    }

    // Flushes everything to the file and closes it.
    void close();
    const std::filesystem::path& path() const;

private:
    FieldFileWriter();
    struct Impl;
    template <class T>
    void writeField(const std::string& name, const Field<T>& field, bool componentMajor);
    std::unique_ptr<Impl> impl_;
};

// What a dataset holds, as stored: for tools that describe a file (the XDMF index).
struct DatasetInfo {
    enum class Class { floating, integer, other };
    std::vector<std::uint64_t> dims; // slowest axis first, as h5ls prints them
    Class typeClass = Class::other;
    std::size_t elementSize = 0; // bytes
};

class FieldFileReader {
public:
    // Checks that `path` is an HDF5 file and that its cells, origin and spacing are those of
    // `expected`; InputError naming the file otherwise. All reads below throw InputError naming
    // the file and dataset for a missing dataset, a wrong type or shape, or damaged data.
    FieldFileReader(const std::filesystem::path& path, const Grid& expected);
    ~FieldFileReader();
    FieldFileReader(FieldFileReader&&) noexcept;
    FieldFileReader& operator=(FieldFileReader&&) noexcept;

    const FileMeta& meta() const;
    const std::filesystem::path& path() const;
    bool has(const std::string& name) const;
    std::vector<std::string> datasets() const; // sorted by name
    DatasetInfo info(const std::string& name) const;

    // Fills the interior of `out` (its components give the expected shape; ghosts untouched).
    // After an exception the interior of `out` is unspecified.
    void read(const std::string& name, Field<double>& out) const;
    void read(const std::string& name, Field<float>& out) const;
    void read(const std::string& name, Field<std::uint8_t>& out) const;
    void readComponentMajor(const std::string& name, Field<double>& out) const;
    void readComponentMajor(const std::string& name, Field<float>& out) const;

    bool hasAttribute(const std::string& name) const;
    void readAttribute(const std::string& name, double& out) const;
    void readAttribute(const std::string& name, std::int64_t& out) const;
    void readAttribute(const std::string& name, std::string& out) const;
    void readAttribute(const std::string& name, std::vector<double>& out) const;
    void readAttribute(const std::string& name, std::vector<std::uint64_t>& out) const;
    template <class T>
    T attribute(const std::string& name) const {
        T value{};
        readAttribute(name, value);
        return value;
    }

private:
    struct Impl;
    template <class T>
    void readField(const std::string& name, Field<T>& out, bool componentMajor) const;
    std::unique_ptr<Impl> impl_;
};

} // namespace fieldkit::io
