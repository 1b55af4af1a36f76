// The transfer kernels of METHODS §1: B-spline support, sign, partition of unity, moments,
// gradients and D_p; the M4' kernel's interpolation and moment properties; footprint wrapping.
//
// Tolerances: a footprint sum adds at most 4³ = 64 products of O(1) factors, each rounded to
// within a few ulps, so round-off stays below 64 ε ≈ 1.4e-14 (relative to the O(1) or O(dx),
// O(dx²) scale of the quantity); an error in a formula shows as O(1e-3) or more.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "particles/Kernels.hpp"
#include "particles/Stencil.hpp"

using namespace fieldkit;

namespace {

constexpr double roundOff = 64 * 2.2e-16;

// Non-cubic spacing (dx = 0.25, 0.5, 0.3) and one periodic axis with a single cell.
Grid anisotropicGrid() { return Grid({8, 4, 1}, Vec3(-1.0, 0.5, 2.0), Vec3(2.0, 2.0, 0.3)); }

std::vector<Vec3> randomPositions(const Grid& g, int n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Vec3> x;
    for (int q = 0; q < n; ++q)
        x.push_back(g.origin() + Vec3(u(rng), u(rng), u(rng)).cwiseProduct(g.length()));
    return x;
}

// Position of footprint entry (a, b, c), unwrapped.
template <int W>
Vec3 entryPosition(const Grid& g, const Stencil<W>& st, int a, int b, int c) {
    const int idx[3] = {st.base[0] + a, st.base[1] + b, st.base[2] + c};
    Vec3 xi;
    for (int d = 0; d < 3; ++d) xi[d] = g.origin()[d] + (idx[d] + 0.5) * g.spacing(d);
    return xi;
}

template <class K>
Stencil<K::width> stencilAt(const Grid& g, const Vec3& x) {
    Stencil<K::width> st;
    computeStencil<K, true>(StencilGrid(g), {x[0], x[1], x[2]}, st);
    return st;
}

// The footprint's weighted moments: Σ w, Σ w (x_i - x_p), Σ w (x_i - x_p)(x_i - x_p)ᵀ,
// Σ ∇w and Σ ∇w (x_i - x_p)ᵀ... all in one pass.
struct Moments {
    double zeroth = 0.0;
    Vec3 first = Vec3::Zero();
    Mat3 second = Mat3::Zero();
    Vec3 gradientSum = Vec3::Zero();
    Mat3 gradientFirst = Mat3::Zero(); // Σ (x_i - x_p) ∇wᵀ
    double minWeight = 1.0;
};

template <int W>
Moments moments(const Grid& g, const Stencil<W>& st, const Vec3& x) {
    Moments m;
    for (int c = 0; c < W; ++c)
        for (int b = 0; b < W; ++b)
            for (int a = 0; a < W; ++a) {
                const double w = st.w[0][a] * st.w[1][b] * st.w[2][c];
                const Vec3 d = entryPosition(g, st, a, b, c) - x;
                const Vec3 grad(st.dw[0][a] * st.w[1][b] * st.w[2][c],
                                st.w[0][a] * st.dw[1][b] * st.w[2][c],
                                st.w[0][a] * st.w[1][b] * st.dw[2][c]);
                m.zeroth += w;
                m.first += w * d;
                m.second += w * d * d.transpose();
                m.gradientSum += grad;
                m.gradientFirst += d * grad.transpose();
                m.minWeight = std::min(m.minWeight, w);
            }
    return m;
}

template <class K>
class BSpline : public ::testing::Test {};
using BSplines = ::testing::Types<LinearBSpline, QuadraticBSpline, CubicBSpline>;
TYPED_TEST_SUITE(BSpline, BSplines);

} // namespace

TYPED_TEST(BSpline, VanishesOutsideItsSupportAndIsNonNegative) {
    using K = TypeParam;
    const double half = 0.5 * K::width; // support |r| < 1, 3/2, 2
    for (double r = -3.0; r <= 3.0; r += 1.0 / 64) {
        EXPECT_GE(K::value(r), 0.0) << r;
        if (std::abs(r) >= half) {
            EXPECT_EQ(K::value(r), 0.0) << r;
        } else {
            EXPECT_GT(K::value(r), 0.0) << r;
        }
    }
}

TYPED_TEST(BSpline, StencilWeightsAreTheKernelAtEachEntryAndNothingIsLeftOutside) {
    using K = TypeParam;
    const Grid g = anisotropicGrid();
    for (const Vec3& x : randomPositions(g, 2000, 1)) {
        const auto st = stencilAt<K>(g, x);
        for (int d = 0; d < 3; ++d) {
            const double s = (x[d] - g.origin()[d]) / g.spacing(d);
            for (int a = 0; a < K::width; ++a) {
                const double r = s - (st.base[d] + a + 0.5);
                EXPECT_NEAR(st.w[d][a], K::value(r), roundOff);
                EXPECT_NEAR(st.offset[d][a], -r * g.spacing(d), roundOff);
            }
            // The nodes just before and after the footprint carry no weight: it is complete.
            EXPECT_EQ(K::value(s - (st.base[d] - 1 + 0.5)), 0.0);
            EXPECT_EQ(K::value(s - (st.base[d] + K::width + 0.5)), 0.0);
        }
    }
}

TYPED_TEST(BSpline, PartitionOfUnityAndZeroFirstMomentOnAnisotropicGridWithOneCellAxis) {
    using K = TypeParam;
    const Grid g = anisotropicGrid();
    for (const Vec3& x : randomPositions(g, 2000, 2)) {
        const auto st = stencilAt<K>(g, x);
        const Moments m = moments(g, st, x);
        EXPECT_GE(m.minWeight, 0.0);
        EXPECT_NEAR(m.zeroth, 1.0, roundOff);
        for (int d = 0; d < 3; ++d) EXPECT_NEAR(m.first[d], 0.0, roundOff * g.spacing(d));
        // The one-cell periodic z axis: every entry wraps onto node 0.
        for (int c = 0; c < K::width; ++c) EXPECT_EQ(st.node[2][c], 0);
    }
}

TYPED_TEST(BSpline, SecondMomentIsTheInertiaDp) {
    using K = TypeParam;
    const Grid g = anisotropicGrid();
    const KernelType type = std::is_same_v<K, LinearBSpline>      ? KernelType::linear
                            : std::is_same_v<K, QuadraticBSpline> ? KernelType::quadratic
                                                                  : KernelType::cubic;
    for (const Vec3& x : randomPositions(g, 500, 3)) {
        const Moments m = moments(g, stencilAt<K>(g, x), x);
        const Mat3 d = kernelInertia(type, g, x);
        const double h2 = g.spacing().squaredNorm();
        EXPECT_LT((m.second - d).cwiseAbs().maxCoeff(), roundOff * h2);
        const Mat3 h2Diagonal = g.spacing().cwiseAbs2().asDiagonal();
        if (type == KernelType::quadratic) {
            EXPECT_LT((d - h2Diagonal / 4).norm(), 1e-15 * h2);
        } else if (type == KernelType::cubic) {
            EXPECT_LT((d - h2Diagonal / 3).norm(), 1e-15 * h2);
        }
    }
}

TYPED_TEST(BSpline, GradientWeightsSumToZeroAndHaveIdentityFirstMoment) {
    using K = TypeParam;
    const Grid g = anisotropicGrid();
    for (const Vec3& x : randomPositions(g, 2000, 4)) {
        const Moments m = moments(g, stencilAt<K>(g, x), x);
        for (int d = 0; d < 3; ++d) EXPECT_NEAR(m.gradientSum[d], 0.0, roundOff / g.spacing(d));
        EXPECT_LT((m.gradientFirst - Mat3::Identity()).cwiseAbs().maxCoeff(), roundOff);
    }
}

TYPED_TEST(BSpline, DerivativesMatchCentralDifferencesOfTheKernel) {
    using K = TypeParam;
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double h = 1e-6; // central difference error O(h²) ~ 1e-12, round-off ε/h ~ 1e-10
    for (int q = 0; q < 1000; ++q) {
        const double s = 3.0 + u(rng);
        const int base = K::base(s);
        const double t = s - 0.5 - base;
        double dn[K::width];
        K::derivatives(t, dn);
        for (int a = 0; a < K::width; ++a) {
            const double r = t - a;
            EXPECT_NEAR(dn[a], (K::value(r + h) - K::value(r - h)) / (2 * h), 1e-8) << r;
        }
    }
}

TEST(Kernels, InertiaOfLinearKernelIsSingularOnANode) {
    const Grid g({4, 4, 4}, Vec3::Zero(), Vec3(1.0, 2.0, 4.0));
    const Mat3 d = kernelInertia(KernelType::linear, g, g.cellCentre(1, 2, 3));
    EXPECT_EQ(d.determinant(), 0.0);
    const Mat3 mid =
        kernelInertia(KernelType::linear, g, g.cellCentre(1, 2, 3) + 0.5 * g.spacing());
    EXPECT_NEAR(mid(1, 1), 0.25 * 0.5 * 0.5, 1e-15);
}

TEST(Footprint, PeriodicEntriesWrapAndWallEntriesAreDropped) {
    std::array<FaceCondition, 6> faces{};
    faces[xmin].kind = faces[xmax].kind = BoundaryKind::wall;
    const Grid g({6, 6, 2}, Vec3::Zero(), Vec3(6, 6, 2), faces);
    const Vec3 x(0.2, 0.2, 1.9); // next to the x wall, the lower y face and the upper z face
    const auto st = stencilAt<CubicBSpline>(g, x);
    EXPECT_EQ(st.base[0], -2);
    EXPECT_EQ(st.w[0][0], 0.0); // nodes -2 and -1 lie beyond the wall
    EXPECT_EQ(st.w[0][1], 0.0);
    EXPECT_EQ(st.node[0][0], 0);
    EXPECT_GT(st.w[0][2], 0.0);
    EXPECT_EQ(st.node[1][0], 4); // -2 wraps to 4, -1 to 5
    EXPECT_EQ(st.node[1][1], 5);
    EXPECT_EQ(st.node[2][3], 1); // base 0, entries 0 1 2 3 -> 0 1 0 1 on two cells
    EXPECT_EQ(st.node[2][2], 0);
    // Next to the upper wall the dropped entry points at the last node, inside the footprint.
    const auto upper = stencilAt<CubicBSpline>(g, Vec3(5.9, 3.0, 1.0));
    EXPECT_EQ(upper.w[0][3], 0.0);
    EXPECT_EQ(upper.node[0][3], 5);
    // Offsets are those of the unwrapped entries, never a minimum image.
    EXPECT_NEAR(st.offset[1][0], -2.0 + 0.5 - 0.2, 1e-15);
    EXPECT_NEAR(st.offset[2][3], 3.5 - 1.9, 1e-15);
}

TEST(Footprint, PositionsOutsideAPeriodicBoxAreTakenModuloTheBox) {
    const Grid g({5, 5, 5}, Vec3::Zero(), Vec3::Ones());
    const Vec3 inside(0.13, 0.57, 0.91);
    const auto a = stencilAt<QuadraticBSpline>(g, inside);
    const auto b = stencilAt<QuadraticBSpline>(g, inside + Vec3(3.0, -2.0, -1.0));
    for (int d = 0; d < 3; ++d)
        for (int e = 0; e < 3; ++e) {
            EXPECT_EQ(a.node[d][e], b.node[d][e]);
            EXPECT_NEAR(a.w[d][e], b.w[d][e], 1e-14);
        }
}

TEST(M4Prime, InterpolatesAtNodes) {
    EXPECT_EQ(M4PrimeKernel::value(0.0), 1.0);
    EXPECT_EQ(M4PrimeKernel::value(1.0), 0.0);
    EXPECT_EQ(M4PrimeKernel::value(-1.0), 0.0);
    EXPECT_EQ(M4PrimeKernel::value(2.0), 0.0);
    EXPECT_EQ(M4PrimeKernel::value(-2.5), 0.0);
    EXPECT_LT(M4PrimeKernel::value(1.5), 0.0); // not non-negative
    // A particle on a cell centre gives weight one to that node and zero to the others.
    const Grid g({6, 6, 6}, Vec3::Zero(), Vec3::Ones());
    Stencil<4> st;
    const Vec3 x = g.cellCentre(2, 3, 4);
    computeStencil<M4PrimeKernel>(StencilGrid(g), {x[0], x[1], x[2]}, st);
    for (int d = 0; d < 3; ++d) {
        const int own = (d == 0 ? 2 : d == 1 ? 3 : 4) - st.base[d];
        for (int a = 0; a < 4; ++a) EXPECT_NEAR(st.w[d][a], a == own ? 1.0 : 0.0, 1e-15);
    }
}

TEST(M4Prime, ConservesMomentsZeroOneAndTwo) {
    const Grid g = anisotropicGrid();
    for (const Vec3& x : randomPositions(g, 2000, 6)) {
        Stencil<4> st;
        computeStencil<M4PrimeKernel, true>(StencilGrid(g), {x[0], x[1], x[2]}, st);
        for (int d = 0; d < 3; ++d) {
            const double s = (x[d] - g.origin()[d]) / g.spacing(d);
            double m0 = 0, m1 = 0, m2 = 0;
            for (int a = 0; a < 4; ++a) {
                EXPECT_NEAR(st.w[d][a], M4PrimeKernel::value(s - (st.base[d] + a + 0.5)), roundOff);
                const double r = st.offset[d][a] / g.spacing(d);
                m0 += st.w[d][a];
                m1 += st.w[d][a] * r;
                m2 += st.w[d][a] * r * r;
            }
            EXPECT_NEAR(m0, 1.0, roundOff);
            EXPECT_NEAR(m1, 0.0, roundOff);
            EXPECT_NEAR(m2, 0.0, roundOff);
        }
    }
}

TEST(M4Prime, DerivativesMatchCentralDifferences) {
    for (double s = 3.0; s < 4.0; s += 1.0 / 97) {
        const double t = s - 0.5 - M4PrimeKernel::base(s);
        double dn[4];
        M4PrimeKernel::derivatives(t, dn);
        for (int a = 0; a < 4; ++a) {
            const double r = t - a, h = 1e-6;
            EXPECT_NEAR(
                dn[a], (M4PrimeKernel::value(r + h) - M4PrimeKernel::value(r - h)) / (2 * h), 1e-8);
        }
    }
}

TEST(Kernels, NamesRoundTrip) {
    for (KernelType k : {KernelType::linear, KernelType::quadratic, KernelType::cubic})
        EXPECT_EQ(kernelTypeFromName(toString(k)), k);
    EXPECT_FALSE(kernelTypeFromName("quintic").has_value());
    EXPECT_EQ(kernelWidth(KernelType::cubic), 4);
}
