// The vortex methods' building blocks, each against a property theory fixes: the velocity solve
// inverts the curl to round-off, the vorticity stays solenoidal to round-off through stretching
// and remeshing, the kernels reproduce the polynomials of their order, PSE conserves
// circulation and diffuses a mode at ν k², and the diagnostics' formulas are exact where their
// order says.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/Loop.hpp"
#include "spectral/Spectral.hpp"
#include "vortex/CovectorStep.hpp"
#include "vortex/Pse.hpp"
#include "vortex/VicStep.hpp"
#include "vortex/VortexDiagnostics.hpp"
#include "vortex/VortexTransfer.hpp"

using namespace fieldkit;
using namespace fieldkit::vortex;

namespace {

constexpr double twoPi = 2 * std::numbers::pi;

Grid periodicBox(int n, int nz = -1) {
    return Grid({n, n, nz < 0 ? n : nz}, Vec3::Zero(), Vec3(twoPi, twoPi, twoPi));
}

// ABC flow (METHODS §7), k = 1, A = B = C = 1.
void abc(const Grid& g, VectorField& u) {
    loopSerial(g.global(), [&](int i, int j, int k) {
        const Vec3 x = g.cellCentre(i, j, k);
        u(i, j, k, 0) = std::sin(x[2]) + std::cos(x[1]);
        u(i, j, k, 1) = std::sin(x[0]) + std::cos(x[2]);
        u(i, j, k, 2) = std::sin(x[1]) + std::cos(x[0]);
    });
}

// A field with every kind of mode the solver meets: a 3D Taylor-Green flow plus a shifted
// second harmonic (not Beltrami, so stretching does work).
void mixedFlow(const Grid& g, VectorField& u) {
    loopSerial(g.global(), [&](int i, int j, int k) {
        const Vec3 x = g.cellCentre(i, j, k);
        u(i, j, k, 0) =
            std::sin(x[0]) * std::cos(x[1]) * std::cos(x[2]) + 0.3 * std::cos(2 * x[1] + 1);
        u(i, j, k, 1) =
            -std::cos(x[0]) * std::sin(x[1]) * std::cos(x[2]) + 0.2 * std::sin(2 * x[2]);
        u(i, j, k, 2) = 0.4 * std::cos(x[0] + 2 * x[1]);
    });
}

double maxAbs(const Field<double>& f) {
    double m = 0;
    for (std::int64_t q = 0; q < f.size(); ++q) m = std::max(m, std::abs(f.data()[q]));
    return m;
}

double maxDifference(const Field<double>& a, const Field<double>& b) {
    double m = 0;
    for (std::int64_t q = 0; q < a.size(); ++q)
        m = std::max(m, std::abs(a.data()[q] - b.data()[q]));
    return m;
}

double spectralDivergence(const VectorField& f) {
    Spectral sp(f.grid(), FftPlanner::estimate);
    ScalarField div(f.grid(), 1);
    sp.divergence(f, div);
    return maxAbs(div);
}

} // namespace

TEST(VelocityFromVorticity, AbcVelocityToVorticityAndBackIsRoundOff) {
    const Grid g = periodicBox(24);
    VectorField u(g, 3), omega(g, 3), back(g, 3);
    GradientField grad = makeGradientField(g);
    abc(g, u);
    Spectral sp(g, FftPlanner::estimate, {});
    sp.velocityGradient(u, grad);
    vorticityFromGradient(grad, omega);
    EXPECT_LT(maxDifference(omega, u), 1e-13 * maxAbs(u)); // ω = k u with k = 1
    sp.velocityFromVorticity(omega, {true, 0, 0}, Vec3::Zero(), back, grad);
    EXPECT_LT(maxDifference(back, u), 1e-13 * maxAbs(u));
}

TEST(VelocityFromVorticity, GradientTraceIsZeroAndMeanFlowIsAdded) {
    const Grid g = periodicBox(16);
    VectorField u(g, 3), omega(g, 3);
    GradientField grad = makeGradientField(g);
    mixedFlow(g, u);
    Spectral sp(g, FftPlanner::estimate, {});
    sp.project(u, {false, 0, 0}, Vec3(0.5, -1, 2));
    const double mean = parallelSum(g.global(), [&](int i, int j, int k) { return u(i, j, k, 2); });
    EXPECT_NEAR(mean / double(g.cellCount()), 2.0, 1e-14);
    sp.velocityGradient(u, grad);
    const double trace = parallelMax(g.global(), [&](int i, int j, int k) {
        return std::abs(grad(i, j, k, 0) + grad(i, j, k, 4) + grad(i, j, k, 8));
    });
    EXPECT_LT(trace, 1e-14);
}

TEST(Dealiasing, TwoThirdsRuleRemovesExactlyTheModesAboveNOverThree) {
    const Grid g = periodicBox(12, 1); // 2D: modes m = 3 kept (9 < 12), m = 4 removed
    VectorField f(g, 3), keep(g, 3);
    loopSerial(g.global(), [&](int i, int j, int k) {
        const Vec3 x = g.cellCentre(i, j, k);
        keep(i, j, k, 2) = std::cos(3 * x[0]) + std::sin(3 * x[1]);
        f(i, j, k, 2) = keep(i, j, k, 2) + std::cos(4 * x[0]) * std::sin(2 * x[1]);
    });
    Spectral sp(g, FftPlanner::estimate, {});
    sp.project(f, {true, 0, 0}, Vec3::Zero());
    EXPECT_LT(maxDifference(f, keep), 1e-14);
}

TEST(VortexInCell, VorticityStaysSolenoidalAfterStretchingAndRemeshing) {
    const Grid g = periodicBox(16);
    VectorField u(g, 3), omega(g, 3);
    GradientField grad = makeGradientField(g);
    mixedFlow(g, u);
    Spectral sp(g, FftPlanner::estimate, {});
    sp.velocityGradient(u, grad);
    vorticityFromGradient(grad, omega);
    Settings settings;
    settings.remeshInterval = 2;
    VicState s(g);
    particlesFromVorticity(s, sp, settings, omega, 1.0, 0.0, 0.0);
    const double scale = maxAbs(s.omega);
    for (int step = 1; step <= 2; ++step) {
        vicStep(s, sp, settings, 0.0, 1.0, 0.05, step % settings.remeshInterval == 0);
        EXPECT_LT(spectralDivergence(s.omega), 1e-12 * scale) << "step " << step;
    }
    // After the remesh the particles themselves carry solenoidal vorticity.
    VectorField carried(g, 3);
    spreadVorticity(s.particles, carried);
    EXPECT_LT(spectralDivergence(carried), 1e-12 * scale);
    EXPECT_GT(maxDifference(carried, omega), 1e-3 * scale); // and the flow did change
}

TEST(InterpolationKernels, ReproducePolynomialsOfTheirOrder) {
    // Lagrange through W nodes reproduces degree W - 1; M4' degree 2, not 3.
    auto error = [](auto kernel, int degree) {
        using K = decltype(kernel);
        double worst = 0;
        for (double t0 = 0.0; t0 < 1.0; t0 += 0.13) {
            const double t = t0 + K::width / 2 - 1;
            double w[K::width];
            K::weights(t, w);
            double sum = 0;
            for (int a = 0; a < K::width; ++a) sum += w[a] * std::pow(a - t + 0.3, degree);
            worst = std::max(worst, std::abs(sum - std::pow(0.3, degree)));
        }
        return worst;
    };
    for (int d = 0; d <= 5; ++d) EXPECT_LT(error(LagrangeKernel<6>{}, d), 1e-12) << d;
    for (int d = 0; d <= 3; ++d) EXPECT_LT(error(LagrangeKernel<4>{}, d), 1e-13) << d;
    for (int d = 0; d <= 2; ++d) EXPECT_LT(error(M4PrimeKernel{}, d), 1e-13) << d;
    EXPECT_GT(error(M4PrimeKernel{}, 3), 1e-3);
    EXPECT_GT(error(LagrangeKernel<4>{}, 4), 1e-3);
}

TEST(Pse, ConservesCirculationAndDiffusesAModeAtNuKSquared) {
    const Grid g = periodicBox(32, 1);
    VectorField omega(g, 3), u(g, 3);
    loopSerial(g.global(), [&](int i, int j, int k) {
        const Vec3 x = g.cellCentre(i, j, k);
        omega(i, j, k, 2) = std::cos(2 * x[0]) * std::cos(x[1]) + 0.1;
    });
    ParticleSet p;
    particlesOnGrid(omega, u, 1.0, p);
    PointArrays rate;
    for (auto& r : rate) r.assign(p.size(), 0.0);
    const double nu = 0.01;
    addPseRate(p.x, p.alpha, g, nu, rate);
    double total = 0, scale = 0, worst = 0;
    const double k2 = 5.0; // |k|² of the mode (2, 1)
    for (std::size_t q = 0; q < p.size(); ++q) {
        total += rate[2][q];
        scale += std::abs(rate[2][q]);
        const double expected = -nu * k2 * (p.alpha[2][q] - 0.1 * g.cellVolume());
        worst = std::max(worst, std::abs(rate[2][q] - expected));
    }
    EXPECT_LT(std::abs(total), 1e-13 * scale); // antisymmetric exchange
    // Second order in eps = dx: the Gaussian's symbol is (4/eps²)(exp(-k² eps²/4) - 1), i.e.
    // -k² (1 - k² eps²/8 + ...); the lattice quadrature adds about e^(-pi²) ~ 5e-5.
    const double dx = g.spacing(0);
    EXPECT_LT(worst, nu * k2 * g.cellVolume() * (k2 * dx * dx / 8 * 1.1 + 1e-4));
}

TEST(EnergyRate, SecondOrderDifferenceIsExactForQuadraticEnergy) {
    EnergyRate r;
    auto E = [](double t) { return 2.0 - 0.3 * t + 0.05 * t * t; };
    EXPECT_TRUE(std::isnan(r.add(0.0, E(0.0))));
    EXPECT_NEAR(r.add(0.1, E(0.1)), 0.3 - 0.05 * 0.1, 1e-12); // first order: midpoint rate
    for (double t : {0.25, 0.3, 0.7})
        EXPECT_NEAR(r.add(t, E(t)), 0.3 - 0.1 * t, 1e-12) << t; // unequal steps
    EnergyRate restored;
    restored.restore(r.history());
    EXPECT_EQ(restored.add(0.8, E(0.8)), r.add(0.8, E(0.8)));
}

TEST(CentroidTracker, FollowsABlobAcrossThePeriodicFace) {
    const Grid g = periodicBox(32);
    VectorField omega(g, 3);
    CentroidTracker tracker;
    const double L = twoPi;
    for (int n = 0; n <= 12; ++n) {
        const double zc = 0.6 * L + 0.1 * L * n; // crosses z = L at n = 4
        loopSerial(g.global(), [&](int i, int j, int k) {
            const Vec3 d = g.minimumImage(g.cellCentre(i, j, k), Vec3(L / 2, L / 2, zc));
            omega(i, j, k, 0) = std::exp(-d.squaredNorm() / 0.5);
        });
        const Vec3 c = tracker.update(omega);
        EXPECT_NEAR(c[2], zc, 1e-9) << n;
        EXPECT_NEAR(c[0], L / 2, 1e-9);
    }
}

TEST(Covector, FourthOrderCentralGradientIsFourthOrder) {
    auto errorAt = [](int n) {
        const Grid g = periodicBox(n);
        VectorField d(g, 3);
        GradientField grad = makeGradientField(g);
        loopSerial(g.global(), [&](int i, int j, int k) {
            d(i, j, k, 1) = std::sin(g.cellCentre(i, j, k)[0]);
        });
        centralGradient4(d, grad);
        double e = 0;
        loopSerial(g.global(), [&](int i, int j, int k) {
            e = std::max(e, std::abs(grad(i, j, k, 3) - std::cos(g.cellCentre(i, j, k)[0])));
        });
        return e;
    };
    const double order = std::log2(errorAt(16) / errorAt(32));
    EXPECT_GT(order, 3.9);
}

TEST(Covector, InviscidAbcStepKeepsTheFlowToInterpolationError) {
    const Grid g = periodicBox(16);
    CovectorState s(g);
    abc(g, s.U);
    Spectral sp(g, FftPlanner::estimate, {});
    covectorDerived(s, sp);
    const VectorField u0 = s.U;
    Settings settings;
    settings.method = Method::covector;
    settings.interpolation = InterpolationKernel::lagrange6;
    for (int n = 0; n < 3; ++n) covectorStep(s, sp, settings, 0.0, 0.1);
    // quintic interpolation: error O(dx^6) per step, (2π/16)^6 ≈ 4e-3 times a small constant
    EXPECT_LT(maxDifference(s.U, u0), 1e-3 * maxAbs(u0));
    EXPECT_LT(spectralDivergence(s.U), 1e-12 * maxAbs(u0));
}

TEST(VortexTransfer, CellCentreShortcutEqualsTheGeneralKernelPathToRoundOff) {
    // Points at the cell centres in node order take the copy path; the same points in reverse
    // order take the kernel path. Both must agree to round-off (the kernels interpolate).
    const Grid g = periodicBox(8);
    VectorField u(g, 3), omega(g, 3), spreadFast(g, 3), spreadGeneral(g, 3);
    mixedFlow(g, u);
    Spectral sp(g, FftPlanner::estimate, {});
    GradientField grad = makeGradientField(g);
    sp.velocityGradient(u, grad);
    vorticityFromGradient(grad, omega);
    ParticleSet p;
    particlesOnGrid(omega, u, 1.0, p);
    ASSERT_TRUE(onCellCentres(g, p.x));
    ParticleSet reversed = p;
    const std::size_t n = p.size();
    for (int c = 0; c < 3; ++c)
        for (std::size_t q = 0; q < n; ++q) {
            reversed.x[std::size_t(c)][q] = p.x[std::size_t(c)][n - 1 - q];
            reversed.alpha[std::size_t(c)][q] = p.alpha[std::size_t(c)][n - 1 - q];
        }
    ASSERT_FALSE(onCellCentres(g, reversed.x));
    const double scale = maxAbs(omega);
    spreadVorticity(p, spreadFast);
    spreadVorticity(reversed, spreadGeneral);
    EXPECT_LT(maxDifference(spreadFast, spreadGeneral), 1e-13 * scale);
    EXPECT_LT(maxDifference(spreadFast, omega), 1e-13 * scale);
    for (InterpolationKernel k : {InterpolationKernel::m4prime, InterpolationKernel::lagrange4,
                                  InterpolationKernel::lagrange6}) {
        PointArrays fast, general;
        sampleVector(u, k, p.x, fast);
        sampleVector(u, k, reversed.x, general);
        for (int c = 0; c < 3; ++c)
            for (std::size_t q = 0; q < n; ++q)
                EXPECT_NEAR(fast[std::size_t(c)][q], general[std::size_t(c)][n - 1 - q], 1e-13)
                    << toString(k);
    }
    VelocitySamples fast, general;
    sampleVelocityAndGradient(u, grad, p.x, fast);
    sampleVelocityAndGradient(u, grad, reversed.x, general);
    for (int c = 0; c < 9; ++c)
        for (std::size_t q = 0; q < n; ++q)
            EXPECT_NEAR(fast.grad[std::size_t(c)][q], general.grad[std::size_t(c)][n - 1 - q],
                        1e-13);
}
