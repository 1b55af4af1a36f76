#include "output/GridDataset.hpp"

#include <type_traits>

#include "core/Error.hpp"

namespace fieldkit {

namespace {

bool isGrid(const io::DatasetInfo& info, std::size_t first, const Grid& grid) {
    const auto& d = info.dims;
    return d[first] == std::uint64_t(grid.cells(2)) &&
           d[first + 1] == std::uint64_t(grid.cells(1)) &&
           d[first + 2] == std::uint64_t(grid.cells(0));
}

template <class T>
AnyField readAs(const io::FieldFileReader& file, const std::string& name, const Grid& grid,
                const GridDatasetShape& shape) {
    Field<T> field(grid, shape.components, 0, name);
    if (shape.layout == DatasetLayout::componentMajor) {
        if constexpr (std::is_same_v<T, std::uint8_t>)
            throw InputError(file.path().string() + ": dataset '" + name +
                             "': component-major uint8 datasets are not supported");
        else
            file.readComponentMajor(name, field);
    } else {
        file.read(name, field);
    }
    return field;
}

} // namespace

std::optional<GridDatasetShape> gridDatasetShape(const io::DatasetInfo& info, const Grid& grid) {
    const auto& d = info.dims;
    if (d.size() == 3 && isGrid(info, 0, grid))
        return GridDatasetShape{1, DatasetLayout::pointMajor};
    if (d.size() != 4) return std::nullopt;
    if (isGrid(info, 0, grid) && d[3] > 0)
        return GridDatasetShape{int(d[3]), DatasetLayout::pointMajor};
    if (isGrid(info, 1, grid) && d[0] > 0)
        return GridDatasetShape{int(d[0]), DatasetLayout::componentMajor};
    return std::nullopt;
}

AnyField readGridDataset(const io::FieldFileReader& file, const std::string& name,
                         const Grid& grid) {
    const io::DatasetInfo info = file.info(name);
    const auto shape = gridDatasetShape(info, grid);
    if (!shape)
        throw InputError(file.path().string() + ": dataset '" + name +
                         "' is not a grid field; expected (nz, ny, nx), (nz, ny, nx, n) or "
                         "(n, nz, ny, nx) for cells " +
                         std::to_string(grid.cells(0)) + " " + std::to_string(grid.cells(1)) + " " +
                         std::to_string(grid.cells(2)));
    using C = io::DatasetInfo::Class;
    if (info.typeClass == C::floating && info.elementSize == 8)
        return readAs<double>(file, name, grid, *shape);
    if (info.typeClass == C::floating && info.elementSize == 4)
        return readAs<float>(file, name, grid, *shape);
    if (info.typeClass == C::integer && info.elementSize == 1)
        return readAs<std::uint8_t>(file, name, grid, *shape);
    throw InputError(file.path().string() + ": dataset '" + name +
                     "': element type not supported; expected float64, float32 or uint8");
}

int componentsOf(const AnyField& field) {
    return std::visit([](const auto& f) { return f.components(); }, field);
}

double valueAt(const AnyField& field, int i, int j, int k, int c) {
    return std::visit([&](const auto& f) { return double(f(i, j, k, c)); }, field);
}

} // namespace fieldkit
