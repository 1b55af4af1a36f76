// pic3d's steps driven directly, on the staggered grid: APIC keeps a rotating ball's angular
// momentum to round-off (Jiang et al. 2015 §5, one affine row per face component) where PIC
// loses it, and the projection leaves the faces' divergence at round-off.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "PicSteps.hpp"
#include "core/Loop.hpp"
#include "diagnostics/Diagnostics.hpp"
#include "particles/FaceTransfer.hpp"
#include "particles/Seeding.hpp"
#include "pressure/StaggeredFields.hpp"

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
        for (int a = 0; a < 3; ++a)
            state.faceVelocity(i, j, k, a) = rigid(facePosition(g, a, i, j, k))[a];
    });
    if (s.transfer == TransferScheme::apic) {
        state.particles.enableAffine();
        const auto v = state.particles.v;
        facesToParticles(state.particles, s.kernel, TransferScheme::apic, 0, state.faceVelocity,
                         state.faceVelocity);
        state.particles.v = v;
    }
    return state;
}

Vec3 angularMomentum(const State& s, const Grid& g, KernelType kernel) {
    return particleAngularMomentum(s.particles, g, [&](const Vec3& x, int a) {
        return kernelInertia(kernel, faceGrid(g, a), x);
    });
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
        advectParticles(state, s, dt, state.faceVelocity, whole, serial);
        transferToGrid(state, s, whole, serial);
        applyForces(state, still, nullptr, nullptr, dt);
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

// Both projection settings are the one discrete projection of the staggered grid (D G by the
// transforms): |D u| ~ ε |u| / dx after it, where the particle-to-grid field had |D u| ~ |u|/dx.
TEST(Pic3dProjection, EitherProjectionLeavesTheFacesDivergenceAtRoundOff) {
    const Grid g({16, 12, 8}, Vec3::Zero(), Vec3(1, 0.75, 0.5));
    const auto serial = parallel::Communicator::serial();
    const parallel::SlabDecomposition whole(g, serial);
    const pressure::PressureDomain domain(whole, serial);
    const auto solver = pressure::makePoissonSolver(pressure::PoissonMethod::spectral, domain);
    const pressure::FaceProjection projection(domain, *solver);
    for (Projection p : {Projection::spectral, Projection::centralDifference}) {
        Settings s;
        s.projection = p;
        s.transfer = TransferScheme::pic;
        State state = randomParticles(g);
        transferToGrid(state, s, whole, serial);
        const double before = pressure::maxFaceDivergence(domain, state.faceVelocity);
        projectVelocity(state, s, &projection, 1.0, 0.01);
        double maxU = 0;
        for (std::int64_t n = 0; n < state.faceVelocity.size(); ++n)
            maxU = std::max(maxU, std::abs(state.faceVelocity.data()[n]));
        EXPECT_GT(before, 0.1 * maxU / g.spacing(0));
        EXPECT_LT(pressure::maxFaceDivergence(domain, state.faceVelocity),
                  1e-13 * maxU / g.spacing(0));
    }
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
