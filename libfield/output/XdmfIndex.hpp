#pragma once
// The XDMF index <case>.xmf in the case root, so that ParaView opens a case (running or not)
// directly: a temporal collection with, for each time, the cell-centred fields its fields.h5
// holds on a 3DCoRectMesh. VTK 9.1 has no writer for it; it is a few lines of XML.
#include <filesystem>

#include "core/Grid.hpp"

namespace fieldkit {

// Rewrites <caseDir>/<case name>.xmf atomically from the current time directories.
void writeXdmfIndex(const std::filesystem::path& caseDir, const Grid& grid);

std::filesystem::path xdmfIndexPath(const std::filesystem::path& caseDir);

} // namespace fieldkit
