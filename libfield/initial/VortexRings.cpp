#include "initial/VortexRings.hpp"

#include <cmath>
#include <numbers>

#include "core/Loop.hpp"
#include "spectral/Spectral.hpp"

namespace fieldkit {

namespace {

Vec3 ringVorticityAt(const Grid& g, const VortexRingSpec& ring, const Vec3& x) {
    const Vec3 d = g.minimumImage(x, ring.centre);
    const double along = d.dot(ring.axis);
    const Vec3 radial = d - along * ring.axis;
    const double rho = radial.norm();
    if (rho == 0) return Vec3::Zero(); // on the axis e_θ is undefined; ω there is ~exp(−R²/δ²)
    const double r2 = (rho - ring.radius) * (rho - ring.radius) + along * along;
    const double delta2 = ring.delta * ring.delta;
    const double magnitude =
        ring.circulation / (std::numbers::pi * delta2) * std::exp(-r2 / delta2);
    return magnitude * ring.axis.cross(radial / rho);
}

} // namespace

VectorField ringVorticity(const Grid& g, const std::vector<VortexRingSpec>& rings) {
    VectorField omega(g, 3, 0, "omega");
    auto w = omega.view();
    parallelFor(omega.interior(), [&](int i, int j, int k) {
        Vec3 sum = Vec3::Zero();
        for (const auto& ring : rings) sum += ringVorticityAt(g, ring, g.cellCentre(i, j, k));
        for (int c = 0; c < 3; ++c) w(i, j, k, c) = sum[c];
    });
    return omega;
}

void ringFlow(const std::vector<VortexRingSpec>& rings, Spectral& spectral, VectorField& U,
              VectorField& omega) {
    omega = ringVorticity(spectral.grid(), rings);
    spectral.project(omega);
    // The rings' mean vorticity vanishes but for the cut of their tails at the box faces; remove
    // it so that omega is exactly the curl of U.
    const Vec3 mean =
        parallelSum(omega.interior(),
                    [&](int i, int j, int k) -> Vec3 {
                        return {omega(i, j, k, 0), omega(i, j, k, 1), omega(i, j, k, 2)};
                    }) /
        double(omega.interior().count());
    for (int c = 0; c < 3; ++c)
        for (std::int64_t n = 0; n < omega.componentSize(); ++n) omega.component(c)[n] -= mean[c];
    spectral.velocityFromVorticity(omega, U);
}

} // namespace fieldkit
