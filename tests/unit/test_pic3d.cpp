// pic3d's steps driven directly: APIC keeps a rotating ball's angular momentum to round-off
// (Jiang et al. 2015) where PIC loses it, and each projection leaves its own divergence at
// round-off on the particle-to-grid velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "PicSteps.hpp"
#include "core/Loop.hpp"
#include "diagnostics/Diagnostics.hpp"
#include "particles/Seeding.hpp"

using namespace fieldkit;
using namespace fieldkit::pic3d;

namespace {

// A ball of radius L/5 at the box centre rotating rigidly at rate omega about z: particles
// inside it, the rigid field on the whole grid for the initial C_p.
State rotatingBall(const Grid& g, const Settings& s, double omega) {
    State state(g);
    const Vec3 c = g.centre();
    const double R = g.length()[0] / 5;
    auto rigid = [&](const Vec3& x) {
        return Vec3(-omega * (x[1] - c[1]), omega * (x[0] - c[0]), 0.0);
    };
    state.particles = seedParticles(g, s.particlesPerCell, s.seed, 1.0,
                                    [&](const Vec3& x) { return (x - c).norm() < R; });
    for (std::size_t p = 0; p < state.particles.size(); ++p)
        state.particles.setVelocity(p, rigid(state.particles.position(p)));
    loopSerial(g.global(), [&](int i, int j, int k) {
        const Vec3 v = rigid(g.cellCentre(i, j, k));
        for (int a = 0; a < 3; ++a) state.gridVelocity(i, j, k, a) = v[a];
    });
    if (s.transfer == TransferScheme::apic) {
        state.particles.enableAffine();
        const auto v = state.particles.v;
        gridToParticle(state.particles, s.kernel, TransferScheme::apic, 0, state.gridVelocity,
                       state.gridVelocity);
        state.particles.v = v;
    }
    return state;
}

Vec3 angularMomentum(const State& s, const Grid& g, KernelType kernel) {
    return particleAngularMomentum(s.particles, g,
                                   [&](const Vec3& x) { return kernelInertia(kernel, g, x); });
}

struct RotationResult {
    double maxRelativeChange = 0; // max over steps of |L(t) - L(0)| / |L(0)|
    double finalRatio = 0;        // L_z(t_end) / L_z(0)
};

RotationResult rotate(TransferScheme transfer, KernelType kernel) {
    const Grid g({24, 24, 24}, Vec3::Zero(), Vec3::Ones());
    Settings s;
    s.transfer = transfer;
    s.kernel = kernel;
    s.advection = AdvectionScheme::forwardEuler;
    s.projection = Projection::none;
    s.particlesPerCell = 8;
    const double omega = 1.0, dt = 0.05;
    const int steps = 20; // omega t_end = 1
    State state = rotatingBall(g, s, omega);
    const PhysicalProperties still{};
    const Vec3 L0 = angularMomentum(state, g, kernel);
    RotationResult r;
    const auto serial = parallel::Communicator::serial();
    const parallel::SlabDecomposition whole(g, serial);
    for (int n = 0; n < steps; ++n) {
        advectParticles(state, s, dt, state.gridVelocity, whole, serial);
        transferToGrid(state, s, whole, serial);
        applyForces(state, still, nullptr, dt);
        projectVelocity(state, s, nullptr, 1.0, dt);
        transferToParticles(state, s, whole, serial);
        const Vec3 L = angularMomentum(state, g, kernel);
        r.maxRelativeChange = std::max(r.maxRelativeChange, (L - L0).norm() / L0.norm());
        r.finalRatio = L[2] / L0[2];
    }
    return r;
}

} // namespace

// 20 steps of sums over ~4000 particles: round-off accumulates to ~1e-14; 1e-12 is the claim.
TEST(Pic3dRotatingBall, ApicQuadraticKeepsAngularMomentumToRoundOff) {
    const auto r = rotate(TransferScheme::apic, KernelType::quadratic);
    std::printf("APIC quadratic: max |dL|/|L0| = %.3e\n", r.maxRelativeChange);
    EXPECT_LT(r.maxRelativeChange, 1e-12);
}

TEST(Pic3dRotatingBall, ApicCubicKeepsAngularMomentumToRoundOff) {
    const auto r = rotate(TransferScheme::apic, KernelType::cubic);
    std::printf("APIC cubic: max |dL|/|L0| = %.3e\n", r.maxRelativeChange);
    EXPECT_LT(r.maxRelativeChange, 1e-12);
}

TEST(Pic3dRotatingBall, PicLosesAngularMomentum) {
    const auto r = rotate(TransferScheme::pic, KernelType::quadratic);
    std::printf("PIC quadratic: L_z(t_end)/L_z(0) = %.6f (lost %.2f %%)\n", r.finalRatio,
                100 * (1 - r.finalRatio));
    // PIC's G2P drops the affine part each step (METHODS 2): a loss far above round-off.
    EXPECT_LT(r.finalRatio, 0.99);
    EXPECT_GT(r.finalRatio, 0.0);
}

namespace {

State randomParticles(const Grid& g) {
    State s(g);
    s.particles = seedParticles(g, 8, 7, 1.0);
    std::mt19937_64 rng(11);
    std::normal_distribution<double> normal;
    for (std::size_t p = 0; p < s.particles.size(); ++p)
        s.particles.setVelocity(p, Vec3(normal(rng), normal(rng), normal(rng)));
    return s;
}

} // namespace

TEST(Pic3dProjection, SpectralProjectionLeavesSpectralDivergenceAtRoundOff) {
    const Grid g({16, 12, 8}, Vec3::Zero(), Vec3(1, 0.75, 0.5));
    Spectral spectral(g, FftPlanner::estimate);
    Settings s;
    s.projection = Projection::spectral;
    s.transfer = TransferScheme::pic;
    State state = randomParticles(g);
    transferToGrid(state, s, parallel::SlabDecomposition(g, parallel::Communicator::serial()),
                   parallel::Communicator::serial());
    projectVelocity(state, s, &spectral, 1.0, 0.01);
    ScalarField div(g, 1);
    spectral.divergence(state.gridVelocity, div);
    double maxDiv = 0, maxU = 0;
    for (std::int64_t n = 0; n < div.size(); ++n)
        maxDiv = std::max(maxDiv, std::abs(div.data()[n]));
    for (std::int64_t n = 0; n < state.gridVelocity.size(); ++n)
        maxU = std::max(maxU, std::abs(state.gridVelocity.data()[n]));
    // |div| ~ eps |u| k_max with k_max = pi/dx.
    EXPECT_LT(maxDiv, 1e-13 * maxU * M_PI / g.spacing(0));
    EXPECT_GT(maxCentralDivergence(state.gridVelocity), 1e-3 * maxU); // not the discrete operator
}

TEST(Pic3dProjection, CentralDifferenceProjectionLeavesMaxDivergenceAtRoundOff) {
    const Grid g({16, 12, 8}, Vec3::Zero(), Vec3(1, 0.75, 0.5));
    Spectral spectral(g, FftPlanner::estimate);
    Settings s;
    s.projection = Projection::centralDifference;
    s.transfer = TransferScheme::pic;
    State state = randomParticles(g);
    transferToGrid(state, s, parallel::SlabDecomposition(g, parallel::Communicator::serial()),
                   parallel::Communicator::serial());
    projectVelocity(state, s, &spectral, 1.0, 0.01);
    double maxU = 0;
    for (std::int64_t n = 0; n < state.gridVelocity.size(); ++n)
        maxU = std::max(maxU, std::abs(state.gridVelocity.data()[n]));
    EXPECT_LT(maxCentralDivergence(state.gridVelocity), 1e-13 * maxU / g.spacing(0));
}

TEST(Pic3dCourant, TimeStepFromMaxCoOnTheFastestParticle) {
    const Grid g({10, 10, 10}, Vec3::Zero(), Vec3::Ones());
    State s(g);
    s.particles.push_back(Vec3(0.5, 0.5, 0.5), Vec3(2, -1, 0), 1);
    s.particles.push_back(Vec3(0.2, 0.5, 0.5), Vec3(0.1, 0, 0), 1);
    // Courant number sum_a |v_a| dt / dx_a = 3 * 10 * dt.
    EXPECT_DOUBLE_EQ(*courantDeltaT(s, g, 0.6), 0.6 / 30);
    EXPECT_DOUBLE_EQ(courantNumber(s, g, 0.01), 0.3);
    EXPECT_FALSE(courantDeltaT(s, g, std::nullopt).has_value());
}
