#pragma once
// particles.h5 of a time directory: one dataset per particle quantity, rows are particles.
// Datasets x and v (N, 3), mass (N,), C (N, 3, 3) row-major when the set has the APIC affine
// matrix, alpha (N, 3) when it has circulation; the file attributes and filters of fields.h5.
#include <filesystem>

#include "core/Grid.hpp"
#include "core/ParticleSet.hpp"
#include "io/FileMeta.hpp"

namespace fieldkit::io {

// Positions must be inside the box (wrap them first); RunError naming the file on failure.
void writeParticles(const std::filesystem::path& path, const Grid& grid, const FileMeta& meta,
                    const ParticleSet& particles);

// Checks the grid attributes, every dataset's type and shape, and that every position is inside
// [origin, origin + length); InputError naming the file (and the first bad particle) otherwise.
ParticleSet readParticles(const std::filesystem::path& path, const Grid& grid);
ParticleSet readParticles(const std::filesystem::path& path, const Grid& grid, FileMeta& meta);

} // namespace fieldkit::io
