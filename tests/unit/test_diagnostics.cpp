// The METHODS §6 diagnostics against closed forms: Taylor-Green and ABC energy, enstrophy and
// helicity (the spectral curl is exact for these modes, so round-off tolerances), angular
// momentum of a rigid rotation, central-difference divergence, and the particle forms.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/Loop.hpp"
#include "diagnostics/Diagnostics.hpp"
#include "spectral/Spectral.hpp"

using namespace fieldkit;
using std::numbers::pi;

namespace {

Grid periodicBox(Index3 n, double L = 2 * pi) {
    return Grid(n, Vec3::Zero(), Vec3(L, L, L * n[2] / n[0]));
}

template <class F>
VectorField sample(const Grid& g, F&& f) {
    VectorField u(g, 3);
    loopSerial(g.global(), [&](int i, int j, int k) {
        const Vec3 v = f(g.cellCentre(i, j, k));
        for (int c = 0; c < 3; ++c) u(i, j, k, c) = v[c];
    });
    return u;
}

Diagnostics diagnose(const VectorField& U, double nu = 0) {
    DiagnosticsInput in;
    in.grid = &U.grid();
    in.U = &U;
    in.nu = nu;
    return computeDiagnostics(in);
}

// Sums of N ~ 1e4 O(1) terms: round-off ~ N eps relative at worst.
constexpr double roundOff = 1e-12;

} // namespace

TEST(Diagnostics, TaylorGreen2DEnergyEnstrophyAndZeroHelicity) {
    const Grid g = periodicBox({32, 32, 1});
    const double U0 = 1.5;
    auto u = sample(g, [&](const Vec3& x) {
        return Vec3(U0 * std::sin(x[0]) * std::cos(x[1]), -U0 * std::cos(x[0]) * std::sin(x[1]), 0);
    });
    const auto d = diagnose(u, 0.01);
    EXPECT_NEAR(d.kineticEnergy, U0 * U0 / 4, roundOff);
    EXPECT_NEAR(d.enstrophy, U0 * U0 / 2, roundOff); // omega_z = 2 U0 sin x sin y
    EXPECT_NEAR(d.helicity, 0.0, roundOff);
    EXPECT_NEAR(d.dissipation, 2 * 0.01 * U0 * U0 / 2, roundOff);
    EXPECT_LT(d.maxDivergence, 1e-13); // central differences of TGV cancel exactly
    EXPECT_NEAR(d.momentum.norm(), 0.0, 1e-12);
    EXPECT_NEAR(d.mass, std::pow(2 * pi, 3) / 32, 1e-12); // rho = 1, box 2pi x 2pi x 2pi/32
}

TEST(Diagnostics, TaylorGreen3DRe1600InitialEnergyAndEnstrophy) {
    const Grid g = periodicBox({16, 16, 16});
    auto u = sample(g, [](const Vec3& x) {
        return Vec3(std::sin(x[0]) * std::cos(x[1]) * std::cos(x[2]),
                    -std::cos(x[0]) * std::sin(x[1]) * std::cos(x[2]), 0);
    });
    const auto d = diagnose(u);
    EXPECT_NEAR(d.kineticEnergy, 1.0 / 8, roundOff);
    EXPECT_NEAR(d.enstrophy, 3.0 / 8, roundOff);
}

TEST(Diagnostics, AbcFlowIsBeltramiWithHelicityTwiceEnstrophyOverK) {
    const Grid g = periodicBox({16, 16, 16});
    const double A = 1, B = 0.7, C = 0.4;
    auto u = sample(g, [&](const Vec3& x) {
        return Vec3(A * std::sin(x[2]) + C * std::cos(x[1]),
                    B * std::sin(x[0]) + A * std::cos(x[2]),
                    C * std::sin(x[1]) + B * std::cos(x[0]));
    });
    const auto d = diagnose(u);
    const double E = (A * A + B * B + C * C) / 2;
    EXPECT_NEAR(d.kineticEnergy, E, roundOff);
    EXPECT_NEAR(d.enstrophy, E, roundOff); // omega = u (k = 1)
    EXPECT_NEAR(d.helicity, 2 * E, roundOff);
}

TEST(Diagnostics, GivenVorticityIsUsedAndItsDivergenceReported) {
    const Grid g = periodicBox({8, 8, 8});
    auto u = sample(g, [](const Vec3&) { return Vec3(1, 0, 0); });
    auto w = sample(g, [](const Vec3& x) { return Vec3(std::sin(x[0]), 0, 0); });
    DiagnosticsInput in;
    in.grid = &g;
    in.U = &u;
    in.omega = &w;
    const auto d = computeDiagnostics(in);
    EXPECT_NEAR(d.enstrophy, 0.25, roundOff);
    ASSERT_TRUE(d.maxDivergenceOmega.has_value());
    // Central difference of sin x: cos x sin(h)/h, largest at the cell nearest x = 0 or pi.
    const double h = g.spacing(0);
    EXPECT_NEAR(*d.maxDivergenceOmega, std::abs(std::cos(0.5 * h)) * std::sin(h) / h, 1e-13);
}

TEST(Diagnostics, RigidRotationAngularMomentumAboutTheBoxCentre) {
    const Grid g(Index3{8, 6, 4}, Vec3(-1, 2, 0), Vec3(2, 1.5, 1));
    const Vec3 c = g.centre();
    const double omega = 0.8, rho = 1.3;
    auto u = sample(
        g, [&](const Vec3& x) { return Vec3(-omega * (x[1] - c[1]), omega * (x[0] - c[0]), 0); });
    // Σ over n centred cell centres of x² is h² n (n² - 1)/12.
    auto sumSq = [](int n, double h) { return h * h * n * (double(n) * n - 1) / 12; };
    const auto& n = g.cells();
    const double expected =
        rho * g.cellVolume() * omega *
        (n[1] * n[2] * sumSq(n[0], g.spacing(0)) + n[0] * n[2] * sumSq(n[1], g.spacing(1)));
    const Vec3 L = gridAngularMomentum(u, nullptr, rho);
    EXPECT_NEAR(L[2], expected, 1e-13 * expected);
    EXPECT_NEAR(L[0], 0.0, 1e-13 * expected);
    EXPECT_NEAR(gridMomentum(u, nullptr, rho).norm(), 0.0, 1e-13 * expected);
}

TEST(Diagnostics, OneSidedDivergenceAtWallsIsExactForQuadratics) {
    std::array<FaceCondition, 6> faces{};
    faces[xmin].kind = faces[xmax].kind = BoundaryKind::wall;
    const Grid g(Index3{10, 4, 4}, Vec3::Zero(), Vec3(1, 0.4, 0.4), faces);
    auto u = sample(g, [](const Vec3& x) { return Vec3(x[0] * x[0], 0, 0); });
    // d(x²)/dx = 2x, largest at the last cell centre x = 0.95.
    EXPECT_NEAR(maxCentralDivergence(u), 2 * 0.95, 1e-12);
}

TEST(Diagnostics, ParticleMassMomentumEnergy) {
    ParticleSet p;
    p.push_back(Vec3(0.1, 0.2, 0.3), Vec3(1, 0, 0), 2.0);
    p.push_back(Vec3(0.4, 0.5, 0.6), Vec3(0, -3, 0), 1.0);
    EXPECT_EQ(particleMass(p), 3.0);
    EXPECT_EQ(particleMomentum(p), Vec3(2, -3, 0));
    EXPECT_DOUBLE_EQ(particleKineticEnergy(p), (0.5 * 2 * 1 + 0.5 * 9) / 3);
}

TEST(Diagnostics, ApicAffinePartOfAngularMomentum) {
    // One particle at the centre, at rest, carrying C = rotation rate w about z; D = d I gives
    // B = C d and ℓ_z = B_yx - B_xy = 2 w d (METHODS §6).
    const Grid g(Index3{4, 4, 4}, Vec3::Zero(), Vec3::Ones());
    ParticleSet p;
    p.enableAffine();
    p.push_back(g.centre(), Vec3::Zero(), 1.5);
    const double w = 0.7, dInertia = 0.01;
    Mat3 C = Mat3::Zero();
    C(0, 1) = -w;
    C(1, 0) = w;
    p.setAffine(0, C);
    const Vec3 L = particleAngularMomentum(
        p, g, [&](const Vec3&, int) { return Mat3(dInertia * Mat3::Identity()); });
    EXPECT_NEAR(L[2], 1.5 * 2 * w * dInertia, 1e-16);
    EXPECT_EQ(L[0], 0.0);
    EXPECT_EQ(particleAngularMomentum(p, g, {})[2], 0.0); // without D: no affine part
}

TEST(Diagnostics, ColumnsMatchValues) {
    Diagnostics d;
    EXPECT_EQ(diagnosticsColumns(false).size(), diagnosticsValues(d).size());
    d.maxDivergenceOmega = 0.0;
    EXPECT_EQ(diagnosticsColumns(true).size(), diagnosticsValues(d).size());
    EXPECT_EQ(diagnosticsColumns(false).front(), "mass");
}
