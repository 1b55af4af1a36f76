// Each initial condition of setFields has the property it claims: divergence free to round-off,
// the closed-form energy, enstrophy, helicity and pressure of METHODS §7, a ring's circulation,
// rigid rotation's angular momentum, a reproducible random field of the target energy, regions
// holding exactly the cells whose centres are inside, and the per-solver start state.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "TempDir.hpp"
#include "applications/Registry.hpp"
#include "applications/lbm3d/Lbm3dCase.hpp"
#include "applications/pic3d/Pic3dCase.hpp"
#include "applications/vortex3d/Vortex3dCase.hpp"
#include "case/Case.hpp"
#include "core/Loop.hpp"
#include "diagnostics/Diagnostics.hpp"
#include "initial/AnalyticFlows.hpp"
#include "initial/PoissonPressure.hpp"
#include "initial/RandomSolenoidal.hpp"
#include "initial/Regions.hpp"
#include "initial/SetFieldsDict.hpp"
#include "initial/StartState.hpp"
#include "initial/VortexRings.hpp"
#include "particles/Interpolation.hpp"
#include "spectral/Spectral.hpp"

using namespace fieldkit;
using std::numbers::pi;

namespace {

Grid periodicBox(Index3 n, Vec3 L = Vec3::Constant(2 * pi)) { return Grid(n, Vec3::Zero(), L); }

Grid walledBox(Index3 n, Vec3 L) {
    std::array<FaceCondition, 6> faces{};
    for (auto& f : faces) f.kind = BoundaryKind::wall;
    return Grid(n, Vec3::Zero(), L, faces);
}

Diagnostics diagnose(const VectorField& U, Spectral& s) {
    DiagnosticsInput in;
    in.grid = &U.grid();
    in.U = &U;
    in.spectral = &s;
    return computeDiagnostics(in);
}

double maxSpectralDivergence(const VectorField& u, Spectral& s) {
    ScalarField div(u.grid(), 1);
    s.divergence(u, div);
    return parallelMax(div.interior(), [&](int i, int j, int k) { return std::abs(div(i, j, k)); });
}

double maxAbsDifference(const Field<double>& a, const Field<double>& b) {
    double m = 0;
    for (std::int64_t n = 0; n < a.size(); ++n)
        m = std::max(m, std::abs(a.data()[n] - b.data()[n]));
    return m;
}

InitialCondition condition(InitialType type) {
    InitialCondition ic;
    ic.type = type;
    return ic;
}

// Sums of ~1e4-1e5 O(1) terms and spectral derivatives of O(1) fields: round-off ~1e-13.
constexpr double roundOff = 1e-12;

} // namespace

TEST(InitialCondition, TaylorGreen3DHasTheRe1600EnergyEnstrophyAndNoDivergence) {
    const Grid g = periodicBox({16, 16, 16});
    Spectral s(g, FftPlanner::estimate);
    const VectorField U = conditionVelocity(condition(InitialType::taylorGreen3D), g, &s);
    const Diagnostics d = diagnose(U, s);
    EXPECT_NEAR(d.kineticEnergy, 1.0 / 8, roundOff); // METHODS §7: E(0) = 1/8
    EXPECT_NEAR(d.enstrophy, 3.0 / 8, roundOff);     // enstrophy(0) = 3/8
    EXPECT_LT(d.maxDivergence, roundOff);            // central differences cancel exactly
    EXPECT_LT(maxSpectralDivergence(U, s), roundOff);
}

TEST(InitialCondition, TaylorGreen3DIsScaledToTheBox) {
    // On a unit box X = 2 pi x: the same energy, enstrophy times (2 pi)^2.
    const Grid g = periodicBox({12, 12, 12}, Vec3::Ones());
    Spectral s(g, FftPlanner::estimate);
    InitialCondition ic = condition(InitialType::taylorGreen3D);
    ic.U0 = 2;
    const Diagnostics d = diagnose(conditionVelocity(ic, g, &s), s);
    EXPECT_NEAR(d.kineticEnergy, 4.0 / 8, roundOff);
    EXPECT_NEAR(d.enstrophy, 4 * 3.0 / 8 * 4 * pi * pi, 1e-10);
}

TEST(InitialCondition, TaylorGreen2DHasItsClosedFormEnergyEnstrophyAndNoDivergence) {
    const Grid g = periodicBox({32, 32, 1}, Vec3(2 * pi, 2 * pi, 0.2));
    Spectral s(g, FftPlanner::estimate);
    InitialCondition ic = condition(InitialType::taylorGreen2D);
    ic.U0 = 1.5;
    const VectorField U = conditionVelocity(ic, g, &s);
    const Diagnostics d = diagnose(U, s);
    EXPECT_NEAR(d.kineticEnergy, 1.5 * 1.5 / 4, roundOff);
    EXPECT_NEAR(d.enstrophy, 1.5 * 1.5 / 2, roundOff); // omega_z = 2 U0 sin x sin y
    EXPECT_LT(d.maxDivergence, roundOff);
    EXPECT_LT(maxSpectralDivergence(U, s), roundOff);
}

TEST(InitialCondition, AbcIsBeltramiWithItsClosedFormEnergyEnstrophyAndHelicity) {
    const Grid g = periodicBox({16, 16, 16});
    Spectral s(g, FftPlanner::estimate);
    InitialCondition ic = condition(InitialType::abc);
    ic.A = 1, ic.B = 0.7, ic.C = 0.4, ic.k = 2;
    const VectorField U = conditionVelocity(ic, g, &s);
    VectorField omega(g, 3);
    s.curl(U, omega);
    VectorField kU = U;
    for (std::int64_t n = 0; n < kU.size(); ++n) kU.data()[n] *= ic.k;
    EXPECT_LT(maxAbsDifference(omega, kU), roundOff); // omega = k u

    const double energy = (1 + 0.49 + 0.16) / 2;
    const Diagnostics d = diagnose(U, s);
    EXPECT_NEAR(d.kineticEnergy, energy, roundOff);
    EXPECT_NEAR(d.enstrophy, ic.k * ic.k * energy, 1e-11);
    EXPECT_NEAR(d.helicity, 2 * ic.k * energy, 1e-11);
    EXPECT_LT(d.maxDivergence, roundOff);
    EXPECT_LT(maxSpectralDivergence(U, s), roundOff);
}

TEST(InitialCondition, ClosedFormPressuresSolveThePressurePoissonEquation) {
    // The Poisson pressure of a band-limited field is exact on a grid resolving its products
    // (modes up to 2k < n/2), so the closed forms must agree with it to round-off.
    const Grid g = periodicBox({16, 16, 16});
    Spectral s(g, FftPlanner::estimate);
    const double rho = 1.7;
    for (InitialType type :
         {InitialType::taylorGreen2D, InitialType::taylorGreen3D, InitialType::abc}) {
        SCOPED_TRACE(std::string(toString(type)));
        InitialCondition ic = condition(type);
        ic.U0 = 1.3, ic.A = 0.5, ic.B = 1.1, ic.C = 0.8;
        const VectorField U = conditionVelocity(ic, g, &s);
        ScalarField poisson(g, 1), analytic(g, 1);
        poissonPressure(s, U, rho, poisson);
        const PressureFunction p = analyticPressure(ic, g, rho);
        loopSerial(g.global(),
                   [&](int i, int j, int k) { analytic(i, j, k) = p(g.cellCentre(i, j, k)); });
        EXPECT_LT(maxAbsDifference(poisson, analytic), roundOff);
    }
}

TEST(InitialCondition, ShearLayerIsDivergenceFree) {
    const Grid g = periodicBox({32, 32, 1}, Vec3(1, 1, 1.0 / 32));
    Spectral s(g, FftPlanner::estimate);
    const VectorField U = conditionVelocity(condition(InitialType::shearLayer), g, &s);
    // u depends on y only and v on x only: every divergence vanishes identically.
    EXPECT_LT(maxCentralDivergence(U), roundOff);
    EXPECT_LT(maxSpectralDivergence(U, s), roundOff);
    EXPECT_NEAR(U(0, 0, 0, 0), -std::tanh(0.25 * 30 - 0.5 / 32 * 30), roundOff);
}

TEST(InitialCondition, RigidRotationHasTheClosedFormAngularMomentum) {
    // L = rho dV sum_i (|r|^2 I - r r^T) Omega; on the cell centres about the box centre
    // sum r r^T = diag(S_a), S_a = N dx_a^2 (n_a^2 - 1) / 12.
    const Index3 n{8, 6, 4};
    const Grid g = periodicBox(n, Vec3(2, 1.5, 1));
    InitialCondition ic = condition(InitialType::rigidRotation);
    ic.angularVelocity = Vec3(1, -2, 3);
    ic.centre = g.centre();
    const VectorField U = conditionVelocity(ic, g, nullptr);
    const double rho = 1.3;
    const double N = double(g.cellCount());
    Vec3 S;
    for (int a = 0; a < 3; ++a) S[a] = N * std::pow(g.spacing(a), 2) * (n[a] * n[a] - 1) / 12;
    const Vec3 expected =
        rho * g.cellVolume() * (S.sum() * Vec3::Ones() - S).cwiseProduct(ic.angularVelocity);
    const Vec3 L = gridAngularMomentum(U, nullptr, rho);
    EXPECT_LT((L - expected).norm(), roundOff * expected.norm());
}

TEST(InitialCondition, VortexRingCirculationEqualsGamma) {
    // Ring of radius R = L/4 and core delta = 4 dx, centred on a cell centre, axis z. The flux of
    // omega through the half-plane y = y_c, x > x_c is Gamma up to: the midpoint rule on a
    // Gaussian, exp(-pi^2 delta^2/dx^2) ~ 1e-69; the Nyquist cut, exp(-pi^2 delta^2/(4 dx^2)) ~
    // 1e-17; the core's value on the axis, where e_theta is not smooth, and on the box faces
    // (L/2 - R = 4 delta away), where the minimum image cuts it: exp(-16) ~ 1e-7 of the peak.
    // Hence 1e-6 relative.
    const Grid g = periodicBox({64, 64, 64});
    Spectral s(g, FftPlanner::estimate);
    const double dx = g.spacing(0);
    VortexRingSpec ring;
    ring.delta = 4 * dx;
    ring.radius = 16 * dx;
    ring.circulation = 2.5;
    ring.centre = g.cellCentre(32, 32, 32);
    VectorField U(g, 3), omega(g, 3);
    ringFlow({ring}, s, U, omega);

    double flux = 0;
    for (int k = 0; k < 64; ++k)
        for (int i = 33; i < 64; ++i) flux += omega(i, 32, k, 1) * dx * dx;
    EXPECT_NEAR(flux, ring.circulation, 1e-6 * ring.circulation);

    // Projected: solenoidal to round-off (|omega| ~ 2, k ~ 32), and the curl of U.
    EXPECT_LT(maxSpectralDivergence(omega, s), 1e-11);
    VectorField curlU(g, 3);
    s.curl(U, curlU);
    EXPECT_LT(maxAbsDifference(curlU, omega), 1e-11);
}

TEST(InitialCondition, VortexRingMovesAlongItsAxis) {
    // Through the ring's centre the induced velocity points along +axis for Gamma > 0.
    const Grid g = periodicBox({32, 32, 32});
    Spectral s(g, FftPlanner::estimate);
    VortexRingSpec ring;
    ring.radius = 8 * g.spacing(0);
    ring.delta = 2 * g.spacing(0);
    ring.centre = g.cellCentre(16, 16, 16);
    ring.axis = Vec3(1, 0, 0);
    VectorField U(g, 3), omega(g, 3);
    ringFlow({ring}, s, U, omega);
    EXPECT_GT(U(16, 16, 16, 0), 0);
    EXPECT_NEAR(U(16, 16, 16, 1), 0, 1e-12);
    EXPECT_NEAR(U(16, 16, 16, 2), 0, 1e-12);
}

TEST(InitialCondition, RandomSolenoidalIsReproducibleDivergenceFreeWithItsTargetEnergy) {
    const Grid g = periodicBox({32, 32, 32});
    Spectral s(g, FftPlanner::estimate);
    InitialCondition ic = condition(InitialType::randomSolenoidal);
    ic.energy = 0.75;
    ic.k0 = 4;
    ic.seed = 7;
    const VectorField a = randomSolenoidalVelocity(ic, s);
    const VectorField b = randomSolenoidalVelocity(ic, s);
    EXPECT_EQ(maxAbsDifference(a, b), 0.0); // same seed, same bits
    ic.seed = 8;
    EXPECT_GT(maxAbsDifference(a, randomSolenoidalVelocity(ic, s)), 0.1);

    const Diagnostics d = diagnose(a, s);
    EXPECT_NEAR(d.kineticEnergy, 0.75, roundOff);
    EXPECT_LT(maxSpectralDivergence(a, s), roundOff);
    EXPECT_NEAR(d.momentum.norm(), 0, roundOff); // the curl has no mean
    // E(k) ~ k^4 exp(-2 k^2/k0^2) has <k^2> = 5 k0^2 / 4 = enstrophy / energy; one realisation
    // scatters by ~1/sqrt(modes near k0) ~ 5 %, so 10 %.
    EXPECT_NEAR(d.enstrophy / d.kineticEnergy, 5.0 * 16 / 4, 0.1 * 20);
}

TEST(Regions, BoxHoldsExactlyTheCellsWhoseCentresAreInside) {
    const Grid g = walledBox({10, 10, 10}, Vec3(10, 10, 10)); // dx = 1, centres at i + 1/2
    Region box;
    box.shape = RegionShape::box;
    box.min = Vec3(2.2, 3.0, 0.0);
    box.max = Vec3(5.5, 7.9, 3.5); // closed: the centre 5.5 is inside
    loopSerial(g.global(), [&](int i, int j, int k) {
        const bool expected = i >= 2 && i <= 5 && j >= 3 && j <= 7 && k <= 3;
        EXPECT_EQ(box.contains(g.cellCentre(i, j, k)), expected) << i << " " << j << " " << k;
    });
}

TEST(Regions, SphereHoldsExactlyTheCellsWhoseCentresAreInside) {
    const Grid g = walledBox({16, 16, 16}, Vec3(16, 16, 16));
    Region sphere;
    sphere.shape = RegionShape::sphere;
    sphere.centre = Vec3(8, 8, 7);
    sphere.radius = 5;
    int count = 0;
    loopSerial(g.global(), [&](int i, int j, int k) {
        // In integers: (2i + 1 - 16)^2 + (2j + 1 - 16)^2 + (2k + 1 - 14)^2 <= (2 R)^2.
        const int di = 2 * i + 1 - 16, dj = 2 * j + 1 - 16, dk = 2 * k + 1 - 14;
        const bool expected = di * di + dj * dj + dk * dk <= 100;
        count += expected;
        EXPECT_EQ(sphere.contains(g.cellCentre(i, j, k)), expected) << i << " " << j << " " << k;
    });
    EXPECT_GT(count, 400); // ~ 4/3 pi 5^3 = 524
}

TEST(Regions, CylinderHoldsExactlyTheCellsWhoseCentresAreInside) {
    const Grid g = walledBox({16, 16, 8}, Vec3(16, 16, 8));
    Region cyl;
    cyl.shape = RegionShape::cylinder;
    cyl.centre = Vec3(8, 8, 4);
    cyl.axis = Vec3(1, 1, 0).normalized();
    cyl.radius = 2.5;
    cyl.length = 9;
    Region infinite = cyl;
    infinite.length.reset();
    int finiteCount = 0, infiniteCount = 0;
    loopSerial(g.global(), [&](int i, int j, int k) {
        // D = 2 (x - centre) in integers; with a = (1, 1, 0): distance^2 from the axis times 8
        // is 2|D|^2 - (D.a)^2, and (along the axis)^2 times 8 is (D.a)^2.
        const int Dx = 2 * i + 1 - 16, Dy = 2 * j + 1 - 16, Dz = 2 * k + 1 - 8;
        const int along = (Dx + Dy) * (Dx + Dy);
        const int across = 2 * (Dx * Dx + Dy * Dy + Dz * Dz) - along;
        const bool inRadius = across <= 8 * 2.5 * 2.5;
        const bool inLength = along <= 2 * 9 * 9; // |along| <= length / 2
        finiteCount += inRadius && inLength;
        infiniteCount += inRadius;
        const Vec3 x = g.cellCentre(i, j, k);
        EXPECT_EQ(cyl.contains(x), inRadius && inLength) << i << " " << j << " " << k;
        EXPECT_EQ(infinite.contains(x), inRadius) << i << " " << j << " " << k;
    });
    EXPECT_GT(infiniteCount, finiteCount);
    EXPECT_GT(finiteCount, 50);
}

// Distances to the surface at points whose nearest surface point is known: a face, an edge, a
// corner; the caps and the rim of a finite cylinder. Exact up to a square root's round-off.
TEST(Regions, SignedDistanceIsTheDistanceToTheSurfaceNegativeInside) {
    constexpr double tol = 1e-14;
    Region box;
    box.shape = RegionShape::box;
    box.min = Vec3(0, 0, 0), box.max = Vec3(2, 4, 6);
    EXPECT_NEAR(box.signedDistance(Vec3(1, 2, 3)), -1, tol);             // nearest face x = 0, 2
    EXPECT_NEAR(box.signedDistance(Vec3(1.5, 0.2, 3)), -0.2, tol);       // nearest face y = 0
    EXPECT_NEAR(box.signedDistance(Vec3(3, 2, 3)), 1, tol);              // face
    EXPECT_NEAR(box.signedDistance(Vec3(3, 5, 3)), std::sqrt(2.0), tol); // edge
    EXPECT_NEAR(box.signedDistance(Vec3(3, 5, 7)), std::sqrt(3.0), tol); // corner
    Region sphere;
    sphere.shape = RegionShape::sphere;
    sphere.centre = Vec3(1, 2, 3), sphere.radius = 2;
    EXPECT_NEAR(sphere.signedDistance(Vec3(1, 2, 3)), -2, tol);
    EXPECT_NEAR(sphere.signedDistance(Vec3(1, 2 + 3 / std::sqrt(2.0), 3 + 3 / std::sqrt(2.0))), 1,
                tol);
    Region cyl;
    cyl.shape = RegionShape::cylinder;
    cyl.centre = Vec3(0, 0, 0), cyl.axis = Vec3(0, 0, 1), cyl.radius = 1, cyl.length = 4;
    EXPECT_NEAR(cyl.signedDistance(Vec3(0, 0, 0)), -1, tol);             // the side is nearer
    EXPECT_NEAR(cyl.signedDistance(Vec3(0.2, 0, 1.9)), -0.1, tol);       // the cap is nearer
    EXPECT_NEAR(cyl.signedDistance(Vec3(0, 0, 3)), 1, tol);              // above the cap
    EXPECT_NEAR(cyl.signedDistance(Vec3(0, 2, 3)), std::sqrt(2.0), tol); // beside the rim
    Region infinite = cyl;
    infinite.length.reset();
    EXPECT_NEAR(infinite.signedDistance(Vec3(0, 3, 100)), 2, tol);
}

// solidDistance combines the regions as solidMask does (a union, a later carve wins): it is
// negative exactly on the solid cells (no centre lies on a surface here), and it is the distance
// to the combined surface where one region's surface is the nearest.
TEST(Regions, SolidDistanceIsNegativeExactlyOnTheSolidMask) {
    const Grid g = walledBox({16, 16, 16}, Vec3(16, 16, 16));
    Region ball, carve, other;
    ball.shape = RegionShape::sphere;
    ball.centre = Vec3(8.1, 7.9, 8.2), ball.radius = 5.3, ball.solid = true;
    carve.shape = RegionShape::box;
    carve.min = Vec3(0, 0, 10.25), carve.max = Vec3(16, 16, 16), carve.solid = false;
    other.shape = RegionShape::box;
    other.min = Vec3(0.3, 0.3, 0.3), other.max = Vec3(2.7, 2.7, 2.7), other.solid = true;
    const std::vector<Region> regions{ball, carve, other};
    const auto solid = solidMask(regions, g);
    const auto d = solidDistance(regions, g);
    ASSERT_TRUE(d);
    loopSerial(g.global(), [&](int i, int j, int k) {
        EXPECT_EQ((*d)(i, j, k) < 0, solid(i, j, k) == 1) << i << " " << j << " " << k;
    });
    EXPECT_NEAR((*d)(8, 7, 4), ball.signedDistance(g.cellCentre(8, 7, 4)), 1e-14);
    EXPECT_NEAR((*d)(8, 7, 10), 10.5 - 10.25, 1e-14); // carved: fluid just above the cut
    EXPECT_FALSE(solidDistance({carve}, g));          // no solid region: no distance
}

TEST(Regions, ApplyInFileOrderWithTheLaterOneWinning) {
    const Grid g = walledBox({8, 8, 8}, Vec3(8, 8, 8));
    Region all, inner;
    all.shape = inner.shape = RegionShape::box;
    all.min = Vec3::Zero(), all.max = Vec3::Constant(8);
    all.U = Vec3(1, 0, 0), all.solid = true, all.seedParticles = false;
    inner.min = Vec3::Constant(2), inner.max = Vec3::Constant(4);
    inner.U = Vec3(0, 2, 0), inner.solid = false, inner.seedParticles = true;
    VectorField U(g, 3);
    applyRegionVelocity({all, inner}, U);
    const auto solid = solidMask({all, inner}, g);
    loopSerial(g.global(), [&](int i, int j, int k) {
        const bool in = inner.contains(g.cellCentre(i, j, k));
        EXPECT_EQ(U(i, j, k, 0), in ? 0.0 : 1.0);
        EXPECT_EQ(U(i, j, k, 1), in ? 2.0 : 0.0);
        EXPECT_EQ(solid(i, j, k), in ? 0 : 1);
        EXPECT_EQ(seededAt(g.cellCentre(i, j, k), true, {all, inner}), in);
    });
}

TEST(StartState, Vortex3dHasCurlOmegaAndOneParticlePerCellCarryingOmegaDV) {
    const Grid g = periodicBox({8, 8, 8});
    Spectral s(g, FftPlanner::estimate);
    SetFieldsSpec spec;
    spec.initial = condition(InitialType::taylorGreen3D);
    const double rho = 2;
    const StartState st = vortex3dStartState(spec, g, rho, &s);
    ASSERT_TRUE(st.omega && st.particles && !st.solid);
    EXPECT_NEAR(enstrophyOf(*st.omega), 3.0 / 8, roundOff);
    ASSERT_EQ(st.particles->size(), std::size_t(g.cellCount()));
    ASSERT_TRUE(st.particles->hasCirculation());
    std::size_t n = 0;
    loopSerial(g.global(), [&](int i, int j, int k) {
        EXPECT_EQ(st.particles->position(n), g.cellCentre(i, j, k));
        EXPECT_EQ(st.particles->mass[n], rho * g.cellVolume());
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(st.particles->alpha[std::size_t(c)][n],
                      (*st.omega)(i, j, k, c) * g.cellVolume());
            EXPECT_EQ(st.particles->v[std::size_t(c)][n], st.U(i, j, k, c));
        }
        ++n;
    });
    EXPECT_EQ(st.pressure, PressureKind::analytic);
}

TEST(StartState, Lbm3dHasZeroVelocityInsideSolidsOnAWalledBox) {
    const Grid g = walledBox({12, 12, 12}, Vec3(1, 1, 1));
    SetFieldsSpec spec;
    spec.initial = condition(InitialType::uniform);
    spec.initial.velocity = Vec3(0.1, 0, 0);
    Region ball;
    ball.shape = RegionShape::sphere;
    ball.centre = Vec3::Constant(0.5);
    ball.radius = 0.25;
    ball.solid = true;
    spec.regions = {ball};
    const StartState st = lbm3dStartState(spec, g, 1, nullptr);
    ASSERT_TRUE(st.solid && !st.particles && !st.omega);
    int solidCells = 0;
    loopSerial(g.global(), [&](int i, int j, int k) {
        const bool in = ball.contains(g.cellCentre(i, j, k));
        solidCells += in;
        EXPECT_EQ((*st.solid)(i, j, k), in ? 1 : 0);
        EXPECT_EQ(st.U(i, j, k, 0), in ? 0.0 : 0.1);
        EXPECT_EQ(st.p(i, j, k), 0.0);
    });
    EXPECT_GT(solidCells, 0);
}

TEST(StartState, Pic3dBlobSeedsOnlyInsideWithTheAnalyticVelocityAtEachParticle) {
    const Grid g = periodicBox({8, 8, 8}, Vec3::Ones());
    Spectral s(g, FftPlanner::estimate);
    SetFieldsSpec spec;
    spec.initial = condition(InitialType::rigidRotation);
    spec.initial.angularVelocity = Vec3(0, 0, 3);
    spec.initial.centre = g.centre();
    spec.seedParticles = false;
    Region blob, lid;
    blob.shape = RegionShape::sphere;
    blob.centre = g.centre();
    blob.radius = 0.3;
    blob.seedParticles = true;
    lid.shape = RegionShape::box;
    lid.min = Vec3(0, 0, 0.5), lid.max = Vec3(1, 1, 1);
    lid.U = Vec3(0, 0, -1);
    spec.regions = {blob, lid};
    ParticleSeeding seeding;
    seeding.particlesPerCell = 8;
    const StartState st = pic3dStartState(spec, g, 1, seeding, &s);
    ASSERT_TRUE(st.particles && !st.omega && !st.solid);
    EXPECT_FALSE(st.particles->hasAffine()); // pic3d makes C from one G2P
    EXPECT_FALSE(st.particleVelocityInterpolated);
    int cellsInside = 0;
    loopSerial(g.global(),
               [&](int i, int j, int k) { cellsInside += blob.contains(g.cellCentre(i, j, k)); });
    ASSERT_EQ(st.particles->size(), std::size_t(8 * cellsInside));
    for (std::size_t n = 0; n < st.particles->size(); ++n) {
        const Vec3 x = st.particles->position(n);
        const Vec3 cell = g.cellCentre(int(x[0] * 8), int(x[1] * 8), int(x[2] * 8));
        const Vec3 expected =
            lid.contains(cell) ? *lid.U : Vec3(spec.initial.angularVelocity.cross(x - g.centre()));
        EXPECT_LT((st.particles->velocity(n) - expected).norm(), 1e-15);
    }
    EXPECT_EQ(st.pressure, PressureKind::zero);
}

TEST(StartState, Pic3dVortexRingInterpolatesTheGridVelocity) {
    const Grid g = periodicBox({16, 16, 16});
    Spectral s(g, FftPlanner::estimate);
    SetFieldsSpec spec;
    spec.initial = condition(InitialType::vortexRing);
    VortexRingSpec ring;
    ring.radius = 1;
    ring.delta = 0.4;
    ring.centre = g.centre();
    spec.initial.rings = {ring};
    ParticleSeeding seeding;
    seeding.particlesPerCell = 1;
    const StartState st = pic3dStartState(spec, g, 1, seeding, &s);
    EXPECT_TRUE(st.particleVelocityInterpolated);
    EXPECT_EQ(st.pressure, PressureKind::poisson);
    ASSERT_EQ(st.particles->size(), std::size_t(g.cellCount()));
    for (std::size_t n = 0; n < st.particles->size(); n += 97) {
        const Vec3 expected = interpolate(st.U, seeding.kernel, st.particles->position(n));
        EXPECT_LT((st.particles->velocity(n) - expected).norm(), 1e-14);
    }
}

TEST(SetFieldsDict, RingDefaultsFollowTheBoxAndRegionsKeepFileOrder) {
    test::TempDir dir;
    test::writeText(dir.path / "system/controlDict",
                    "application = pic3d\nendTime = 1\ndeltaT = 0.1\nwriteInterval = 1\n");
    test::writeText(dir.path / "system/meshDict", "cells = 8 8 8\nlength = 2 4 4\n");
    test::writeText(dir.path / "system/setFieldsDict",
                    "[initial]\ntype = vortexRing\n[ring.b]\naxis = 0 0 2\n[ring.a]\nradius = "
                    "0.5\ndelta = 0.1\ncirculation = -1\ncentre = 1 1 1\n[region.z]\nshape = "
                    "cylinder\ncentre = 1 2 2\naxis = 3 0 4\nradius = 0.5\nU = 1 0 0\n[region.y]\n"
                    "shape = box\nmin = 0 0 0\nmax = 1 1 1\nseedParticles = false\n");
    CommandLine cl;
    cl.caseDir = dir.path;
    cl.applications = applicationNames();
    const Case c(cl);
    const SetFieldsDict d = readSetFieldsDict(c);
    const auto& rings = d.spec.initial.rings;
    ASSERT_EQ(rings.size(), 2u);
    EXPECT_EQ(rings[0].radius, 2.0 / 8); // smallest edge / 8
    EXPECT_EQ(rings[0].delta, 2.0 / 8 / 4);
    EXPECT_EQ(rings[0].centre, c.grid().centre());
    EXPECT_EQ(rings[0].axis, Vec3(0, 0, 1)); // normalised
    EXPECT_EQ(rings[0].circulation, 1.0);
    EXPECT_EQ(rings[1].radius, 0.5);
    EXPECT_EQ(rings[1].circulation, -1.0);
    ASSERT_EQ(d.spec.regions.size(), 2u);
    EXPECT_EQ(d.spec.regions[0].name, "z");
    EXPECT_EQ(d.spec.regions[0].shape, RegionShape::cylinder);
    EXPECT_LT((d.spec.regions[0].axis - Vec3(0.6, 0, 0.8)).norm(), 1e-15);
    EXPECT_FALSE(d.spec.regions[0].length);
    EXPECT_EQ(d.spec.regions[1].name, "y");
    EXPECT_EQ(d.spec.regions[1].seedParticles, false);
    EXPECT_FALSE(d.spec.regions[1].U);
}

TEST(SetFieldsDict, RejectsAKeyOfAnotherTypeNamingFileAndKey) {
    test::TempDir dir;
    test::writeText(dir.path / "system/controlDict",
                    "application = lbm3d\nendTime = 1\ndeltaT = 0.1\nwriteInterval = 1\n");
    test::writeText(dir.path / "system/meshDict", "cells = 4 4 4\nlength = 1 1 1\n");
    test::writeText(dir.path / "system/setFieldsDict", "[initial]\ntype = abc\nU0 = 2\n");
    CommandLine cl;
    cl.caseDir = dir.path;
    cl.applications = applicationNames();
    const Case c(cl);
    try {
        readSetFieldsDict(c);
        FAIL() << "accepted U0 with type = abc";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("setFieldsDict:3"), std::string::npos) << what;
        EXPECT_NE(what.find("initial.U0"), std::string::npos) << what;
    }
}
