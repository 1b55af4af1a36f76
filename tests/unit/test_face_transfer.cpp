// Transfers on the staggered grid (particles/FaceTransfer.hpp, METHODS §2, §3a, §6): what P2G
// and G2P conserve per component, what APIC reproduces, how FLIP and the blend relate to PIC,
// that the walls of a box are treated alike, and that results do not depend on threads.
//
// Tolerances as in test_transfer.cpp: totals over N = 1e4 particles of footprint sums, each
// product rounded to about ε = 1.1e-16, compared to 1e-13 of their sum of magnitudes (random
// rounding grows like ε √(N·64) ≈ 1e-13); a formula error (a face lattice off by one, a wrong
// row of C, a missing weight) shows as 1e-3 or more.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "core/Loop.hpp"
#include "particles/FaceTransfer.hpp"
#include "particles/Kernels.hpp"

using namespace fieldkit;

namespace {

constexpr double relTol = 1e-13;
const KernelType allKernels[] = {KernelType::linear, KernelType::quadratic, KernelType::cubic};

// Periodic, non-cubic spacing (dx = 0.1, 0.2, 0.1).
Grid periodicGrid() { return Grid({12, 10, 16}, Vec3(-0.4, 0.1, 0.3), Vec3(1.2, 2.0, 1.6)); }

Grid wallGrid() {
    std::array<FaceCondition, 6> faces{};
    for (auto& f : faces) f.kind = BoundaryKind::wall;
    return Grid({12, 10, 16}, Vec3(-0.4, 0.1, 0.3), Vec3(1.2, 2.0, 1.6), faces);
}

// n random particles in cells [lo, n - lo) of each axis, random velocity, mass and C.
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

VectorField randomFaceField(const Grid& g, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> s(-1.0, 1.0);
    VectorField u = makeVectorField(g);
    for (std::int64_t n = 0; n < u.size(); ++n) u.data()[n] = s(rng);
    return u;
}

// METHODS §6: Σ m [(x - x_c) × v + ℓ], ℓ = ε : Bᵀ with row a of B = c_a D^a, D^a the inertia
// of component a's face lattice (position dependent for the linear kernel only).
struct Totals {
    Vec3 value = Vec3::Zero();
    double magnitude = 0.0;
};

Totals particleAngularMomentum(const ParticleSet& p, KernelType k, const Grid& g, const Vec3& xc) {
    Totals t;
    for (std::size_t q = 0; q < p.size(); ++q) {
        const Vec3 r = p.position(q) - xc;
        Vec3 l = r.cross(p.velocity(q));
        Mat3 b;
        for (int a = 0; a < 3; ++a)
            b.row(a) = p.affine(q).row(a) * kernelInertia(k, faceGrid(g, a), p.position(q));
        l += Vec3(b(2, 1) - b(1, 2), b(0, 2) - b(2, 0), b(1, 0) - b(0, 1));
        t.magnitude += p.mass[q] * (r.norm() * p.velocity(q).norm() + b.norm());
        t.value += p.mass[q] * l;
    }
    return t;
}

Vec3 faceAngularMomentum(const VectorField& mu, const Vec3& xc) {
    Vec3 total = Vec3::Zero();
    loopSerial(mu.interior(), [&](int i, int j, int k) {
        for (int a = 0; a < 3; ++a) {
            Vec3 e = Vec3::Zero();
            e[a] = mu(i, j, k, a);
            total += (facePosition(mu.grid(), a, i, j, k) - xc).cross(e);
        }
    });
    return total;
}

} // namespace

TEST(ParticleToFaces, ConservesMassPerComponentAndMomentumForEveryKernel) {
    const Grid g = periodicGrid();
    const ParticleSet p = randomParticles(g, 10000, 1); // footprints wrap across every face
    double mass = 0.0, scale = 0.0;
    Vec3 momentum = Vec3::Zero();
    for (std::size_t q = 0; q < p.size(); ++q) {
        mass += p.mass[q];
        momentum += p.mass[q] * p.velocity(q);
        scale += p.mass[q] * p.velocity(q).norm();
    }
    for (KernelType k : allKernels)
        for (bool affine : {false, true}) {
            SCOPED_TRACE(std::string(toString(k)) + (affine ? " affine" : ""));
            VectorField m = makeVectorField(g), mu = makeVectorField(g);
            particleToFacesMomentum(p, k, affine, m, mu);
            Vec3 faceMass = Vec3::Zero(), faceMomentum = Vec3::Zero();
            loopSerial(g.global(), [&](int i, int j, int kk) {
                for (int a = 0; a < 3; ++a) {
                    faceMass[a] += m(i, j, kk, a);
                    faceMomentum[a] += mu(i, j, kk, a);
                }
            });
            for (int a = 0; a < 3; ++a) EXPECT_NEAR(faceMass[a], mass, relTol * mass) << a;
            EXPECT_LE((faceMomentum - momentum).norm(), relTol * scale);
        }
}

TEST(ParticleToFaces, ResultIsBitwiseIndependentOfThreadCount) {
    const Grid g = periodicGrid();
    const ParticleSet p = randomParticles(g, 20000, 2);
    const int threads = omp_get_max_threads();
    VectorField m1 = makeVectorField(g), u1 = makeVectorField(g);
    VectorField m2 = makeVectorField(g), u2 = makeVectorField(g);
    omp_set_num_threads(1);
    particleToFaces(p, KernelType::quadratic, true, m1, u1);
    omp_set_num_threads(2);
    particleToFaces(p, KernelType::quadratic, true, m2, u2);
    omp_set_num_threads(threads);
    for (std::int64_t n = 0; n < m1.size(); ++n) ASSERT_EQ(m1.data()[n], m2.data()[n]);
    for (std::int64_t n = 0; n < u1.size(); ++n) ASSERT_EQ(u1.data()[n], u2.data()[n]);
}

TEST(ApicOnFaces, RoundTripConservesAngularMomentumForEveryKernel) {
    const Grid g = periodicGrid();
    const ParticleSet start = randomParticles(g, 10000, 3, 3.0); // nothing wraps
    const Vec3 xc(0.37, -1.3, 2.2);
    for (KernelType k : allKernels) {
        SCOPED_TRACE(toString(k));
        ParticleSet p = start;
        const Totals before = particleAngularMomentum(p, k, g, xc);
        VectorField m = makeVectorField(g), mu = makeVectorField(g), u = makeVectorField(g);
        particleToFacesMomentum(p, k, true, m, mu);
        const Vec3 onFaces = faceAngularMomentum(mu, xc);
        loopSerial(g.global(), [&](int i, int j, int kk) {
            for (int a = 0; a < 3; ++a)
                u(i, j, kk, a) = m(i, j, kk, a) > 0 ? mu(i, j, kk, a) / m(i, j, kk, a) : 0.0;
        });
        facesToParticles(p, k, TransferScheme::apic, 0.0, u, u);
        const Totals after = particleAngularMomentum(p, k, g, xc);
        EXPECT_LE((onFaces - before.value).norm(), relTol * before.magnitude) << "P2G";
        EXPECT_LE((after.value - onFaces).norm(), relTol * before.magnitude) << "G2P";
    }
}

TEST(ApicOnFaces, ReproducesAnAffineVelocityFieldExactlyForEveryKernel) {
    const Grid g({16, 16, 16}, Vec3(-1.0, -0.5, 0.0), Vec3(2.0, 1.6, 3.2));
    const Vec3 a0(0.3, -0.2, 0.5);
    Mat3 A;
    A << 0.1, -0.7, 0.4, 0.9, 0.2, -0.3, -0.5, 0.6, -0.1;
    auto affine = [&](const Vec3& x) -> Vec3 { return a0 + A * x; };
    VectorField field = makeVectorField(g);
    loopSerial(g.global(), [&](int i, int j, int k) {
        for (int a = 0; a < 3; ++a) field(i, j, k, a) = affine(facePosition(g, a, i, j, k))[a];
    });
    const double scale = a0.norm() + A.norm() * 4.0;
    for (KernelType k : allKernels) {
        SCOPED_TRACE(toString(k));
        ParticleSet p = randomParticles(g, 5000, 4, 3.0);
        facesToParticles(p, k, TransferScheme::apic, 0.0, field, field);
        for (std::size_t q = 0; q < p.size(); ++q) {
            ASSERT_LE((p.velocity(q) - affine(p.position(q))).norm(), 1e-14 * scale);
            ASSERT_LE((p.affine(q) - A).norm(), 1e-12 * A.norm()) << q;
        }
        VectorField m = makeVectorField(g), u = makeVectorField(g);
        particleToFaces(p, k, true, m, u);
        int faces = 0;
        loopSerial(g.global(), [&](int i, int j, int kk) {
            for (int a = 0; a < 3; ++a) {
                if (m(i, j, kk, a) == 0.0) continue;
                ++faces;
                ASSERT_NEAR(u(i, j, kk, a), affine(facePosition(g, a, i, j, kk))[a], 1e-13 * scale);
            }
        });
        EXPECT_GT(faces, 3000);
    }
}

TEST(FlipOnFaces, UnchangedFacesLeaveVelocitiesUnchangedAndTheBlendSpansPicToFlip) {
    const Grid g = periodicGrid();
    const ParticleSet start = randomParticles(g, 3000, 5);
    const VectorField uNew = randomFaceField(g, 6), uOld = randomFaceField(g, 7);
    ParticleSet flip = start;
    facesToParticles(flip, KernelType::quadratic, TransferScheme::flip, 0.0, uNew, uNew);
    for (int a = 0; a < 3; ++a) ASSERT_EQ(flip.v[std::size_t(a)], start.v[std::size_t(a)]);
    for (KernelType k : allKernels) {
        SCOPED_TRACE(toString(k));
        ParticleSet pic = start, flipped = start, blend0 = start, blend1 = start;
        facesToParticles(pic, k, TransferScheme::pic, 0.0, uNew, uOld);
        facesToParticles(flipped, k, TransferScheme::flip, 0.0, uNew, uOld);
        facesToParticles(blend0, k, TransferScheme::blend, 0.0, uNew, uOld);
        facesToParticles(blend1, k, TransferScheme::blend, 1.0, uNew, uOld);
        for (int a = 0; a < 3; ++a) {
            EXPECT_EQ(blend0.v[std::size_t(a)], pic.v[std::size_t(a)]);
            EXPECT_EQ(blend1.v[std::size_t(a)], flipped.v[std::size_t(a)]);
        }
        for (std::size_t q = 0; q < pic.size(); ++q) ASSERT_EQ(pic.affine(q), Mat3::Zero());
    }
}

TEST(InterpolateFaces, EqualsThePicGatherAtTheParticles) {
    const Grid g = periodicGrid();
    ParticleSet p = randomParticles(g, 2000, 8);
    const VectorField u = randomFaceField(g, 9);
    std::array<std::vector<double>, 3> values;
    interpolateFaces(u, KernelType::cubic, p.x, values);
    facesToParticles(p, KernelType::cubic, TransferScheme::pic, 0.0, u, u);
    for (int a = 0; a < 3; ++a) EXPECT_EQ(values[std::size_t(a)], p.v[std::size_t(a)]);
}

// Mirroring the box along x maps the face below cell i to the face below cell n − i, with u_x's
// sign reversed; the wall faces (i = 0 stored, i = n not stored) hold 0. A G2P of the mirrored
// field at the mirrored particles gives the mirrored velocities: the two walls are alike.
TEST(FacesToParticles, TreatsBothWallsOfAnAxisAlike) {
    const Grid g = wallGrid();
    const int n = g.cells(0);
    VectorField u = randomFaceField(g, 10), mirrored = makeVectorField(g);
    loopSerial(g.global(), [&](int i, int j, int k) {
        if (i == 0) u(i, j, k, 0) = 0.0;
    });
    loopSerial(g.global(), [&](int i, int j, int k) {
        mirrored(i, j, k, 0) = i == 0 ? 0.0 : -u(n - i, j, k, 0);
        mirrored(i, j, k, 1) = u(n - 1 - i, j, k, 1);
        mirrored(i, j, k, 2) = u(n - 1 - i, j, k, 2);
    });
    for (KernelType k : allKernels) {
        SCOPED_TRACE(toString(k));
        ParticleSet p = randomParticles(g, 4000, 11);
        ParticleSet q = p;
        const double sum = 2 * g.origin()[0] + g.length()[0];
        for (double& x : q.x[0]) x = sum - x;
        facesToParticles(p, k, TransferScheme::apic, 0.0, u, u);
        facesToParticles(q, k, TransferScheme::apic, 0.0, mirrored, mirrored);
        for (std::size_t r = 0; r < p.size(); ++r) {
            ASSERT_NEAR(q.v[0][r], -p.v[0][r], 1e-13) << r;
            ASSERT_NEAR(q.v[1][r], p.v[1][r], 1e-13) << r;
            ASSERT_NEAR(q.v[2][r], p.v[2][r], 1e-13) << r;
        }
    }
}

// P2G next to a wall adds each deposit beyond it to the face it mirrors as an image particle's
// (WallSlip): the same as a periodic box twice as long holding the particles and their mirror
// images (x' = 2 (o + L) − x, about the upper wall, and so about the lower one by periodicity),
// with the images' velocities and C as the slip rule reflects them: free slip u' = R u(R x),
// C' = R C R; no slip at rest u' = −u(R x), C' = −C R (R = diag(−1, 1, 1)). Compared on every
// stored face but the wall face x = o itself (its own image: the doubled box's deposits there
// cancel, the wall's are the particles' alone).
TEST(ParticleToFaces, WallImagesEqualAPeriodicBoxWithMirroredParticles) {
    std::array<FaceCondition, 6> faces{};
    faces[Face::xmin].kind = faces[Face::xmax].kind = BoundaryKind::wall;
    const Grid g({12, 10, 8}, Vec3(-0.4, 0.1, 0.3), Vec3(1.2, 1.0, 0.8), faces);
    const Grid twice({24, 10, 8}, g.origin(), Vec3(2.4, 1.0, 0.8));
    const double mirror = 2 * (g.origin()[0] + g.length()[0]);
    for (WallSlip slip : {WallSlip::free, WallSlip::noSlip}) {
        const ParticleSet p = randomParticles(g, 6000, 12);
        ParticleSet both = p;
        for (std::size_t q = 0; q < p.size(); ++q) {
            Vec3 x = p.position(q), v = p.velocity(q);
            Mat3 c = p.affine(q);
            const Vec3 s(-1, 1, 1);
            x[0] = mirror - x[0];
            for (int a = 0; a < 3; ++a) {
                v[a] = slip == WallSlip::free ? s[a] * v[a] : -v[a];
                for (int e = 0; e < 3; ++e)
                    c(a, e) = slip == WallSlip::free ? s[a] * s[e] * c(a, e) : -s[e] * c(a, e);
            }
            both.push_back(x, v, p.mass[q]);
            both.setAffine(both.size() - 1, c);
        }
        for (KernelType k : allKernels) {
            SCOPED_TRACE(std::string(toString(k)) +
                         (slip == WallSlip::free ? " free slip" : " no slip"));
            VectorField m = makeVectorField(g), mu = makeVectorField(g);
            particleToFacesMomentum(p, k, true, m, mu, slip);
            VectorField m2 = makeVectorField(twice), mu2 = makeVectorField(twice);
            particleToFacesMomentum(both, k, true, m2, mu2);
            double worst = 0, scale = 0;
            loopSerial(g.global(), [&](int i, int j, int kk) {
                for (int a = 0; a < 3; ++a) {
                    if (a == 0 && i == 0) continue;
                    worst = std::max({worst, std::abs(m(i, j, kk, a) - m2(i, j, kk, a)),
                                      std::abs(mu(i, j, kk, a) - mu2(i, j, kk, a))});
                    scale = std::max(scale, m2(i, j, kk, a));
                }
            });
            EXPECT_LE(worst, 1e-13 * 7 * scale); // |u + C (x_i − x_p)| ≤ 7 (test_particle_slabs)
        }
    }
}
