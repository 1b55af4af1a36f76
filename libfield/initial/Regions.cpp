#include "initial/Regions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/Loop.hpp"
#include "initial/SurfaceMesh.hpp"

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
    case RegionShape::stl: return surface->signedDistance(x) < 0;
    }
    return false;
}

double Region::signedDistance(const Vec3& x) const {
    // Distance to an axis-aligned box of half sizes h from the offset d to its centre.
    const auto boxDistance = [](const auto& d, const auto& h) {
        const auto e = (d.abs() - h).eval();
        return e.max(0.0).matrix().norm() + std::min(e.maxCoeff(), 0.0);
    };
    switch (shape) {
    case RegionShape::box: {
        const Vec3 mid = 0.5 * (min + max), half = 0.5 * (max - min);
        return boxDistance((x - mid).array(), half.array());
    }
    case RegionShape::sphere: return (x - centre).norm() - radius;
    case RegionShape::cylinder: {
        const Vec3 d = x - centre;
        const double along = d.dot(axis);
        const double radial = (d - along * axis).norm();
        if (!length) return radial - radius;
        return boxDistance(Eigen::Array2d(radial, along), Eigen::Array2d(radius, *length / 2));
    }
    case RegionShape::stl: return surface->signedDistance(x);
    }
    return 0;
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

std::optional<ScalarField> solidDistance(const std::vector<Region>& regions, const Grid& grid) {
    const bool anySolid = std::any_of(regions.begin(), regions.end(),
                                      [](const Region& r) { return r.solid == true; });
    if (!anySolid) return std::nullopt;
    ScalarField d(grid, 1, 0, "solidDistance");
    auto v = d.view();
    parallelFor(d.interior(), [&](int i, int j, int k) {
        const Vec3 x = grid.cellCentre(i, j, k);
        double distance = std::numeric_limits<double>::infinity();
        for (const auto& r : regions) {
            if (!r.solid) continue;
            const double dr = r.signedDistance(x);
            distance = *r.solid ? std::min(distance, dr) : std::max(distance, -dr);
        }
        v(i, j, k) = distance;
    });
    return d;
}

bool seededAt(const Vec3& x, bool everywhere, const std::vector<Region>& regions) {
    bool seeded = everywhere;
    for (const auto& r : regions)
        if (r.seedParticles && r.contains(x)) seeded = *r.seedParticles;
    return seeded;
}

} // namespace fieldkit
