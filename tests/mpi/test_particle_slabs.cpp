// The particle transfers, seeding and particle diagnostics on a rank's z slab (with ghost
// planes) against the serial ones on the whole grid: what pic3d -parallel is built from.
//
// Tolerances: grid-to-particle on a slab reads the same node values with the same weights in the
// same order as serially (a slab's z coordinate is the global one, unwrapped), so it is
// bit-identical. Particle-to-grid adds each node's contributions in another order (each rank's
// particles, then the folded ghost planes), so a node differs by round-off: at most n ε Σ|terms|
// for n terms; with ≤ 64 particles reaching a node here, 64 ε times the largest node sum of
// |terms| bounds it. Diagnostics differ by the ranks' partial sums (particles) and FFT-MPI's
// factorisation (the curl): 64 ε relative for particle totals, 4 ε log2 N for enstrophy.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "MpiTest.hpp"
#include "core/Error.hpp"
#include "core/Field.hpp"
#include "diagnostics/Diagnostics.hpp"
#include "parallel/Halo.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "particles/FaceTransfer.hpp"
#include "particles/Interpolation.hpp"
#include "particles/Seeding.hpp"
#include "particles/Transfer.hpp"
#include "spectral/Spectral.hpp"

using namespace fieldkit;
using fieldkit::test::world;

namespace {

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr int ghosts = 3; // pic3d's transferGhostPlanes

// Periodic, uneven slabs on 2 and 3 ranks (13 planes), non-cubic spacing.
Grid testGrid() { return Grid({12, 10, 13}, Vec3(-0.4, 0.1, 0.3), Vec3(1.2, 2.0, 1.3)); }

// The same random particles on every rank (positions anywhere in the box, so footprints cross
// every slab face and the periodic ones), with velocity, mass and affine matrix.
ParticleSet randomParticles(const Grid& g, int n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0), s(-1.0, 1.0);
    ParticleSet p;
    p.enableAffine();
    for (int q = 0; q < n; ++q) {
        Vec3 x;
        for (int a = 0; a < 3; ++a) x[a] = g.origin()[a] + g.cells(a) * u(rng) * g.spacing(a);
        p.push_back(x, Vec3(s(rng), s(rng), s(rng)), 0.5 + u(rng));
        Mat3 c;
        for (int r = 0; r < 3; ++r)
            for (int e = 0; e < 3; ++e) c(r, e) = s(rng) / g.spacing(e);
        p.setAffine(p.size() - 1, c);
    }
    return p;
}

// The particles of `all` this rank owns, in order, and their indices in `all`.
ParticleSet ownParticles(const ParticleSet& all, const parallel::SlabDecomposition& slabs,
                         std::vector<std::size_t>& index) {
    ParticleSet p;
    p.enableAffine();
    for (std::size_t q = 0; q < all.size(); ++q)
        if (slabs.ownerOf(all.position(q)) == slabs.rank()) {
            p.push_back(all.position(q), all.velocity(q), all.mass[q]);
            p.setAffine(p.size() - 1, all.affine(q));
            index.push_back(q);
        }
    return p;
}

// A smooth periodic velocity with every component varying along z.
void fillVelocity(VectorField& u) {
    const Grid& g = u.grid();
    auto v = u.view();
    const Box in = u.interior();
    for (int c = 0; c < 3; ++c)
        for (int k = in.lo[2]; k <= in.hi[2]; ++k)
            for (int j = in.lo[1]; j <= in.hi[1]; ++j)
                for (int i = in.lo[0]; i <= in.hi[0]; ++i) {
                    const Vec3 x = g.cellCentre(i, j, k) - g.origin();
                    const Vec3 w(2 * M_PI / g.length()[0], 2 * M_PI / g.length()[1],
                                 2 * M_PI / g.length()[2]);
                    v(i, j, k, c) = std::sin(w[0] * x[0] + c) * std::cos(w[2] * x[2] - c) +
                                    0.3 * std::sin(w[1] * x[1] + 2 * w[2] * x[2]);
                }
}

TEST(SlabTransfers, ParticleToGridFoldedIntoOwnersEqualsSerialToRoundOff) {
    const auto& comm = world();
    const Grid g = testGrid();
    const parallel::SlabDecomposition slabs(g, comm);
    const ParticleSet all = randomParticles(g, 3000, 7);
    std::vector<std::size_t> index;
    const ParticleSet own = ownParticles(all, slabs, index);
    for (KernelType kernel : {KernelType::linear, KernelType::quadratic, KernelType::cubic})
        for (bool affine : {false, true}) {
            ScalarField m(g, 1), mAbs(g, 1);
            VectorField mv(g, 3), mvAbs(g, 3);
            particleToGridMomentum(all, kernel, affine, m, mv);
            ScalarField ms(slabs.localGrid(), 1, ghosts);
            VectorField mvs(slabs.localGrid(), 3, ghosts);
            particleToGridMomentum(own, kernel, affine, ms, mvs);
            parallel::addGhostsToOwners(ms, slabs, comm);
            parallel::addGhostsToOwners(mvs, slabs, comm);
            // The scale of each node's round-off: the largest sum of |terms|, at most the node's
            // mass times |v| + |C (x_i - x_p)| <= sqrt(3) (1 + 6): |v_a| <= 1, |C_ae| <= 1/dx_e,
            // |x_i - x_p| <= 2 dx per axis.
            double scale = 0;
            for (std::int64_t n = 0; n < m.size(); ++n) scale = std::max(scale, m.data()[n]);
            scale *= (affine ? 7.0 : 1.0) * std::sqrt(3.0);
            double worst = 0;
            const auto a = m.view(), b = ms.view();
            const auto av = mv.view(), bv = mvs.view();
            const Box in = ms.interior();
            for (int k = in.lo[2]; k <= in.hi[2]; ++k)
                for (int j = in.lo[1]; j <= in.hi[1]; ++j)
                    for (int i = in.lo[0]; i <= in.hi[0]; ++i) {
                        worst = std::max(worst, std::abs(a(i, j, k) - b(i, j, k)));
                        for (int c = 0; c < 3; ++c)
                            worst = std::max(worst, std::abs(av(i, j, k, c) - bv(i, j, k, c)));
                    }
            worst = comm.max(worst);
            EXPECT_LE(worst, 64 * eps * scale)
                << toString(kernel) << (affine ? " with" : " without") << " affine";
            if (comm.isRoot() && kernel == KernelType::quadratic && affine)
                std::printf("P2G on %d ranks: largest difference %.3g (tolerance %.3g)\n",
                            comm.size(), worst, 64 * eps * scale);
        }
}

TEST(SlabTransfers, GridToParticleFromFilledGhostsIsBitIdenticalToSerial) {
    const auto& comm = world();
    const Grid g = testGrid();
    const parallel::SlabDecomposition slabs(g, comm);
    const ParticleSet all = randomParticles(g, 3000, 9);
    std::vector<std::size_t> index;
    VectorField vNew(g, 3), vOld(g, 3);
    fillVelocity(vNew);
    fillVelocity(vOld);
    for (std::int64_t n = 0; n < vOld.size(); ++n) vOld.data()[n] *= 0.7;
    VectorField sNew(slabs.localGrid(), 3, ghosts), sOld(slabs.localGrid(), 3, ghosts);
    fillVelocity(sNew);
    fillVelocity(sOld);
    for (std::int64_t n = 0; n < sOld.size(); ++n) sOld.data()[n] *= 0.7;
    parallel::fillGhosts(sNew, slabs, comm);
    parallel::fillGhosts(sOld, slabs, comm);
    const ParticleSet ownStart = ownParticles(all, slabs, index);
    for (KernelType kernel : {KernelType::linear, KernelType::quadratic, KernelType::cubic})
        for (TransferScheme scheme : {TransferScheme::pic, TransferScheme::flip,
                                      TransferScheme::blend, TransferScheme::apic}) {
            ParticleSet serial = all, own = ownStart;
            gridToParticle(serial, kernel, scheme, 0.9, vNew, vOld);
            gridToParticle(own, kernel, scheme, 0.9, sNew, sOld);
            bool same = true;
            for (std::size_t q = 0; q < own.size(); ++q)
                same = same && own.velocity(q) == serial.velocity(index[q]) &&
                       own.affine(q) == serial.affine(index[q]);
            EXPECT_TRUE(comm.allTrue(same)) << toString(kernel) << " " << toString(scheme);
        }
    // Bulk interpolation (pic3d's seeding velocity) too.
    std::array<std::vector<double>, 3> a, b;
    interpolate(vNew, KernelType::cubic, all.x, a);
    interpolate(sNew, KernelType::cubic, ownStart.x, b);
    bool same = true;
    for (std::size_t q = 0; q < ownStart.size(); ++q)
        for (int c = 0; c < 3; ++c) same = same && b[c][q] == a[c][index[q]];
    EXPECT_TRUE(comm.allTrue(same));
}

// The staggered grid's transfers (particles/FaceTransfer.hpp) on slabs: the same folding and
// filling as the cell fields, per component on its face lattice, with the same tolerances.
TEST(SlabFaceTransfers, FoldedFacesEqualSerialToRoundOffAndGathersAreBitIdentical) {
    const auto& comm = world();
    const Grid g = testGrid();
    const parallel::SlabDecomposition slabs(g, comm);
    const ParticleSet all = randomParticles(g, 3000, 17);
    std::vector<std::size_t> index;
    const ParticleSet own = ownParticles(all, slabs, index);
    for (KernelType kernel : {KernelType::linear, KernelType::quadratic, KernelType::cubic}) {
        VectorField m(g, 3), mu(g, 3);
        particleToFacesMomentum(all, kernel, true, m, mu);
        VectorField ms(slabs.localGrid(), 3, ghosts), mus(slabs.localGrid(), 3, ghosts);
        particleToFacesMomentum(own, kernel, true, ms, mus);
        parallel::addGhostsToOwners(ms, slabs, comm);
        parallel::addGhostsToOwners(mus, slabs, comm);
        double scale = 0;
        for (std::int64_t n = 0; n < m.size(); ++n) scale = std::max(scale, m.data()[n]);
        scale *= 7.0 * std::sqrt(3.0);
        double worst = 0;
        const Box in = ms.interior();
        for (int c = 0; c < 3; ++c)
            for (int k = in.lo[2]; k <= in.hi[2]; ++k)
                for (int j = in.lo[1]; j <= in.hi[1]; ++j)
                    for (int i = in.lo[0]; i <= in.hi[0]; ++i) {
                        worst = std::max(worst, std::abs(m(i, j, k, c) - ms(i, j, k, c)));
                        worst = std::max(worst, std::abs(mu(i, j, k, c) - mus(i, j, k, c)));
                    }
        EXPECT_LE(comm.max(worst), 64 * eps * scale) << toString(kernel);
    }
    VectorField uNew(g, 3), uOld(g, 3), sNew(slabs.localGrid(), 3, ghosts),
        sOld(slabs.localGrid(), 3, ghosts);
    fillVelocity(uNew);
    fillVelocity(uOld);
    fillVelocity(sNew);
    fillVelocity(sOld);
    for (std::int64_t n = 0; n < uOld.size(); ++n) uOld.data()[n] *= 0.7;
    for (std::int64_t n = 0; n < sOld.size(); ++n) sOld.data()[n] *= 0.7;
    parallel::fillGhosts(sNew, slabs, comm);
    parallel::fillGhosts(sOld, slabs, comm);
    for (KernelType kernel : {KernelType::linear, KernelType::quadratic, KernelType::cubic})
        for (TransferScheme scheme : {TransferScheme::pic, TransferScheme::flip,
                                      TransferScheme::blend, TransferScheme::apic}) {
            ParticleSet serial = all, mine = own;
            facesToParticles(serial, kernel, scheme, 0.9, uNew, uOld);
            facesToParticles(mine, kernel, scheme, 0.9, sNew, sOld);
            bool same = true;
            for (std::size_t q = 0; q < mine.size(); ++q)
                same = same && mine.velocity(q) == serial.velocity(index[q]) &&
                       mine.affine(q) == serial.affine(index[q]);
            EXPECT_TRUE(comm.allTrue(same)) << toString(kernel) << " " << toString(scheme);
        }
    std::array<std::vector<double>, 3> a, b;
    interpolateFaces(uNew, KernelType::quadratic, all.x, a);
    interpolateFaces(sNew, KernelType::quadratic, own.x, b);
    bool same = true;
    for (std::size_t q = 0; q < own.size(); ++q)
        for (int c = 0; c < 3; ++c) same = same && b[c][q] == a[c][index[q]];
    EXPECT_TRUE(comm.allTrue(same));
}

TEST(SlabTransfers, StencilBeyondTheGhostPlanesIsARunError) {
    const auto& comm = world();
    if (comm.size() == 1) GTEST_SKIP() << "one rank holds the whole grid (no slab window)";
    const Grid g = testGrid();
    const parallel::SlabDecomposition slabs(g, comm);
    // One particle just above the top ghost plane of this rank's window (unwrapped).
    const int r = slabs.rank();
    ParticleSet p;
    const double z = g.origin()[2] + (slabs.z0(r) + slabs.planes(r) + ghosts + 0.5) * g.spacing(2);
    p.push_back(Vec3(0.0, 0.5, z), Vec3(1, 0, 0), 1.0);
    ScalarField m(slabs.localGrid(), 1, ghosts);
    VectorField mv(slabs.localGrid(), 3, ghosts);
    EXPECT_THROW(particleToGridMomentum(p, KernelType::quadratic, false, m, mv), RunError);
    VectorField u(slabs.localGrid(), 3, ghosts);
    EXPECT_THROW(gridToParticle(p, KernelType::quadratic, TransferScheme::pic, 0, u, u), RunError);
    EXPECT_THROW(advect(p, AdvectionScheme::rk2, 0.01, u, KernelType::quadratic), RunError);
}

TEST(SlabSeeding, SlabSeedsAreTheSerialSeedsSplitBySlab) {
    const auto& comm = world();
    const Grid g = testGrid();
    const parallel::SlabDecomposition slabs(g, comm);
    const ParticleSet serial = seedParticles(g, 8, 5, 1.0);
    const ParticleSet own = seedParticlesOfCells(g, slabs.localGrid().local(), 8, 5, 1.0);
    const std::int64_t offset = comm.exclusiveScan(std::int64_t(own.size()));
    EXPECT_EQ(comm.sum(std::int64_t(own.size())), std::int64_t(serial.size()));
    bool same = true;
    for (std::size_t q = 0; q < own.size(); ++q)
        same = same && own.position(q) == serial.position(std::size_t(offset) + q);
    EXPECT_TRUE(comm.allTrue(same));
}

TEST(SlabDiagnostics, ParticleDiagnosticsOnSlabsEqualSerialToRoundOff) {
    const auto& comm = world();
    const Grid g = testGrid();
    const parallel::SlabDecomposition slabs(g, comm);
    const ParticleSet all = randomParticles(g, 3000, 11);
    std::vector<std::size_t> index;
    const ParticleSet own = ownParticles(all, slabs, index);
    VectorField U(g, 3), Us(slabs.localGrid(), 3);
    fillVelocity(U);
    fillVelocity(Us);
    Spectral spectral(g, FftPlanner::estimate);
    Spectral slabSpectral(slabs, comm, FftPlanner::estimate);
    const auto inertia = [&g](const Vec3& x, int) {
        return kernelInertia(KernelType::quadratic, g, x);
    };
    DiagnosticsInput in;
    in.grid = &g;
    in.U = &U;
    in.particles = &all;
    in.inertia = inertia;
    in.spectral = &spectral;
    const Diagnostics a = computeDiagnostics(in);
    in.U = &Us;
    in.particles = &own;
    in.spectral = &slabSpectral;
    const Diagnostics b = computeDiagnostics(in, slabs, comm);
    // Sums of |terms|: the mass, mass × max speed (√3), × the box's half diagonal.
    const double mass = a.mass, speed = std::sqrt(3.0), arm = 0.5 * g.length().norm();
    EXPECT_NEAR(b.mass, a.mass, 64 * eps * mass);
    EXPECT_LE((b.momentum - a.momentum).norm(), 64 * eps * mass * speed);
    EXPECT_LE((b.angularMomentum - a.angularMomentum).norm(), 64 * eps * mass * speed * arm * 4);
    EXPECT_NEAR(b.kineticEnergy, a.kineticEnergy, 64 * eps * a.kineticEnergy);
    const double fft = 4 * eps * std::log2(double(g.cellCount()));
    EXPECT_NEAR(b.enstrophy, a.enstrophy, fft * a.enstrophy * 4);
    EXPECT_NEAR(b.maxDivergence, a.maxDivergence, 16 * eps * a.maxDivergence + 1e-300);
    EXPECT_FALSE(b.maxDivergenceOmega.has_value()); // as serially without a given omega
}

} // namespace
