// Particle-grid transfers (METHODS §2, §6): what P2G and G2P conserve, what APIC reproduces,
// what PIC loses, how FLIP and the blend relate to PIC, advection order, and the cell sort.
//
// Tolerances: the totals compared below are sums over N = 1e4 particles of footprint sums of
// 27-64 terms, each product rounded to about ε = 1.1e-16. For rounding errors of random sign the
// error of a sum of N·64 terms grows like ε √(N·64) ≈ 1e-13 relative to the sum of magnitudes of
// its terms (observed: 1e-17 to 4e-15), so totals are compared to 1e-13 of that sum. A formula
// error (a dropped or transposed affine term, a wrong D_p, a missing weight) shows as 1e-3 or more.
#include <gtest/gtest.h>
#include <omp.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <random>

#include "core/Loop.hpp"
#include "particles/Interpolation.hpp"
#include "particles/Kernels.hpp"
#include "particles/ParticleSort.hpp"
#include "particles/Transfer.hpp"

using namespace fieldkit;

namespace {

constexpr double relTol = 1e-13;
const KernelType allKernels[] = {KernelType::linear, KernelType::quadratic, KernelType::cubic};

// Periodic, non-cubic spacing (dx = 0.1, 0.2, 0.1).
Grid testGrid() { return Grid({12, 10, 16}, Vec3(-0.4, 0.1, 0.3), Vec3(1.2, 2.0, 1.6)); }

// n random particles with positions in cells [lo, n - lo) on each axis (lo = 3 keeps every
// footprint, at most 2 cells wide each side, clear of the periodic faces), random velocity,
// mass and affine matrix.
ParticleSet randomParticles(const Grid& g, int n, unsigned seed, double lo = 0.0) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0), s(-1.0, 1.0);
    ParticleSet p;
    p.enableAffine();
    for (int q = 0; q < n; ++q) {
        Vec3 x;
        for (int a = 0; a < 3; ++a)
            x[a] = g.origin()[a] + (lo + (g.cells(a) - 2 * lo) * u(rng)) * g.spacing(a);
        p.push_back(x, Vec3(s(rng), s(rng), s(rng)), 0.5 + u(rng));
        Mat3 c;
        for (int r = 0; r < 3; ++r)
            for (int e = 0; e < 3; ++e) c(r, e) = s(rng) / g.spacing(e);
        p.setAffine(p.size() - 1, c);
    }
    return p;
}

struct Totals {
    Vec3 value = Vec3::Zero();
    double magnitude = 0.0; // Σ of |terms|, the scale of its round-off
};

Totals particleMomentum(const ParticleSet& p) {
    Totals t;
    for (std::size_t q = 0; q < p.size(); ++q) {
        t.value += p.mass[q] * p.velocity(q);
        t.magnitude += p.mass[q] * p.velocity(q).norm();
    }
    return t;
}

// METHODS §6: Σ m [(x - x_c) × v + ℓ], ℓ = ε : Bᵀ, B = C D (ℓ = 0 without an affine part).
Totals particleAngularMomentum(const ParticleSet& p, KernelType k, const Grid& g, const Vec3& xc,
                               bool withAffine) {
    Totals t;
    for (std::size_t q = 0; q < p.size(); ++q) {
        const Vec3 r = p.position(q) - xc;
        Vec3 l = r.cross(p.velocity(q));
        t.magnitude += p.mass[q] * r.norm() * p.velocity(q).norm();
        if (withAffine) {
            const Mat3 b = p.affine(q) * kernelInertia(k, g, p.position(q));
            l += Vec3(b(2, 1) - b(1, 2), b(0, 2) - b(2, 0), b(1, 0) - b(0, 1));
            t.magnitude += p.mass[q] * b.norm();
        }
        t.value += p.mass[q] * l;
    }
    return t;
}

Vec3 gridAngularMomentum(const VectorField& mv, const Vec3& xc) {
    Vec3 total = Vec3::Zero();
    loopSerial(mv.interior(), [&](int i, int j, int k) {
        const Vec3 r = mv.grid().cellCentre(i, j, k) - xc;
        total += r.cross(Vec3(mv(i, j, k, 0), mv(i, j, k, 1), mv(i, j, k, 2)));
    });
    return total;
}

VectorField randomVelocityField(const Grid& g, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> s(-1.0, 1.0);
    VectorField u = makeVectorField(g);
    for (std::int64_t n = 0; n < u.size(); ++n) u.data()[n] = s(rng);
    return u;
}

void expectClose(const Vec3& a, const Vec3& b, double scale, const char* what) {
    EXPECT_LE((a - b).norm(), relTol * scale)
        << what << ": " << a.transpose() << " vs " << b.transpose();
}

} // namespace

TEST(ParticleToGrid, ConservesMassAndMomentumForEveryKernelWithAndWithoutAffine) {
    const Grid g = testGrid();
    const ParticleSet p = randomParticles(g, 10000, 1); // footprints wrap across every face
    double mass = 0.0;
    for (double m : p.mass) mass += m;
    const Totals momentum = particleMomentum(p);
    for (KernelType k : allKernels)
        for (bool affine : {false, true}) {
            ScalarField m = makeScalarField(g);
            VectorField mv = makeVectorField(g);
            particleToGridMomentum(p, k, affine, m, mv);
            double gridMass = 0.0;
            Vec3 gridMomentum = Vec3::Zero();
            loopSerial(g.global(), [&](int i, int j, int kk) {
                gridMass += m(i, j, kk);
                gridMomentum += Vec3(mv(i, j, kk, 0), mv(i, j, kk, 1), mv(i, j, kk, 2));
            });
            SCOPED_TRACE(std::string(toString(k)) + (affine ? " affine" : ""));
            EXPECT_NEAR(gridMass, mass, relTol * mass);
            expectClose(gridMomentum, momentum.value, momentum.magnitude, "momentum");
        }
}

TEST(ParticleToGrid, TwoDimensionalGridWithOneCellAxisConservesMassMomentumAndSpin) {
    // A 2D case (cells N N 1): every footprint entry wraps onto the single z layer. Mass and
    // momentum are still conserved, and so is the angular momentum about z, whose lever arms
    // and affine part involve x and y only.
    const Grid g({16, 12, 1}, Vec3::Zero(), Vec3(1.6, 1.2, 0.1));
    const ParticleSet start = randomParticles(g, 10000, 14, 0.0);
    ParticleSet inner; // positions clear of the x and y faces, any z
    inner.enableAffine();
    for (std::size_t q = 0; q < start.size(); ++q) {
        const Vec3 x = start.position(q);
        if (x[0] < 0.3 || x[0] > 1.3 || x[1] < 0.3 || x[1] > 0.9) continue;
        inner.push_back(x, start.velocity(q), start.mass[q]);
        inner.setAffine(inner.size() - 1, start.affine(q));
    }
    const Vec3 xc(0.7, 0.4, 0.05);
    for (KernelType k : allKernels) {
        SCOPED_TRACE(toString(k));
        ParticleSet p = inner;
        ScalarField m = makeScalarField(g);
        VectorField mv = makeVectorField(g), u = makeVectorField(g);
        const Totals before = particleAngularMomentum(p, k, g, xc, true);
        particleToGridMomentum(p, k, true, m, mv);
        double mass = 0.0, gridMass = 0.0;
        for (double mp : p.mass) mass += mp;
        Vec3 gridMomentum = Vec3::Zero();
        loopSerial(g.global(), [&](int i, int j, int kk) {
            gridMass += m(i, j, kk);
            gridMomentum += Vec3(mv(i, j, kk, 0), mv(i, j, kk, 1), mv(i, j, kk, 2));
        });
        const Totals momentum = particleMomentum(p);
        EXPECT_NEAR(gridMass, mass, relTol * mass);
        expectClose(gridMomentum, momentum.value, momentum.magnitude, "momentum");
        EXPECT_NEAR(gridAngularMomentum(mv, xc)[2], before.value[2], relTol * before.magnitude);
        velocityFromMomentum(m, mv, u);
        gridToParticle(p, k, TransferScheme::apic, 0.0, u, u);
        const Totals after = particleAngularMomentum(p, k, g, xc, true);
        EXPECT_NEAR(after.value[2], before.value[2], relTol * before.magnitude);
    }
}

TEST(ParticleToGrid, VelocityIsMomentumOverMassAndZeroWhereNoMass) {
    const Grid g({16, 16, 16}, Vec3::Zero(), Vec3::Ones());
    ParticleSet p;
    p.push_back(Vec3(0.5, 0.5, 0.5), Vec3(1.0, 2.0, 3.0), 2.0);
    ScalarField m = makeScalarField(g);
    VectorField u = makeVectorField(g), mv = makeVectorField(g);
    particleToGrid(p, KernelType::quadratic, false, m, u);
    particleToGridMomentum(p, KernelType::quadratic, false, m, mv);
    loopSerial(g.global(), [&](int i, int j, int k) {
        for (int c = 0; c < 3; ++c) {
            if (m(i, j, k) > 0) {
                EXPECT_NEAR(u(i, j, k, c), c + 1.0, 1e-15);
                EXPECT_EQ(u(i, j, k, c), mv(i, j, k, c) / m(i, j, k));
            } else {
                EXPECT_EQ(u(i, j, k, c), 0.0);
            }
        }
    });
}

TEST(ParticleToGrid, ResultIsBitwiseIndependentOfThreadCount) {
    const Grid g({32, 8, 24}, Vec3::Zero(), Vec3(2.0, 0.5, 1.5));
    const ParticleSet p = randomParticles(g, 20000, 2);
    for (KernelType k : allKernels) {
        ScalarField m1 = makeScalarField(g), m2 = makeScalarField(g);
        VectorField u1 = makeVectorField(g), u2 = makeVectorField(g);
        const int threads = omp_get_max_threads();
        omp_set_num_threads(1);
        particleToGrid(p, k, true, m1, u1);
        omp_set_num_threads(2);
        particleToGrid(p, k, true, m2, u2);
        omp_set_num_threads(threads);
        for (std::int64_t n = 0; n < m1.size(); ++n) ASSERT_EQ(m1.data()[n], m2.data()[n]);
        for (std::int64_t n = 0; n < u1.size(); ++n) ASSERT_EQ(u1.data()[n], u2.data()[n]);
    }
}

TEST(Apic, RoundTripConservesAngularMomentumAboutAnArbitraryPointForEveryKernel) {
    const Grid g = testGrid();
    const ParticleSet start = randomParticles(g, 10000, 3, 3.0);
    const Vec3 xc(0.37, -1.3, 2.2); // not the box centre: total momentum is not zero
    for (KernelType k : allKernels) {
        SCOPED_TRACE(toString(k));
        ParticleSet p = start;
        const Totals before = particleAngularMomentum(p, k, g, xc, true);
        ScalarField m = makeScalarField(g);
        VectorField mv = makeVectorField(g), u = makeVectorField(g);
        particleToGridMomentum(p, k, true, m, mv);
        const Vec3 onGrid = gridAngularMomentum(mv, xc);
        velocityFromMomentum(m, mv, u);
        gridToParticle(p, k, TransferScheme::apic, 0.0, u, u);
        const Totals after = particleAngularMomentum(p, k, g, xc, true);
        expectClose(onGrid, before.value, before.magnitude, "P2G");
        expectClose(after.value, onGrid, before.magnitude, "G2P");
    }
}

TEST(Apic, ReproducesAnAffineVelocityFieldExactlyForEveryKernel) {
    const Grid g({16, 16, 16}, Vec3(-1.0, -0.5, 0.0), Vec3(2.0, 1.6, 3.2));
    const Vec3 a(0.3, -0.2, 0.5);
    Mat3 A;
    A << 0.1, -0.7, 0.4, 0.9, 0.2, -0.3, -0.5, 0.6, -0.1;
    auto affine = [&](const Vec3& x) -> Vec3 { return a + A * x; };
    VectorField field = makeVectorField(g);
    loopSerial(g.global(), [&](int i, int j, int k) {
        const Vec3 v = affine(g.cellCentre(i, j, k));
        for (int c = 0; c < 3; ++c) field(i, j, k, c) = v[c];
    });
    const double scale = a.norm() + A.norm() * 4.0; // |v| bound on this box
    for (KernelType k : allKernels) {
        SCOPED_TRACE(toString(k));
        ParticleSet p = randomParticles(g, 5000, 4, 3.0); // footprints never wrap
        gridToParticle(p, k, TransferScheme::apic, 0.0, field, field);
        for (std::size_t q = 0; q < p.size(); ++q) {
            ASSERT_LE((p.velocity(q) - affine(p.position(q))).norm(), 1e-14 * scale);
            ASSERT_LE((p.affine(q) - A).norm(), 1e-12 * A.norm()) << q; // O(ε/dx) per entry
        }
        ScalarField m = makeScalarField(g);
        VectorField u = makeVectorField(g);
        particleToGrid(p, k, true, m, u);
        int nodes = 0;
        loopSerial(g.global(), [&](int i, int j, int kk) {
            if (m(i, j, kk) == 0.0) return;
            ++nodes;
            const Vec3 v(u(i, j, kk, 0), u(i, j, kk, 1), u(i, j, kk, 2));
            ASSERT_LE((v - affine(g.cellCentre(i, j, kk))).norm(), 1e-13 * scale);
        });
        EXPECT_GT(nodes, 1000);
    }
}

TEST(Pic, RoundTripLosesAngularMomentumWhereApicKeepsIt) {
    // A rigidly rotating ball of radius 4 dx: PIC's G2P drops each particle's affine part,
    // about dx²/2 ω per unit mass against ⟨r⊥²⟩ ω ≈ 6.4 dx² ω, so it loses several percent.
    const Grid g({16, 16, 16}, Vec3::Zero(), Vec3::Ones());
    const Vec3 xc = g.centre(), omega(0.2, -0.3, 1.0);
    const double radius = 4.0 * g.spacing(0);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    ParticleSet start;
    start.enableAffine();
    while (start.size() < 8000) {
        const Vec3 r(radius * u(rng), radius * u(rng), radius * u(rng));
        if (r.norm() < radius) start.push_back(xc + r, omega.cross(r), 1.0);
    }
    for (KernelType k : allKernels) {
        SCOPED_TRACE(toString(k));
        const Vec3 before = particleAngularMomentum(start, k, g, xc, false).value;
        ScalarField m = makeScalarField(g);
        VectorField v = makeVectorField(g);
        ParticleSet pic = start;
        particleToGrid(pic, k, false, m, v);
        gridToParticle(pic, k, TransferScheme::pic, 0.0, v, v);
        const Vec3 afterPic = particleAngularMomentum(pic, k, g, xc, false).value;
        const double kept = afterPic.dot(before) / before.squaredNorm();
        std::printf("PIC round trip, %s kernel: keeps %.4f of the angular momentum (lost %.2f%%)\n",
                    std::string(toString(k)).c_str(), kept, 100.0 * (1.0 - kept));
        EXPECT_LT(afterPic.norm(), 0.99 * before.norm());

        ParticleSet apic = start; // C_p = 0: the same initial angular momentum
        particleToGrid(apic, k, true, m, v);
        gridToParticle(apic, k, TransferScheme::apic, 0.0, v, v);
        const Vec3 afterApic = particleAngularMomentum(apic, k, g, xc, true).value;
        EXPECT_LE((afterApic - before).norm(), relTol * before.norm());
    }
}

TEST(Flip, UnchangedGridLeavesParticleVelocitiesExactlyUnchanged) {
    const Grid g = testGrid();
    const VectorField field = randomVelocityField(g, 6);
    for (KernelType k : allKernels) {
        ParticleSet p = randomParticles(g, 2000, 7);
        const auto before = p.v;
        gridToParticle(p, k, TransferScheme::flip, 0.0, field, field);
        for (int c = 0; c < 3; ++c) EXPECT_EQ(p.v[c], before[c]) << toString(k);
        for (const auto& c : p.C) EXPECT_EQ(c, std::vector<double>(p.size(), 0.0));
    }
}

TEST(Blend, RatioZeroIsPicAndRatioOneIsFlipExactly) {
    const Grid g = testGrid();
    const VectorField vNew = randomVelocityField(g, 8), vOld = randomVelocityField(g, 9);
    for (KernelType k : allKernels) {
        SCOPED_TRACE(toString(k));
        const ParticleSet start = randomParticles(g, 2000, 10);
        ParticleSet pic = start, flip = start, blend0 = start, blend1 = start;
        gridToParticle(pic, k, TransferScheme::pic, 0.0, vNew, vOld);
        gridToParticle(flip, k, TransferScheme::flip, 0.0, vNew, vOld);
        gridToParticle(blend0, k, TransferScheme::blend, 0.0, vNew, vOld);
        gridToParticle(blend1, k, TransferScheme::blend, 1.0, vNew, vOld);
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(blend0.v[c], pic.v[c]);
            EXPECT_EQ(blend1.v[c], flip.v[c]);
            EXPECT_NE(pic.v[c], flip.v[c]);
        }
        ParticleSet half = start;
        gridToParticle(half, k, TransferScheme::blend, 0.25, vNew, vOld);
        for (std::size_t q = 0; q < half.size(); ++q)
            ASSERT_NEAR(half.v[0][q], 0.25 * flip.v[0][q] + 0.75 * pic.v[0][q], 1e-14);
    }
}

TEST(GridToParticle, RejectsApicWithoutAffineAndBlendRatioOutsideZeroOne) {
    const Grid g = testGrid();
    VectorField u = makeVectorField(g);
    ParticleSet p;
    p.push_back(Vec3(0, 0.5, 0.5), Vec3::Zero(), 1.0);
    EXPECT_THROW(gridToParticle(p, KernelType::quadratic, TransferScheme::apic, 0, u, u),
                 std::invalid_argument);
    EXPECT_THROW(gridToParticle(p, KernelType::quadratic, TransferScheme::blend, 1.5, u, u),
                 std::invalid_argument);
    ScalarField m = makeScalarField(g);
    VectorField wrong = makeVectorField(Grid({4, 4, 4}, Vec3::Zero(), Vec3::Ones()));
    EXPECT_THROW(particleToGrid(p, KernelType::linear, false, m, wrong), std::invalid_argument);
    EXPECT_THROW(particleToGrid(p, KernelType::linear, true, m, u), std::invalid_argument);
}

TEST(Interpolate, PointAndBulkFormsAgreeWithPicGather) {
    const Grid g = testGrid();
    const VectorField field = randomVelocityField(g, 11);
    for (KernelType k : allKernels) {
        ParticleSet p = randomParticles(g, 500, 12);
        std::array<std::vector<double>, 3> values;
        interpolate(field, k, p.x, values);
        gridToParticle(p, k, TransferScheme::pic, 0.0, field, field);
        for (std::size_t q = 0; q < p.size(); ++q) {
            const Vec3 one = interpolate(field, k, p.position(q));
            for (int c = 0; c < 3; ++c) {
                EXPECT_EQ(values[c][q], p.v[c][q]);
                EXPECT_NEAR(one[c], p.v[c][q], 1e-14);
            }
        }
    }
}

TEST(Advect, RungeKuttaStepsShowTheirOrderInARigidRotation) {
    // u = ω × (x - x_c) is linear, so every kernel interpolates it exactly away from the
    // periodic faces and the only error is the integrator's: local error O(Δt³) for rk2 and
    // O(Δt⁴) for rk3, so halving Δt divides it by about 8 and 16.
    const Grid g({32, 32, 32}, Vec3::Zero(), Vec3::Ones());
    const Vec3 xc = g.centre(), omega(0.0, 0.0, 2.0);
    VectorField u = makeVectorField(g);
    loopSerial(g.global(), [&](int i, int j, int k) {
        const Vec3 v = omega.cross(g.cellCentre(i, j, k) - xc);
        for (int c = 0; c < 3; ++c) u(i, j, k, c) = v[c];
    });
    const Vec3 x0 = xc + Vec3(0.2, 0.05, 0.1);
    auto error = [&](AdvectionScheme s, double dt) {
        ParticleSet p;
        p.push_back(x0, Vec3::Zero(), 1.0);
        advect(p, s, dt, u, KernelType::quadratic);
        const double angle = omega[2] * dt;
        const Vec3 r = x0 - xc;
        const Vec3 exact = xc + Vec3(std::cos(angle) * r[0] - std::sin(angle) * r[1],
                                     std::sin(angle) * r[0] + std::cos(angle) * r[1], r[2]);
        return (p.position(0) - exact).norm();
    };
    const double dt = 0.05;
    const double rk2 =
        std::log2(error(AdvectionScheme::rk2, dt) / error(AdvectionScheme::rk2, dt / 2));
    const double rk3 =
        std::log2(error(AdvectionScheme::rk3, dt) / error(AdvectionScheme::rk3, dt / 2));
    std::printf("observed local orders: rk2 %.3f (3 expected), rk3 %.3f (4 expected)\n", rk2, rk3);
    EXPECT_NEAR(rk2, 3.0, 0.1);
    EXPECT_NEAR(rk3, 4.0, 0.1);
}

TEST(Advect, ForwardEulerUsesParticleVelocityAndWrapsIntoTheBox) {
    const Grid g({8, 8, 8}, Vec3::Zero(), Vec3::Ones());
    ParticleSet p;
    p.push_back(Vec3(0.95, 0.5, 0.02), Vec3(1.0, 0.0, -1.0), 1.0);
    advect(p, AdvectionScheme::forwardEuler, 0.1, makeVectorField(g), KernelType::linear);
    EXPECT_NEAR(p.x[0][0], 0.05, 1e-15);
    EXPECT_NEAR(p.x[2][0], 0.92, 1e-15);
}

TEST(SortByCell, IsAStablePermutationKeepingEachParticlesDataTogether) {
    const Grid g({6, 5, 4}, Vec3::Zero(), Vec3(3.0, 2.5, 2.0));
    ParticleSet p = randomParticles(g, 3000, 13);
    p.enableCirculation();
    for (std::size_t q = 0; q < p.size(); ++q) {
        p.mass[q] = double(q); // the particle's id, carried through the sort
        for (int c = 0; c < 3; ++c) {
            p.v[c][q] = q + 0.1 * c;
            p.alpha[c][q] = q + 0.01 * c;
        }
        for (int e = 0; e < 9; ++e) p.C[e][q] = q + 0.001 * e;
    }
    const ParticleSet before = p;
    sortByCell(p, g);
    std::vector<int> seen(p.size(), 0);
    long previousCell = -1;
    std::size_t previousId = 0;
    for (std::size_t q = 0; q < p.size(); ++q) {
        const std::size_t id = std::size_t(p.mass[q]);
        ASSERT_LT(id, p.size());
        ++seen[id];
        EXPECT_EQ(p.position(q), before.position(id));
        for (int c = 0; c < 3; ++c) {
            EXPECT_EQ(p.v[c][q], before.v[c][id]);
            EXPECT_EQ(p.alpha[c][q], before.alpha[c][id]);
        }
        for (int e = 0; e < 9; ++e) EXPECT_EQ(p.C[e][q], before.C[e][id]);
        long cell = 0;
        for (int a = 2; a >= 0; --a)
            cell = cell * g.cells(a) + long(std::floor(p.x[a][q] / g.spacing(a)));
        EXPECT_GE(cell, previousCell);
        if (cell == previousCell) {
            EXPECT_GT(id, previousId); // stable: the stored order is kept within a cell
        }
        previousCell = cell;
        previousId = id;
    }
    for (int s : seen) EXPECT_EQ(s, 1);
}
