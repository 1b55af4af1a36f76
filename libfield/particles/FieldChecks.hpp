#pragma once
// Preconditions shared by the transfer functions: a field they read or write covers the whole
// grid of the transfer (serial layout) with the expected number of components.
#include <stdexcept>
#include <string>

#include "core/Field.hpp"

namespace fieldkit {

inline void requireWholeGrid(const Field<double>& f, int components, const Grid& grid,
                             const std::string& what) {
    if (f.components() != components)
        throw std::invalid_argument(what + " field has " + std::to_string(f.components()) +
                                    " components, expected " + std::to_string(components));
    if (f.grid().cells() != grid.cells() || !(f.interior() == grid.global()))
        throw std::invalid_argument(what + " field must cover the whole transfer grid");
}

} // namespace fieldkit
