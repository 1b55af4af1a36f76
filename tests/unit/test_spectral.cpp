// Spectral: projection, Poisson, derivatives, Biot-Savart, diffusion and the wisdom file.
//
// Tolerances: an FFT round trip of an O(1) field at 32^3 is exact to a few 1e-16 per value
// (error ~ eps log2 N); a derivative multiplies it by at most k_max = π/dx (16 on a 2π box of
// 32 cells), so derivative results are compared with 1e-13 · |field| · k_max, and
// undifferentiated ones with 1e-13 · |field|: 10-100 times the observed round-off, and
// 10^10 times smaller than any discretisation error these tests could confuse with it.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <numbers>
#include <random>

#include <unistd.h>

#include "core/Error.hpp"
#include "core/Field.hpp"
#include "core/Grid.hpp"
#include "spectral/Spectral.hpp"

using namespace fieldkit;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double roundOff = 1e-13;

Grid box(Index3 n, Vec3 length = Vec3::Constant(2 * pi), Vec3 origin = Vec3::Zero()) {
    return Grid(n, origin, length);
}

double maxK(const Grid& g) {
    return pi / g.spacing().minCoeff(); // the largest |k_a| on the grid
}

void setScalar(ScalarField& f, const std::function<double(const Vec3&)>& fn) {
    const Box b = f.interior();
    for (int k = b.lo[2]; k <= b.hi[2]; ++k)
        for (int j = b.lo[1]; j <= b.hi[1]; ++j)
            for (int i = b.lo[0]; i <= b.hi[0]; ++i) f(i, j, k) = fn(f.grid().cellCentre(i, j, k));
}

void setVector(VectorField& f, const std::function<Vec3(const Vec3&)>& fn) {
    const Box b = f.interior();
    for (int k = b.lo[2]; k <= b.hi[2]; ++k)
        for (int j = b.lo[1]; j <= b.hi[1]; ++j)
            for (int i = b.lo[0]; i <= b.hi[0]; ++i) {
                const Vec3 v = fn(f.grid().cellCentre(i, j, k));
                for (int c = 0; c < 3; ++c) f(i, j, k, c) = v[c];
            }
}

// Uniform noise in [-1, 1]: every mode, Nyquist included.
void setRandom(Field<double>& f, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> dist(-1.0, 1.0);
    const Box b = f.interior();
    for (int c = 0; c < f.components(); ++c)
        for (int k = b.lo[2]; k <= b.hi[2]; ++k)
            for (int j = b.lo[1]; j <= b.hi[1]; ++j)
                for (int i = b.lo[0]; i <= b.hi[0]; ++i) f(i, j, k, c) = dist(gen);
}

// A random sum of a few resolved modes (no Nyquist content), for comparisons with stencils.
void setSmoothRandom(Field<double>& f, unsigned seed) {
    std::mt19937 gen(seed);
    const Grid& g = f.grid();
    std::uniform_real_distribution<double> amp(-1.0, 1.0), phase(0.0, 2 * pi);
    f.fill(0.0);
    for (int c = 0; c < f.components(); ++c)
        for (int t = 0; t < 6; ++t) {
            Vec3 k;
            for (int a = 0; a < 3; ++a) {
                const int mMax = (g.cells(a) - 1) / 2; // |m| < n/2
                std::uniform_int_distribution<int> m(-mMax, mMax);
                k[a] = 2 * pi * m(gen) / g.length()[a];
            }
            const double A = amp(gen), p = phase(gen);
            const Box b = f.interior();
            for (int kk = b.lo[2]; kk <= b.hi[2]; ++kk)
                for (int j = b.lo[1]; j <= b.hi[1]; ++j)
                    for (int i = b.lo[0]; i <= b.hi[0]; ++i)
                        f(i, j, kk, c) += A * std::cos(k.dot(g.cellCentre(i, j, kk)) + p);
        }
}

double maxAbs(const Field<double>& f) {
    double m = 0.0;
    const Box b = f.interior();
    for (int c = 0; c < f.components(); ++c)
        for (int k = b.lo[2]; k <= b.hi[2]; ++k)
            for (int j = b.lo[1]; j <= b.hi[1]; ++j)
                for (int i = b.lo[0]; i <= b.hi[0]; ++i) m = std::max(m, std::abs(f(i, j, k, c)));
    return m;
}

double maxDiff(const Field<double>& a, const Field<double>& b) {
    double m = 0.0;
    const Box bx = a.interior();
    for (int c = 0; c < a.components(); ++c)
        for (int k = bx.lo[2]; k <= bx.hi[2]; ++k)
            for (int j = bx.lo[1]; j <= bx.hi[1]; ++j)
                for (int i = bx.lo[0]; i <= bx.hi[0]; ++i)
                    m = std::max(m, std::abs(a(i, j, k, c) - b(i, j, k, c)));
    return m;
}

double mean(const Field<double>& f, int c) {
    double s = 0.0;
    const Box b = f.interior();
    for (int k = b.lo[2]; k <= b.hi[2]; ++k)
        for (int j = b.lo[1]; j <= b.hi[1]; ++j)
            for (int i = b.lo[0]; i <= b.hi[0]; ++i) s += f(i, j, k, c);
    return s / double(b.count());
}

// Second-order central differences on the periodic grid, written independently of Spectral.
double centralD(const Field<double>& f, int i, int j, int k, int c, int axis) {
    const Index3 n = f.grid().cells();
    Index3 p{i, j, k}, m{i, j, k};
    p[axis] = (p[axis] + 1) % n[axis];
    m[axis] = (m[axis] - 1 + n[axis]) % n[axis];
    return (f(p[0], p[1], p[2], c) - f(m[0], m[1], m[2], c)) / (2 * f.grid().spacing(axis));
}

ScalarField centralDivergence(const VectorField& u) {
    ScalarField div = makeScalarField(u.grid());
    const Box b = u.interior();
    for (int k = b.lo[2]; k <= b.hi[2]; ++k)
        for (int j = b.lo[1]; j <= b.hi[1]; ++j)
            for (int i = b.lo[0]; i <= b.hi[0]; ++i)
                div(i, j, k) = centralD(u, i, j, k, 0, 0) + centralD(u, i, j, k, 1, 1) +
                               centralD(u, i, j, k, 2, 2);
    return div;
}

VectorField centralGradient(const ScalarField& phi) {
    VectorField g = makeVectorField(phi.grid());
    const Box b = phi.interior();
    for (int k = b.lo[2]; k <= b.hi[2]; ++k)
        for (int j = b.lo[1]; j <= b.hi[1]; ++j)
            for (int i = b.lo[0]; i <= b.hi[0]; ++i)
                for (int a = 0; a < 3; ++a) g(i, j, k, a) = centralD(phi, i, j, k, 0, a);
    return g;
}

Vec3 abcFlow(const Vec3& x, double k) {
    const double A = 1.0, B = 0.7, C = 0.4;
    return {A * std::sin(k * x[2]) + C * std::cos(k * x[1]),
            B * std::sin(k * x[0]) + A * std::cos(k * x[2]),
            C * std::sin(k * x[1]) + B * std::cos(k * x[0])};
}

Vec3 taylorGreen2d(const Vec3& x) {
    return {std::sin(x[0]) * std::cos(x[1]), -std::cos(x[0]) * std::sin(x[1]), 0.0};
}

} // namespace

// --- projection ------------------------------------------------------------------------------

TEST(SpectralProjection, IsIdempotent) {
    const Grid g = box({32, 32, 32});
    Spectral sp(g, FftPlanner::estimate);
    for (Derivative d : {Derivative::spectral, Derivative::centralDifference}) {
        VectorField u = makeVectorField(g);
        setRandom(u, 1);
        sp.project(u, d);
        VectorField twice = u;
        sp.project(twice, d);
        EXPECT_LT(maxDiff(twice, u), roundOff * maxAbs(u));
    }
}

TEST(SpectralProjection, OutputHasZeroSpectralDivergence) {
    const Grid g = box({32, 32, 32});
    Spectral sp(g, FftPlanner::estimate);
    VectorField u = makeVectorField(g);
    setRandom(u, 2);
    sp.project(u);
    ScalarField div = makeScalarField(g);
    sp.divergence(u, div);
    EXPECT_LT(maxAbs(div), roundOff * maxAbs(u) * maxK(g));
}

TEST(SpectralProjection, CentralDifferenceVariantHasZeroCentralDifferenceDivergence) {
    const Grid g = box({32, 32, 32});
    Spectral sp(g, FftPlanner::estimate);
    VectorField u = makeVectorField(g);
    setRandom(u, 3); // noise: checkerboard and Nyquist modes must be removed too
    sp.project(u, Derivative::centralDifference);
    const double scale = maxAbs(u) / g.spacing(0);
    EXPECT_LT(maxAbs(centralDivergence(u)), roundOff * scale);
    // The exact-k projection does not achieve this (a check that the test can fail).
    VectorField v = makeVectorField(g);
    setRandom(v, 3);
    sp.project(v);
    EXPECT_GT(maxAbs(centralDivergence(v)), 1e-3 * scale);
}

TEST(SpectralProjection, LeavesDivergenceFreeFieldsUnchanged) {
    const Grid g = box({32, 32, 32});
    Spectral sp(g, FftPlanner::estimate);
    for (Derivative d : {Derivative::spectral, Derivative::centralDifference}) {
        VectorField abc = makeVectorField(g);
        setVector(abc, [](const Vec3& x) { return abcFlow(x, 2.0); });
        const VectorField before = abc;
        sp.project(abc, d);
        EXPECT_LT(maxDiff(abc, before), roundOff);
    }
    const Grid g2 = box({32, 32, 1});
    Spectral sp2(g2, FftPlanner::estimate);
    VectorField tg = makeVectorField(g2);
    setVector(tg, taylorGreen2d);
    const VectorField before = tg;
    sp2.project(tg);
    EXPECT_LT(maxDiff(tg, before), roundOff);
    sp2.project(tg, Derivative::centralDifference);
    EXPECT_LT(maxDiff(tg, before), roundOff);
}

TEST(SpectralProjection, KeepsTheMean) {
    const Grid g = box({16, 12, 10}, Vec3(1, 2, 3));
    Spectral sp(g, FftPlanner::estimate);
    for (Derivative d : {Derivative::spectral, Derivative::centralDifference}) {
        VectorField u = makeVectorField(g);
        setRandom(u, 4);
        for (int c = 0; c < 3; ++c)
            for (std::int64_t n = 0; n < u.componentSize(); ++n) u.component(c)[n] += 0.5 * c - 1;
        const VectorField before = u;
        sp.project(u, d);
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean(u, c), mean(before, c), roundOff);
    }
}

TEST(SpectralProjection, ZeroesNyquistAndCheckerboardModes) {
    // (-1)^i and (-1)^(i+j+k) have |k'| = 0 on their Nyquist axes: both variants remove them.
    const Grid g = box({8, 6, 4});
    Spectral sp(g, FftPlanner::estimate);
    for (Derivative d : {Derivative::spectral, Derivative::centralDifference}) {
        VectorField u = makeVectorField(g);
        for (int k = 0; k < 4; ++k)
            for (int j = 0; j < 6; ++j)
                for (int i = 0; i < 8; ++i) {
                    u(i, j, k, 0) = (i % 2 ? -1.0 : 1.0) * std::cos(2 * pi * j / 6);
                    u(i, j, k, 1) = ((i + j + k) % 2 ? -1.0 : 1.0);
                    u(i, j, k, 2) = 2.0 + (k % 2 ? -1.0 : 1.0) * std::sin(2 * pi * i / 8);
                }
        sp.project(u, d);
        for (int k = 0; k < 4; ++k)
            for (int j = 0; j < 6; ++j)
                for (int i = 0; i < 8; ++i) {
                    EXPECT_NEAR(u(i, j, k, 0), 0.0, roundOff);
                    EXPECT_NEAR(u(i, j, k, 1), 0.0, roundOff);
                    EXPECT_NEAR(u(i, j, k, 2), 2.0, roundOff); // only the mean survives
                }
    }
}

TEST(SpectralProjection, RemovesAGradientAndReturnsItsPressure) {
    // u* = ∇φ projects to 0, and p = ρ φ / Δt (mean-free) so that u* − (Δt/ρ)∇p = 0.
    const Grid g = box({32, 24, 16}, Vec3(2 * pi, 4 * pi, 2 * pi), Vec3(-1, 0.5, 2));
    Spectral sp(g, FftPlanner::estimate);
    const double rho = 2.0, dt = 0.1;
    auto phi = [](const Vec3& x) {
        return std::sin(x[0]) * std::cos(x[1]) + 0.5 * std::cos(3 * x[2]);
    };
    VectorField u = makeVectorField(g);
    setVector(u, [](const Vec3& x) {
        return Vec3(std::cos(x[0]) * std::cos(x[1]), -std::sin(x[0]) * std::sin(x[1]),
                    -1.5 * std::sin(3 * x[2]));
    });
    ScalarField p = makeScalarField(g), expected = makeScalarField(g);
    setScalar(expected, [&](const Vec3& x) { return rho / dt * phi(x); });
    sp.project(u, p, rho, dt);
    EXPECT_LT(maxAbs(u), roundOff * maxK(g));
    EXPECT_LT(maxDiff(p, expected), roundOff * maxAbs(expected));
}

TEST(SpectralProjection, CentralDifferenceVariantReturnsThePressureOfADiscreteGradient) {
    // u* = central gradient of a smooth random φ: the k' projection removes it all, and its
    // pressure is ρ (φ − mean φ) / Δt to round-off.
    const Grid g = box({24, 20, 16});
    Spectral sp(g, FftPlanner::estimate);
    const double rho = 1.5, dt = 0.02;
    ScalarField phi = makeScalarField(g);
    setSmoothRandom(phi, 5);
    VectorField u = centralGradient(phi);
    ScalarField p = makeScalarField(g), expected = makeScalarField(g);
    const double m = mean(phi, 0);
    for (std::int64_t n = 0; n < phi.size(); ++n)
        expected.data()[n] = rho / dt * (phi.data()[n] - m);
    sp.project(u, p, rho, dt, Derivative::centralDifference);
    EXPECT_LT(maxAbs(u), roundOff * maxAbs(phi) / g.spacing(0));
    EXPECT_LT(maxDiff(p, expected), roundOff * maxAbs(expected));
}

// --- Poisson ---------------------------------------------------------------------------------

TEST(SpectralPoisson, ConsistentLaplacianResidualIsAtRoundOff) {
    // rhs = (central div of central grad of φ0) + a constant: in the range of the discrete
    // Laplacian but for its mean, which the solve ignores. Odd axes have no Nyquist mode, so
    // there φ0 is full noise; on even axes the Nyquist modes are not solved for (METHODS §0),
    // so there φ0 is a random sum of resolved modes.
    for (const Index3 n : {Index3{31, 31, 31}, Index3{32, 32, 32}}) {
        const Grid g = box(n);
        Spectral sp(g, FftPlanner::estimate);
        ScalarField phi0 = makeScalarField(g);
        if (n[0] % 2)
            setRandom(phi0, 6);
        else
            setSmoothRandom(phi0, 6);
        ScalarField rhs = centralDivergence(centralGradient(phi0));
        for (std::int64_t m = 0; m < rhs.size(); ++m) rhs.data()[m] += 3.0;
        ScalarField phi = makeScalarField(g);
        sp.solvePoisson(rhs, phi, Derivative::centralDifference);
        const ScalarField lap = centralDivergence(centralGradient(phi));
        double residual = 0.0;
        for (std::int64_t m = 0; m < rhs.size(); ++m)
            residual = std::max(residual, std::abs(lap.data()[m] - (rhs.data()[m] - 3.0)));
        EXPECT_LT(residual, roundOff * maxAbs(rhs)) << n[0];
        EXPECT_NEAR(mean(phi, 0), 0.0, roundOff) << n[0];
    }
}

TEST(SpectralPoisson, SpectralSolveIsExactForATrigonometricRhs) {
    const Grid g = box({32, 24, 20}, Vec3(2 * pi, 4 * pi, pi), Vec3(0.3, -2, 1));
    Spectral sp(g, FftPlanner::estimate);
    // lap(sin 2x cos(y/2) + cos 4z) = −(4 + 1/4) sin 2x cos(y/2) − 16 cos 4z; plus a mean of 5.
    ScalarField rhs = makeScalarField(g), expected = makeScalarField(g), phi = makeScalarField(g);
    setScalar(rhs, [](const Vec3& x) {
        return -4.25 * std::sin(2 * x[0]) * std::cos(0.5 * x[1]) - 16 * std::cos(4 * x[2]) + 5;
    });
    setScalar(expected, [](const Vec3& x) {
        return std::sin(2 * x[0]) * std::cos(0.5 * x[1]) + std::cos(4 * x[2]);
    });
    sp.solvePoisson(rhs, phi);
    EXPECT_LT(maxDiff(phi, expected), roundOff * maxAbs(rhs));
}

// --- derivatives -----------------------------------------------------------------------------

TEST(SpectralDerivatives, GradientAndDivergenceOfTrigFunctionsAreExact) {
    const Grid g = box({32, 16, 24}, Vec3(2 * pi, pi, 3 * pi), Vec3(-3, 1, 0.25));
    Spectral sp(g, FftPlanner::estimate);
    ScalarField phi = makeScalarField(g), div = makeScalarField(g),
                divExpected = makeScalarField(g);
    setScalar(phi, [](const Vec3& x) {
        return std::sin(3 * x[0]) * std::cos(2 * x[1]) + std::sin(x[2] / 1.5);
    });
    VectorField grad = makeVectorField(g), gradExpected = makeVectorField(g);
    setVector(gradExpected, [](const Vec3& x) {
        return Vec3(3 * std::cos(3 * x[0]) * std::cos(2 * x[1]),
                    -2 * std::sin(3 * x[0]) * std::sin(2 * x[1]), std::cos(x[2] / 1.5) / 1.5);
    });
    sp.gradient(phi, grad);
    EXPECT_LT(maxDiff(grad, gradExpected), roundOff * maxK(g));
    // div ∇φ = lap φ
    setScalar(divExpected, [](const Vec3& x) {
        return -13 * std::sin(3 * x[0]) * std::cos(2 * x[1]) - std::sin(x[2] / 1.5) / 2.25;
    });
    sp.divergence(gradExpected, div);
    EXPECT_LT(maxDiff(div, divExpected), roundOff * maxK(g) * maxK(g));
}

TEST(SpectralDerivatives, CentralDifferenceVariantsMatchTheStencils) {
    const Grid g = box({20, 18, 15}, Vec3(1, 2, 1.5), Vec3(0.5, 0, -1));
    Spectral sp(g, FftPlanner::estimate);
    ScalarField phi = makeScalarField(g), div = makeScalarField(g);
    setSmoothRandom(phi, 7);
    VectorField grad = makeVectorField(g), u = makeVectorField(g);
    sp.gradient(phi, grad, Derivative::centralDifference);
    const double k = 1.0 / g.spacing().minCoeff();
    EXPECT_LT(maxDiff(grad, centralGradient(phi)), roundOff * maxAbs(phi) * k);
    setSmoothRandom(u, 8);
    sp.divergence(u, div, Derivative::centralDifference);
    EXPECT_LT(maxDiff(div, centralDivergence(u)), roundOff * maxAbs(u) * k);
}

TEST(SpectralDerivatives, CurlOfAbcFlowIsKTimesTheVelocity) {
    const Grid g = box({32, 32, 32});
    Spectral sp(g, FftPlanner::estimate);
    const double k = 3.0;
    VectorField u = makeVectorField(g), omega = makeVectorField(g), expected = makeVectorField(g);
    setVector(u, [&](const Vec3& x) { return abcFlow(x, k); });
    setVector(expected, [&](const Vec3& x) -> Vec3 { return k * abcFlow(x, k); });
    sp.curl(u, omega);
    EXPECT_LT(maxDiff(omega, expected), roundOff * maxK(g));
    // In place (omega aliases u) gives the same.
    sp.curl(u, u);
    EXPECT_LT(maxDiff(u, expected), roundOff * maxK(g));
}

TEST(SpectralDerivatives, CurlOfVelocityFromVorticityIsTheSolenoidalVorticity) {
    const Grid g = box({32, 32, 32});
    Spectral sp(g, FftPlanner::estimate);
    VectorField omega = makeVectorField(g), u = makeVectorField(g), back = makeVectorField(g);
    setRandom(omega, 9); // neither solenoidal nor mean-free
    sp.velocityFromVorticity(omega, u);
    sp.curl(u, back);
    // The solenoidal, mean-free part of omega: project, then drop the mean.
    VectorField solenoidal = omega;
    sp.project(solenoidal);
    for (int c = 0; c < 3; ++c) {
        const double m = mean(solenoidal, c);
        for (std::int64_t n = 0; n < solenoidal.componentSize(); ++n)
            solenoidal.component(c)[n] -= m;
    }
    EXPECT_LT(maxDiff(back, solenoidal), roundOff * maxAbs(omega));
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean(u, c), 0.0, roundOff);
    // ABC: ω = k u, so the inversion returns u.
    VectorField abc = makeVectorField(g), w = makeVectorField(g);
    setVector(abc, [](const Vec3& x) { return abcFlow(x, 2.0); });
    setVector(w, [](const Vec3& x) -> Vec3 { return 2.0 * abcFlow(x, 2.0); });
    sp.velocityFromVorticity(w, w);
    EXPECT_LT(maxDiff(w, abc), roundOff);
}

// --- diffusion -------------------------------------------------------------------------------

TEST(SpectralDiffusion, MultipliesASingleModeByTheViscousFactor) {
    const Grid g = box({16, 12, 10}, Vec3(2, 3, 4), Vec3(1, 1, 1));
    Spectral sp(g, FftPlanner::estimate);
    const double nu = 0.01, dt = 0.5;
    const Vec3 k(2 * pi * 3 / 2, 2 * pi * 2 / 3, 2 * pi * -4 / 4);
    const double factor = std::exp(-nu * k.squaredNorm() * dt);
    auto mode = [&](const Vec3& x) { return std::cos(k.dot(x) + 0.3); };
    ScalarField s = makeScalarField(g), expected = makeScalarField(g);
    setScalar(s, mode);
    setScalar(expected, [&](const Vec3& x) { return factor * mode(x); });
    sp.diffuse(s, nu, dt);
    EXPECT_LT(maxDiff(s, expected), roundOff);
    VectorField u = makeVectorField(g), ue = makeVectorField(g);
    setVector(u, [&](const Vec3& x) { return Vec3(mode(x), 2 * mode(x), 1.0); });
    setVector(ue, [&](const Vec3& x) { return Vec3(factor * mode(x), 2 * factor * mode(x), 1.0); });
    sp.diffuse(u, nu, dt);
    EXPECT_LT(maxDiff(u, ue), roundOff);
}

TEST(SpectralDiffusion, DampsRatherThanZeroesTheNyquistMode) {
    const Grid g = box({8, 1, 1}, Vec3(1, 1, 1));
    Spectral sp(g, FftPlanner::estimate);
    const double nu = 1e-3, dt = 0.1, k = pi / g.spacing(0);
    ScalarField s = makeScalarField(g);
    for (int i = 0; i < 8; ++i) s(i, 0, 0) = i % 2 ? -1.0 : 1.0;
    sp.diffuse(s, nu, dt);
    for (int i = 0; i < 8; ++i)
        EXPECT_NEAR(s(i, 0, 0), (i % 2 ? -1.0 : 1.0) * std::exp(-nu * k * k * dt), roundOff);
}

// --- grids and fields ------------------------------------------------------------------------

TEST(SpectralGrids, NonCubicBoxWithOriginAndOddCellCounts) {
    const Grid g = box({15, 9, 7}, Vec3(3, 1, 2), Vec3(-1, 2, 0.5));
    Spectral sp(g, FftPlanner::estimate);
    VectorField u = makeVectorField(g);
    setRandom(u, 10);
    sp.project(u);
    ScalarField div = makeScalarField(g);
    sp.divergence(u, div);
    EXPECT_LT(maxAbs(div), roundOff * maxAbs(u) * maxK(g));
    VectorField v = makeVectorField(g);
    setRandom(v, 11); // odd axes have no Nyquist mode: the CD projection keeps nothing back
    sp.project(v, Derivative::centralDifference);
    EXPECT_LT(maxAbs(centralDivergence(v)), roundOff * maxAbs(v) * maxK(g));
    // The highest resolved modes of odd axes, m = ±(n-1)/2, are solved exactly too.
    const Vec3 k(2 * pi * 7 / 3, 2 * pi * 4 / 1, 2 * pi * -3 / 2);
    ScalarField rhs = makeScalarField(g), phi = makeScalarField(g), expected = makeScalarField(g);
    setScalar(expected, [&](const Vec3& x) { return std::sin(k.dot(x)); });
    setScalar(rhs, [&](const Vec3& x) { return -k.squaredNorm() * std::sin(k.dot(x)); });
    sp.solvePoisson(rhs, phi);
    // The reference sin(k·x) itself is rounded by eps |k·x|, and |k·x| reaches ~130 here.
    const double phase = k.norm() * (g.origin().norm() + g.length().norm());
    EXPECT_LT(maxDiff(phi, expected), roundOff * phase);
}

TEST(SpectralGrids, TwoDimensionalGridsWork) {
    const Grid g = box({32, 32, 1}, Vec3(2 * pi, 2 * pi, 0.1));
    Spectral sp(g, FftPlanner::estimate);
    VectorField u = makeVectorField(g);
    setRandom(u, 12);
    for (std::int64_t n = 0; n < u.componentSize(); ++n) u.component(2)[n] = 0.0;
    sp.project(u);
    ScalarField div = makeScalarField(g);
    sp.divergence(u, div);
    EXPECT_LT(maxAbs(div), roundOff * maxK(g));
    for (std::int64_t n = 0; n < u.componentSize(); ++n) EXPECT_EQ(u.component(2)[n], 0.0);
    // 2D Taylor-Green: ω_z = 2 sin x sin y, and back.
    VectorField tg = makeVectorField(g), omega = makeVectorField(g), back = makeVectorField(g);
    setVector(tg, taylorGreen2d);
    sp.curl(tg, omega);
    for (int j = 0; j < 32; ++j)
        for (int i = 0; i < 32; ++i) {
            const Vec3 x = g.cellCentre(i, j, 0);
            EXPECT_NEAR(omega(i, j, 0, 2), 2 * std::sin(x[0]) * std::sin(x[1]), roundOff * maxK(g));
        }
    sp.velocityFromVorticity(omega, back);
    EXPECT_LT(maxDiff(back, tg), roundOff);
}

TEST(SpectralGrids, SingleCellAxesWork) {
    // nx = 1: the x axis carries only the mean.
    const Grid g = box({1, 16, 8}, Vec3(0.5, 2 * pi, 2 * pi));
    Spectral sp(g, FftPlanner::estimate);
    ScalarField rhs = makeScalarField(g), phi = makeScalarField(g), expected = makeScalarField(g);
    setScalar(expected, [](const Vec3& x) { return std::cos(3 * x[1]) * std::sin(2 * x[2]); });
    setScalar(rhs, [](const Vec3& x) { return -13 * std::cos(3 * x[1]) * std::sin(2 * x[2]); });
    sp.solvePoisson(rhs, phi);
    EXPECT_LT(maxDiff(phi, expected), roundOff * 13);
    VectorField u = makeVectorField(g);
    setRandom(u, 13);
    sp.project(u);
    ScalarField div = makeScalarField(g);
    sp.divergence(u, div);
    EXPECT_LT(maxAbs(div), roundOff * maxK(g));
    const Grid one = box({1, 1, 1});
    Spectral sp1(one, FftPlanner::estimate);
    VectorField c = makeVectorField(one);
    c(0, 0, 0, 0) = 2.5;
    sp1.project(c);
    EXPECT_DOUBLE_EQ(c(0, 0, 0, 0), 2.5);
}

TEST(SpectralFields, GhostLayersAreUntouchedAndResultsMatch) {
    const Grid g = box({16, 12, 10});
    Spectral sp(g, FftPlanner::estimate);
    VectorField plain = makeVectorField(g);
    setRandom(plain, 14);
    VectorField ghosted = makeVectorField(g, "u", 2);
    ghosted.fill(-7.0);
    const Box b = g.global();
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k <= b.hi[2]; ++k)
            for (int j = 0; j <= b.hi[1]; ++j)
                for (int i = 0; i <= b.hi[0]; ++i) ghosted(i, j, k, c) = plain(i, j, k, c);
    sp.project(plain);
    sp.project(ghosted);
    const Box all = ghosted.allocated();
    for (int c = 0; c < 3; ++c)
        for (int k = all.lo[2]; k <= all.hi[2]; ++k)
            for (int j = all.lo[1]; j <= all.hi[1]; ++j)
                for (int i = all.lo[0]; i <= all.hi[0]; ++i) {
                    if (b.contains(i, j, k))
                        ASSERT_EQ(ghosted(i, j, k, c), plain(i, j, k, c)); // same plan, same bits
                    else
                        ASSERT_EQ(ghosted(i, j, k, c), -7.0);
                }
}

TEST(SpectralFields, RoundTripIsNTimesTheInput) {
    const Grid g = box({9, 8, 6});
    Spectral sp(g, FftPlanner::estimate);
    VectorField in = makeVectorField(g), out = makeVectorField(g, "out", 1);
    setRandom(in, 15);
    sp.roundTripUnnormalised(in, out);
    const double n = double(g.cellCount());
    for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 6; ++k)
            for (int j = 0; j < 8; ++j)
                for (int i = 0; i < 9; ++i)
                    EXPECT_NEAR(out(i, j, k, c), n * in(i, j, k, c), roundOff * n);
}

TEST(SpectralFields, RejectsNonPeriodicGridsAndMismatchedFields) {
    std::array<FaceCondition, 6> faces{};
    faces[ymin].kind = faces[ymax].kind = BoundaryKind::wall;
    EXPECT_THROW(
        (void)Spectral(Grid({8, 8, 8}, Vec3::Zero(), Vec3::Ones(), faces), FftPlanner::estimate),
        std::invalid_argument);
    Spectral sp(box({8, 8, 8}), FftPlanner::estimate);
    VectorField wrongSize = makeVectorField(box({8, 8, 4}));
    EXPECT_THROW(sp.project(wrongSize), std::invalid_argument);
    ScalarField scalar = makeScalarField(box({8, 8, 8}));
    EXPECT_THROW(sp.project(scalar), std::invalid_argument);
}

TEST(SpectralFields, IsMovable) {
    const Grid g = box({8, 8, 8});
    Spectral a(g, FftPlanner::estimate);
    Spectral b(std::move(a));
    Spectral c(box({4, 4, 4}), FftPlanner::estimate);
    c = std::move(b);
    EXPECT_EQ(c.grid().cells(), g.cells());
    VectorField u = makeVectorField(g);
    setVector(u, [](const Vec3& x) { return abcFlow(x, 1.0); });
    const VectorField before = u;
    c.project(u);
    EXPECT_LT(maxDiff(u, before), roundOff);
}

// --- wisdom ----------------------------------------------------------------------------------

// Pins the OpenMP thread count for one scope.
struct OmpThreads {
    int saved = omp_get_max_threads();
    explicit OmpThreads(int n) { omp_set_num_threads(n); }
    ~OmpThreads() { omp_set_num_threads(saved); }
};

TEST(SpectralWisdom, FileRoundTripGivesBitIdenticalResults) {
    namespace fs = std::filesystem;
    // One thread: FFTW_MEASURE times thousands of candidate executions, and threaded ones stall
    // for seconds on an oversubscribed machine (a CI box running tests in parallel). The file
    // round trip does not depend on the thread count.
    const OmpThreads single(1);
    const fs::path dir =
        fs::temp_directory_path() / ("fieldkit_wisdom_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path file = dir / "fftw.wisdom";
    const Grid g = box({12, 10, 8}); // small: FFTW_MEASURE times every candidate plan
    VectorField input = makeVectorField(g);
    setRandom(input, 16);

    Spectral::forgetWisdom(); // as a fresh process
    VectorField first = input;
    {
        Spectral sp(g, FftPlanner::measure, file);
        ASSERT_TRUE(fs::exists(file));
        sp.project(first);
    }
    const auto written = fs::last_write_time(file);
    std::ifstream in(file);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("fftw_wisdom"), std::string::npos);

    Spectral::forgetWisdom(); // the restart: the plan must come from the file
    VectorField second = input;
    Spectral sp(g, FftPlanner::measure, file);
    sp.project(second);
    EXPECT_EQ(std::memcmp(first.data(), second.data(), sizeof(double) * first.size()), 0);
    EXPECT_EQ(fs::last_write_time(file), written); // unchanged wisdom is not rewritten
    int entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++entries;
    EXPECT_EQ(entries, 1); // no temporary file left behind

    std::ofstream(dir / "bad.wisdom") << "not wisdom";
    EXPECT_THROW((void)Spectral(g, FftPlanner::estimate, dir / "bad.wisdom"), InputError);
    fs::remove_all(dir);
}
