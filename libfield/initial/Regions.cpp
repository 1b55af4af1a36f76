#include "initial/Regions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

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

namespace fieldkit {

namespace {

// The extent of the box along axis a, clipped to the domain.
double clippedExtent(const Region& r, const Grid& g, int a) {
    const double lo = std::max(r.min[a], g.origin()[a]);
    const double hi = std::min(r.max[a], g.origin()[a] + g.length()[a]);
    return std::max(hi - lo, 0.0);
}

// The domain's extent along a unit axis that is a grid axis; nothing for another direction.
std::optional<double> domainExtentAlong(const Vec3& axis, const Grid& g) {
    for (int a = 0; a < 3; ++a)
        if (std::abs(std::abs(axis[a]) - 1) < 1e-12) return g.length()[a];
    return std::nullopt;
}

struct Frontal {
    std::optional<double> area;
    std::string how;
};

Frontal frontalArea(const Region& r, const Vec3& d, const Grid& g) {
    constexpr double pi = 3.14159265358979323846;
    std::ostringstream o;
    switch (r.shape) {
    case RegionShape::sphere: o << "sphere, pi r^2"; return {pi * r.radius * r.radius, o.str()};
    case RegionShape::cylinder: {
        const double along = std::abs(r.axis.dot(d));
        const std::optional<double> L = r.length ? r.length : domainExtentAlong(r.axis, g);
        if (along > 1 - 1e-12) return {pi * r.radius * r.radius, "cylinder along the drag, pi r^2"};
        if (!L) return {std::nullopt, "an infinite cylinder oblique to the grid axes"};
        o << "cylinder, 2 r L" << (r.length ? "" : " with L the domain's extent along its axis");
        if (along < 1e-12) return {2 * r.radius * *L, o.str()};
        return {pi * r.radius * r.radius * along + 2 * r.radius * *L * std::sqrt(1 - along * along),
                "oblique cylinder, pi r^2 |a.d| + 2 r L sqrt(1 - (a.d)^2)"};
    }
    case RegionShape::box: {
        const double ex = clippedExtent(r, g, 0), ey = clippedExtent(r, g, 1),
                     ez = clippedExtent(r, g, 2);
        return {std::abs(d[0]) * ey * ez + std::abs(d[1]) * ex * ez + std::abs(d[2]) * ex * ey,
                "box, its projected faces within the domain"};
    }
    case RegionShape::stl: return {std::nullopt, "an STL surface"};
    }
    return {};
}

} // namespace

ObstacleReference obstacleReference(const std::vector<Region>& regions, const Vec3& dragDir,
                                    const Grid& grid) {
    ObstacleReference out;
    const Vec3 d = dragDir.normalized();
    double area = 0;
    bool known = true, first = true;
    std::ostringstream description;
    description << "the frontal area of";
    for (const Region& r : regions) {
        if (!r.solid.value_or(false)) continue;
        const Frontal f = frontalArea(r, d, grid);
        description << (first ? "" : " +") << " region " << r.name << " (" << f.how;
        if (f.area) description << " = " << *f.area;
        description << ")";
        if (f.area)
            area += *f.area;
        else
            known = false;
        if (!first) continue;
        first = false;
        if (r.shape == RegionShape::sphere || r.shape == RegionShape::cylinder) {
            out.centre = r.centre;
            out.length = 2 * r.radius;
        } else if (r.shape == RegionShape::box) {
            Vec3 lo = r.min.cwiseMax(grid.origin()),
                 hi = r.max.cwiseMin(grid.origin() + grid.length());
            out.centre = 0.5 * (lo + hi);
            for (int a = 0; a < 3; ++a)
                if (std::abs(d[a]) < 1e-12 && grid.cells(a) > 1) {
                    out.length = clippedExtent(r, grid, a);
                    break;
                }
        } // an STL body gives no centre or size: forceCoefficients asks for them
    }
    if (known && area > 0) out.area = area;
    out.description = description.str();
    return out;
}

} // namespace fieldkit
