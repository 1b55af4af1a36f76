#pragma once
// VTK/<case>.pvd, the collection ParaView opens as one time series: one DataSet per converted
// file, the grid as part 0 and the particles as part 1. VTK 9.1 has no writer for it; it is a
// few lines of XML, rebuilt from the files in VTK/ so that conversions of different times
// accumulate.
#include <filesystem>
#include <string>
#include <vector>

namespace fieldkit {

struct PvdEntry {
    double time = 0;
    int part = 0;
    std::string file; // relative to the .pvd
};

// The toVTK files of case `caseName` in `vtkDir` (named as vtkGridFileName and
// vtkParticleFileName say), sorted by time and part.
std::vector<PvdEntry> listVtkFiles(const std::filesystem::path& vtkDir,
                                   const std::string& caseName);

std::string pvdText(const std::vector<PvdEntry>& entries);

// Rewrites <vtkDir>/<caseName>.pvd atomically from listVtkFiles; returns its path.
std::filesystem::path writePvdIndex(const std::filesystem::path& vtkDir,
                                    const std::string& caseName);

} // namespace fieldkit
