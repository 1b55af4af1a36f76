#include "initial/Regions.hpp"

#include <cmath>

#include "core/Loop.hpp"

namespace fieldkit {

bool Region::contains(const Vec3& x) const {
    switch (shape) {
    case RegionShape::box:
        return (x.array() >= min.array()).all() && (x.array() <= max.array()).all();
    case RegionShape::sphere: return (x - centre).squaredNorm() <= radius * radius;
    case RegionShape::cylinder: {
        const Vec3 d = x - centre;
        const double along = d.dot(axis);
        if (length && std::abs(along) > *length / 2) return false;
        return (d - along * axis).squaredNorm() <= radius * radius;
    }
    }
    return false;
}

void applyRegionVelocity(const std::vector<Region>& regions, VectorField& U) {
    const Grid& g = U.grid();
    auto u = U.view();
    for (const auto& r : regions) {
        if (!r.U) continue;
        parallelFor(U.interior(), [&](int i, int j, int k) {
            if (!r.contains(g.cellCentre(i, j, k))) return;
            for (int c = 0; c < 3; ++c) u(i, j, k, c) = (*r.U)[c];
        });
    }
}

Field<std::uint8_t> solidMask(const std::vector<Region>& regions, const Grid& grid) {
    Field<std::uint8_t> solid(grid, 1, 0, "solid");
    auto s = solid.view();
    for (const auto& r : regions) {
        if (!r.solid) continue;
        parallelFor(solid.interior(), [&](int i, int j, int k) {
            if (r.contains(grid.cellCentre(i, j, k))) s(i, j, k) = *r.solid ? 1 : 0;
        });
    }
    return solid;
}

bool seededAt(const Vec3& x, bool everywhere, const std::vector<Region>& regions) {
    bool seeded = everywhere;
    for (const auto& r : regions)
        if (r.seedParticles && r.contains(x)) seeded = *r.seedParticles;
    return seeded;
}

} // namespace fieldkit
