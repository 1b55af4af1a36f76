#pragma once
// toVTK's writers: VTK XML ImageData (.vti) for grid fields, as cell data, and PolyData (.vtp)
// for particles, as point data on one vertex per particle; appended raw binary, zlib
// compressed, written through the VTK library and put into place atomically. Each file also
// carries its time as the field-data array TimeValue, which ParaView reads.
#include <filesystem>
#include <string>
#include <vector>

#include "core/Grid.hpp"
#include "core/ParticleSet.hpp"
#include "output/GridDataset.hpp"

namespace fieldkit {

struct NamedField {
    std::string name;
    const AnyField* field = nullptr;
};

// The cells of `grid` (an image of nx+1, ny+1, nz+1 points, origin and spacing as the grid's)
// with each field as a cell-data array of its components and stored type. RunError naming the
// file when VTK or the write fails.
void writeVtkImageData(const std::filesystem::path& file, const Grid& grid, double time,
                       const std::vector<NamedField>& fields);

// One vertex per particle at x, with point data v, mass and, where the set has them, C (9
// components, row-major) and alpha.
void writeVtkParticles(const std::filesystem::path& file, const ParticleSet& particles,
                       double time);

// The names toVTK gives its files in VTK/: <case>_<time>.vti and <case>_particles_<time>.vtp.
std::string vtkGridFileName(const std::string& caseName, const std::string& timeName);
std::string vtkParticleFileName(const std::string& caseName, const std::string& timeName);

} // namespace fieldkit
