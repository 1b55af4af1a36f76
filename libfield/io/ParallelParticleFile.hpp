#pragma once
// particles.h5 written collectively: the datasets, shapes, attributes and filters of
// io::writeParticles, each rank writing its particles as the rows [offset, offset + n) where
// offset is the exclusive scan of the ranks' counts. Particle order in the file is rank order
// (rank 0's particles first), each rank's in its own order. io::readParticles reads the file
// unchanged. With the serial stand-in it is exactly writeParticles.
#include <filesystem>

#include "core/Grid.hpp"
#include "core/ParticleSet.hpp"
#include "io/FileMeta.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"

namespace fieldkit::io {

// Collective. Every rank's set must have the same optional arrays (C, alpha).
void writeParticlesCollective(const std::filesystem::path& path, const Grid& grid,
                              const FileMeta& meta, const ParticleSet& particles,
                              const parallel::Communicator& comm);

// The particles of a particles.h5 (written by any number of ranks, or serially) that lie in
// this rank's slab (SlabDecomposition::ownerOf), in file order: restarts on another rank count.
// Every rank reads the whole file (the readParticles checks and errors), so memory holds all
// particles once per rank while reading.
ParticleSet readParticlesOfSlab(const std::filesystem::path& path, const Grid& grid,
                                const parallel::SlabDecomposition& slabs, FileMeta& meta);

} // namespace fieldkit::io
