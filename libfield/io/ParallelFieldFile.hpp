#pragma once
// fields.h5 written collectively by the ranks of a slab-decomposed run (MPI-IO driver of
// parallel HDF5): every rank passes its slab Field and writes its hyperslab of the same global
// datasets, with the names, shapes (nz, ny, nx[, n]) or (n, nz, ny, nx), attributes, chunks and
// filters (shuffle, deflate, Fletcher32) of the serial FieldFileWriter. Parallel HDF5 1.10
// applies filters only in collective transfers, so every write here is collective. The file is
// the serial writer's file in content: io::FieldFileReader and the utilities read it unchanged.
//
// Reading needs no parallel type: FieldFileReader::read into a slab Field (a Field on
// SlabDecomposition::localGrid()) reads just that slab, so any file, written by any number of
// ranks, is read back on any other number of ranks.
//
// With the serial stand-in communicator this is exactly FieldFileWriter (no MPI call).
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

class ParallelFieldFileWriter {
public:
    // Collective: creates (truncates) `path`, one file for all ranks, and writes the file
    // attributes. `grid` is this rank's grid (its local box the rank's slab of whole z-planes).
    // Failures throw RunError naming the file (and dataset) on the ranks where HDF5 failed.
    ParallelFieldFileWriter(const std::filesystem::path& path, const Grid& grid,
                            const FileMeta& meta, const parallel::Communicator& comm);
    ~ParallelFieldFileWriter();
    ParallelFieldFileWriter(ParallelFieldFileWriter&&) noexcept;
    ParallelFieldFileWriter& operator=(ParallelFieldFileWriter&&) noexcept;

    // Collective: each rank's field interior (its slab) into the global dataset.
    void write(const std::string& name, const Field<double>& field);
    void write(const std::string& name, const Field<float>& field);
    void write(const std::string& name, const Field<std::uint8_t>& field);
    void writeComponentMajor(const std::string& name, const Field<double>& field);
    void writeComponentMajor(const std::string& name, const Field<float>& field);

    // Collective, with the same value on every rank.
    void writeAttribute(const std::string& name, double value);
    void writeAttribute(const std::string& name, std::int64_t value);
    void writeAttribute(const std::string& name, const std::string& value);
    void writeAttribute(const std::string& name, const std::vector<double>& values);
    void writeAttribute(const std::string& name, const std::vector<std::uint64_t>& values);

    // Collective: flushes and closes the file.
    void close();
    const std::filesystem::path& path() const;

private:
    struct Impl;
    template <class T>
    void writeField(const std::string& name, const Field<T>& field, bool componentMajor);
    std::unique_ptr<Impl> impl_;
};

} // namespace fieldkit::io
