// Interpolated bounce-back on obstacles (Bouzidi, Firdaouss & Lallemand 2001; BoundaryLinks.hpp):
// a wall off the half-way position converges at second order where half-way bounce-back on the
// same solid nodes converges at first; both streamings give the same populations bit for bit;
// the momentum exchange is what the fluid loses through the links, step by step.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "LbmTestSupport.hpp"
#include "initial/Regions.hpp"

using namespace fieldkit;
using namespace fieldkit::lbm;
using namespace fieldkit::lbmtest;

namespace {

// A force-driven channel along x between solid rows, with walls at y = 1.3 and y = H + 1.3 (node
// j at y = j + ½, rows j = 0 and H + 1 solid): the wall lies 0.2 of a link from the first fluid
// node below (δ < ½) and 0.8 above (δ ≥ ½). Run to a steady state (the velocity changes by less
// than 1e-15 per step); returns the largest error against g (y − a)(b − y)/(2ν) relative to the
// centre-line speed. interpolated: with the walls' signed distance, else half-way bounce-back.
double offsetChannelError(CollisionModel c, int H, LatticeType l, Streaming st, bool interpolated) {
    const double a = 1.3, b = H + 1.3;
    const Grid g = latticeGrid({1, H + 2, 1}, periodicFaces());
    Field<std::uint8_t> solid(g, 1);
    ScalarField distance = makeScalarField(g);
    for (int j = 0; j < H + 2; ++j) {
        const double y = j + 0.5;
        distance(0, j, 0) = std::min(y - a, b - y);
        solid(0, j, 0) = distance(0, j, 0) < 0;
    }
    const double tau = 0.8, nu = cs2 * (tau - 0.5), umax = 0.05, acc = 8 * nu * umax / (H * H);
    auto lbm = LatticeBoltzmann::create(g, periodicFaces(), &solid,
                                        settingsOf(l, c, tau, {acc, 0, 0}, Precision::float64, st),
                                        interpolated ? &distance : nullptr);
    VectorField u = makeVectorField(g);
    lbm->initialiseEquilibrium(nullptr, u);
    runToSteadyChannel(*lbm, u);
    double error = 0;
    for (int j = 1; j <= H; ++j) {
        const double y = j + 0.5, exact = acc * (y - a) * (b - y) / (2 * nu);
        error = std::max(error, std::abs(u(0, j, 0, 0) - exact) / umax);
    }
    return error;
}

std::vector<double> observedOrders(const std::vector<double>& errors) {
    std::vector<double> orders;
    for (std::size_t r = 0; r + 1 < errors.size(); ++r)
        orders.push_back(std::log2(errors[r] / errors[r + 1]));
    return orders;
}

// A sphere of radius 2.6 whose surface crosses links at every fraction, close to a wall (some
// nodes behind it are beyond the wall: the half-way fallback) and across a periodic face (the
// nodes behind it are the periodic images).
struct SphereObstacle {
    Field<std::uint8_t> solid;
    ScalarField distance;
};

SphereObstacle sphereObstacle(const Grid& g, const Vec3& centre) {
    Region sphere;
    sphere.shape = RegionShape::sphere;
    sphere.centre = centre;
    sphere.radius = 2.6;
    sphere.solid = true;
    SphereObstacle o{solidMask({sphere}, g), *solidDistance({sphere}, g)};
    return o;
}

} // namespace

TEST(LbmInterpolatedBounceBack, WallOffTheNodesConvergesAtSecondOrderWhereHalfwayIsFirstOrder) {
    for (Streaming st : streamings)
        for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27})
            for (CollisionModel c : {CollisionModel::bgk, CollisionModel::trt}) {
                std::vector<double> interpolated, halfway;
                for (int H : {8, 16, 32}) {
                    interpolated.push_back(offsetChannelError(c, H, l, st, true));
                    halfway.push_back(offsetChannelError(c, H, l, st, false));
                }
                const auto orders = observedOrders(interpolated);
                const auto staircase = observedOrders(halfway);
                for (std::size_t r = 0; r < orders.size(); ++r) {
                    EXPECT_GE(orders[r], 1.8) << caseName(l, c, st) << " " << interpolated[r]
                                              << " -> " << interpolated[r + 1];
                    // The half-way wall is 0.3 cells off: an O(1/H) error.
                    EXPECT_LE(staircase[r], 1.2) << caseName(l, c, st) << " half-way";
                    EXPECT_LT(interpolated[r], halfway[r]) << caseName(l, c, st);
                }
            }
}

// Interpolated links read their second population from a different slot after a push and after
// an in-place even sweep (BoundaryLinks.cpp); the values must be the same bit for bit.
TEST(LbmInterpolatedBounceBack, InPlaceAndTwoLatticeGiveBitIdenticalPopulations) {
    LatticeFaces faces{};
    faces[xmin] = face(BoundaryKind::inlet, {0.03, 0, 0});
    faces[xmax] = face(BoundaryKind::outlet);
    faces[ymin] = face(BoundaryKind::wall);
    faces[ymax] = face(BoundaryKind::movingWall, {0.04, 0, 0.01});
    const Grid g = latticeGrid({16, 9, 8}, faces);
    const SphereObstacle o = sphereObstacle(g, Vec3(7.3, 2.4, 0.7)); // by the wall, across z
    for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27})
        for (CollisionModel c : {CollisionModel::bgk, CollisionModel::trt})
            for (Precision p : {Precision::float64, Precision::float32}) {
                std::vector<RunState> runs;
                for (Streaming st : streamings) {
                    auto lbm = LatticeBoltzmann::create(g, faces, &o.solid,
                                                        settingsOf(l, c, 0.7, {1e-5, 0, 0}, p, st),
                                                        &o.distance);
                    lbm->initialiseEquilibrium(nullptr, randomVelocity(g, 0.03, 5));
                    for (int s = 0; s < 41; ++s) lbm->step();
                    runs.emplace_back(*lbm, g.cells());
                }
                const std::string name = caseName(l, c, Streaming::inPlace) +
                                         (p == Precision::float32 ? " float" : " double");
                EXPECT_TRUE(runs[0].bitIdentical(runs[1])) << name;
                EXPECT_GT(runs[0].force.norm(), 0.0) << name;
            }
}

// Whatever the rule that fills f_q̄(x_b, t + 1), the fluid loses c_q (f_q* + f_q̄) through each
// link, which is what momentum exchange counts, and gains ρ g at each node: step by step, from a
// disturbed start, Σ c f changes by m g − F to round-off (Σ c f = P − m g/2, P the total
// momentum with the half-force term), interpolated bounce-back not conserving the mass m. The
// bound is 64 ε Σ|c f| ≈ 64 ε m (|c| ≤ √3, a few additions per population).
TEST(LbmInterpolatedBounceBack, MomentumExchangeIsTheMomentumTheFluidLoses) {
    const Grid g = latticeGrid({16, 10, 9}, periodicFaces());
    const SphereObstacle o = sphereObstacle(g, Vec3(7.7, 5.2, 4.45));
    const Vec3 acc(2e-6, -1e-6, 0);
    for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27})
        for (Streaming st : streamings)
            for (bool interpolated : {true, false}) {
                auto lbm = LatticeBoltzmann::create(g, periodicFaces(), &o.solid,
                                                    settingsOf(l, CollisionModel::trt, 0.8,
                                                               {acc[0], acc[1], acc[2]},
                                                               Precision::float64, st),
                                                    interpolated ? &o.distance : nullptr);
                lbm->initialiseEquilibrium(nullptr, randomVelocity(g, 0.02, 3));
                double worst = 0, mass = lbm->totalMass();
                const double bound = 64 * 2.2e-16 * mass;
                double massChange = 0;
                for (int s = 0; s < 300; ++s) {
                    const Vec3 before = lbm->totalMomentum() - 0.5 * mass * acc;
                    lbm->step();
                    const double massAfter = lbm->totalMass();
                    const Vec3 after = lbm->totalMomentum() - 0.5 * massAfter * acc;
                    const Vec3 budget = after - before - (mass * acc - lbm->obstacleForce());
                    worst = std::max(worst, budget.cwiseAbs().maxCoeff());
                    massChange = std::max(massChange, std::abs(massAfter - mass));
                    mass = massAfter;
                }
                const std::string name = caseName(l, CollisionModel::trt, st) +
                                         (interpolated ? " interpolated" : " half-way");
                EXPECT_LE(worst, bound) << name;
                if (interpolated) {
                    EXPECT_GT(massChange, 1e3 * bound) << name; // not conserved
                }
            }
}
