#pragma once
// The grid fields a fields.h5 holds, whatever the solver: one-component datasets (nz, ny, nx),
// point-major ones (nz, ny, nx, n) and component-major ones (n, nz, ny, nx) such as the LBM
// populations, stored as float64, float32 or uint8. For the tools that convert or describe any
// case (toVTK, plotSlice, the XDMF index) without knowing which solver wrote it.
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "core/Field.hpp"
#include "core/Grid.hpp"
#include "io/FieldFile.hpp"

namespace fieldkit {

enum class DatasetLayout { pointMajor, componentMajor };

struct GridDatasetShape {
    int components = 1;
    DatasetLayout layout = DatasetLayout::pointMajor;
};

// How a dataset lies on the grid, or nothing when it is not a grid field. A shape that reads
// both ways (n = nz = ny = nx) is taken as point-major, the usual layout.
std::optional<GridDatasetShape> gridDatasetShape(const io::DatasetInfo& info, const Grid& grid);

// A grid field in its stored element type, components outermost in memory as every Field.
using AnyField = std::variant<Field<double>, Field<float>, Field<std::uint8_t>>;

// Reads dataset `name` in its stored type; InputError naming the file and dataset when it is not
// a grid field or not float64, float32 or uint8.
AnyField readGridDataset(const io::FieldFileReader& file, const std::string& name,
                         const Grid& grid);

int componentsOf(const AnyField& field);
// Component c of cell (i, j, k) as a double, whatever the stored type.
double valueAt(const AnyField& field, int i, int j, int k, int c);

} // namespace fieldkit
