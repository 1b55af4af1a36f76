#include "core/Grid.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace fieldkit {

std::string_view toString(BoundaryKind kind) {
    switch (kind) {
    case BoundaryKind::periodic: return "periodic";
    case BoundaryKind::wall: return "wall";
    case BoundaryKind::movingWall: return "movingWall";
    case BoundaryKind::inlet: return "inlet";
    case BoundaryKind::outlet: return "outlet";
    }
    return "unknown";
}

Grid::Grid(Index3 cells, const Vec3& origin, const Vec3& length,
           const std::array<FaceCondition, 6>& faces)
    : cells_(cells), origin_(origin), length_(length), faces_(faces) {
    for (int a = 0; a < 3; ++a) {
        if (cells_[a] < 1) throw std::invalid_argument("Grid: cell counts must be >= 1");
        if (!(length_[a] > 0)) throw std::invalid_argument("Grid: lengths must be > 0");
        spacing_[a] = length_[a] / cells_[a];
        const bool lower = faces_[2 * a].kind == BoundaryKind::periodic;
        const bool upper = faces_[2 * a + 1].kind == BoundaryKind::periodic;
        if (lower != upper)
            throw std::invalid_argument(std::string("Grid: faces ") + faceNames[2 * a] + " and " +
                                        faceNames[2 * a + 1] + " must both be periodic or neither");
    }
    local_ = global();
}

Vec3 Grid::wrap(Vec3 x) const {
    for (int a = 0; a < 3; ++a) {
        if (!periodic(a)) continue;
        double s = (x[a] - origin_[a]) / length_[a];
        s -= std::floor(s);
        if (s >= 1.0) s = 0.0; // floor round-off can leave exactly 1
        x[a] = origin_[a] + s * length_[a];
        if (x[a] >= origin_[a] + length_[a]) x[a] = origin_[a];
    }
    return x;
}

Vec3 Grid::minimumImage(const Vec3& a, const Vec3& b) const {
    Vec3 d = a - b;
    for (int ax = 0; ax < 3; ++ax)
        if (periodic(ax)) d[ax] -= length_[ax] * std::round(d[ax] / length_[ax]);
    return d;
}

} // namespace fieldkit
