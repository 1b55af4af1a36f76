#pragma once
// particles.h5 of a time directory: one dataset per particle quantity, rows are particles.
// Datasets x and v (N, 3), mass (N,), C (N, 3, 3) row-major when the set has the APIC affine
// matrix, alpha (N, 3) when it has circulation; the file attributes and filters of fields.h5.
//
// One file type for one rank and for many: with a parallel communicator the file is written
// collectively (MPI-IO), each rank writing its particles as the rows [offset, offset + n) where
// offset is the exclusive scan of the ranks' counts, so the particle order in the file is rank
// order (rank 0's first), each rank's in its own order. With Communicator::serial() no MPI
// call is made. A file written by any number of ranks is read by any other number.
#include <filesystem>

#include "core/Grid.hpp"
#include "core/ParticleSet.hpp"
#include "io/FileMeta.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"

namespace fieldkit::io {

// Positions must be inside the box (wrap them first); RunError naming the file on failure.
// Collective when comm is parallel; every rank's set must have the same optional arrays.
void writeParticles(const std::filesystem::path& path, const Grid& grid, const FileMeta& meta,
                    const ParticleSet& particles,
                    const parallel::Communicator& comm = parallel::Communicator::serial());

// Checks the grid attributes, every dataset's type and shape, and that every position is inside
// [origin, origin + length); InputError naming the file (and the first bad particle) otherwise.
ParticleSet readParticles(const std::filesystem::path& path, const Grid& grid);
ParticleSet readParticles(const std::filesystem::path& path, const Grid& grid, FileMeta& meta);
// The particles that lie in this rank's slab (SlabDecomposition::ownerOf), in file order (all
// of them on one rank): restarts on another rank count. Every rank reads the whole file (the
// checks and errors above), so memory holds all particles once per rank while reading.
ParticleSet readParticles(const std::filesystem::path& path, const Grid& grid,
                          const parallel::SlabDecomposition& slabs, FileMeta& meta);

} // namespace fieldkit::io
