#pragma once
// OpenFOAM's time directory names: the shortest decimal that identifies a time at a given number
// of significant digits, as printf's %.*g writes it (0.1 -> "0.1", 1e-05 -> "1e-05").
#include <string>

namespace fieldkit::io {

// Throws std::invalid_argument for a non-finite time or precision < 1. -0 is named "0".
std::string timeName(double t, int precision = 6);

} // namespace fieldkit::io
