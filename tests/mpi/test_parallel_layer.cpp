// The communicator, the slab decomposition and the ghost-plane exchange on 1, 2 and 3 ranks.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "MpiTest.hpp"
#include "core/Error.hpp"
#include "core/Field.hpp"
#include "parallel/Halo.hpp"
#include "parallel/ParticleMigration.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "run/Signals.hpp"
#include "run/StopFlag.hpp"

using namespace fieldkit;
using fieldkit::test::world;

namespace {

Grid periodicGrid(Index3 cells) { return Grid(cells, Vec3::Zero(), Vec3(1.0, 2.0, 3.0)); }

Grid wallsInZ(Index3 cells) {
    std::array<FaceCondition, 6> faces{};
    faces[zmin].kind = BoundaryKind::wall;
    faces[zmax].kind = BoundaryKind::wall;
    return Grid(cells, Vec3::Zero(), Vec3::Ones(), faces);
}

// A value unique to each cell and component, so a wrong copy cannot go unseen.
double tag(int i, int j, int k, int c) { return 1e6 * c + 1e4 * k + 1e2 * j + i + 0.25; }

} // namespace

TEST(Communicator, ReductionsCombineEveryRank) {
    const auto& comm = world();
    const int n = comm.size();
    EXPECT_EQ(comm.sum(std::int64_t(comm.rank() + 1)), std::int64_t(n * (n + 1) / 2));
    EXPECT_EQ(comm.max(double(comm.rank())), double(n - 1));
    EXPECT_EQ(comm.min(double(comm.rank())), 0.0);
    std::vector<double> v{1.0, double(comm.rank())};
    comm.sum(v);
    EXPECT_EQ(v[0], double(n));
    EXPECT_EQ(v[1], double(n * (n - 1) / 2));
    EXPECT_EQ(comm.exclusiveScan(std::int64_t(10)), std::int64_t(10 * comm.rank()));
}

TEST(Communicator, StopFlagOfOneRankStopsAll) {
    const auto& comm = world();
    EXPECT_FALSE(comm.anyTrue(false));
    EXPECT_TRUE(comm.anyTrue(comm.rank() == comm.size() - 1)); // only the last rank was signalled
    EXPECT_TRUE(comm.allTrue(true));
    EXPECT_EQ(comm.allTrue(comm.rank() == 0), comm.size() == 1);
}

TEST(Communicator, BroadcastGivesEveryRankRootsString) {
    const auto& comm = world();
    std::string text = comm.isRoot() ? std::string("(fftw-3.3.10 wisdom\n  ...)") : "other";
    comm.broadcast(text);
    EXPECT_EQ(text, "(fftw-3.3.10 wisdom\n  ...)");
    std::string empty = comm.isRoot() ? "" : "not empty";
    comm.broadcast(empty);
    EXPECT_EQ(empty, "");
}

TEST(Communicator, SerialStandInIsOneRankWithoutMpi) {
    const auto serial = parallel::Communicator::serial();
    EXPECT_FALSE(serial.isParallel());
    EXPECT_EQ(serial.size(), 1);
    EXPECT_EQ(serial.sum(2.5), 2.5);
    EXPECT_TRUE(serial.anyTrue(true));
    EXPECT_EQ(serial.exclusiveScan(std::int64_t(7)), 0);
    std::string s = "kept";
    serial.broadcast(s);
    EXPECT_EQ(s, "kept");
}

TEST(SlabDecomposition, SlabsCoverEveryCellExactlyOnce) {
    const auto& comm = world();
    for (int nz : {3, 7, 8, 16, 33}) {
        const Grid grid = periodicGrid({5, 4, nz});
        const parallel::SlabDecomposition slabs(grid, comm);
        ASSERT_EQ(slabs.ranks(), comm.size());
        std::vector<int> covered(std::size_t(nz), 0);
        std::int64_t cells = 0;
        for (int r = 0; r < slabs.ranks(); ++r) {
            const Box b = slabs.box(r);
            EXPECT_EQ(b.size(0), 5);
            EXPECT_EQ(b.size(1), 4);
            EXPECT_GT(b.size(2), 0) << "rank " << r << " empty for nz " << nz;
            cells += b.count();
            for (int k = b.lo[2]; k <= b.hi[2]; ++k) {
                ++covered[std::size_t(k)];
                EXPECT_EQ(slabs.owner(k), r);
            }
        }
        EXPECT_EQ(cells, grid.cellCount());
        for (int k = 0; k < nz; ++k) EXPECT_EQ(covered[std::size_t(k)], 1) << "plane " << k;
        EXPECT_EQ(slabs.localGrid().local(), slabs.box(comm.rank()));
        // Every rank holds the same table.
        EXPECT_EQ(comm.sum(std::int64_t(slabs.localGrid().local().count())), grid.cellCount());
    }
}

TEST(SlabDecomposition, EmptyRankIsAnInputErrorNamingCells) {
    const auto& comm = world();
    if (comm.size() < 3) GTEST_SKIP() << "needs 3 ranks (nz = 4 gives FFTW blocks 2, 2, 0)";
    const Grid grid = periodicGrid({4, 4, 4});
    try {
        parallel::SlabDecomposition slabs(grid, comm);
        FAIL() << "no error for nz = 4 on " << comm.size() << " ranks";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("cells"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("nz = 4"), std::string::npos) << e.what();
    }
}

namespace {

// Fills a slab field with tags, exchanges ghosts and compares every allocated cell (ghosts
// included) with the serial field after fillPeriodicGhosts.
void expectSerialGhosts(const Grid& grid, int components, int ghosts) {
    const auto& comm = world();
    const parallel::SlabDecomposition slabs(grid, comm);
    Field<double> serial(grid, components, ghosts); // grid.local() is the whole grid
    Field<double> slab(slabs.localGrid(), components, ghosts);
    serial.fill(-1.0);
    slab.fill(-1.0);
    for (int c = 0; c < components; ++c)
        for (int k = 0; k < grid.cells(2); ++k)
            for (int j = 0; j < grid.cells(1); ++j)
                for (int i = 0; i < grid.cells(0); ++i) {
                    serial(i, j, k, c) = tag(i, j, k, c);
                    if (slab.interior().contains(i, j, k)) slab(i, j, k, c) = tag(i, j, k, c);
                }
    fillPeriodicGhosts(serial);
    parallel::fillGhosts(slab, slabs, comm);
    const Box b = slab.allocated();
    int wrong = 0;
    for (int c = 0; c < components; ++c)
        for (int k = b.lo[2]; k <= b.hi[2]; ++k)
            for (int j = b.lo[1]; j <= b.hi[1]; ++j)
                for (int i = b.lo[0]; i <= b.hi[0]; ++i)
                    if (slab(i, j, k, c) != serial(i, j, k, c) && wrong++ < 5)
                        ADD_FAILURE() << "rank " << comm.rank() << " (" << i << "," << j << "," << k
                                      << "," << c << "): " << slab(i, j, k, c) << " != serial "
                                      << serial(i, j, k, c);
    EXPECT_EQ(wrong, 0);
}

} // namespace

TEST(Halo, PeriodicGhostPlanesEqualSerialGhosts) {
    expectSerialGhosts(periodicGrid({4, 3, 7}), 3, 1);
    expectSerialGhosts(periodicGrid({4, 3, 9}), 1, 2);
}

TEST(Halo, GhostsWiderThanASlabComeFromFartherRanks) {
    expectSerialGhosts(periodicGrid({3, 2, 6}), 2, 3); // slabs of 2 or 3 planes, 3 ghosts
}

TEST(Halo, WallGhostPlanesAreLeftToTheBoundaryCondition) {
    expectSerialGhosts(wallsInZ({4, 3, 8}), 2, 1);
    expectSerialGhosts(wallsInZ({3, 3, 5}), 1, 2);
}

namespace {

// A particle-to-grid scatter with a (2 reach + 1)³ footprint of integer weights, done serially
// on the whole grid (indices wrapped on periodic axes, clipped at walls) and on the slabs (each
// rank scatters the particles of its planes into a field with `reach` ghosts, then
// addGhostsToOwners). Integer values make every sum exact, so the slab result must equal the
// serial one bit for bit whatever the order of additions.
void expectSerialScatter(const Grid& grid, int components, int reach, int ghosts) {
    const auto& comm = world();
    const parallel::SlabDecomposition slabs(grid, comm);
    const Index3 n = grid.cells();
    Field<double> serial(grid, components, 0);
    Field<double> slab(slabs.localGrid(), components, ghosts);
    serial.fill(0.0);
    slab.fill(0.0);
    constexpr double sentinel = -7.0; // in the ghosts beyond walls: must stay there
    const Box all = slab.allocated();
    for (int c = 0; c < components; ++c)
        for (int k = all.lo[2]; k <= all.hi[2]; ++k)
            for (int j = all.lo[1]; j <= all.hi[1]; ++j)
                for (int i = all.lo[0]; i <= all.hi[0]; ++i)
                    if (!grid.periodic(2) && (k < 0 || k >= n[2])) slab(i, j, k, c) = sentinel;
    auto wrap = [&](int a, int i) { return ((i % n[a]) + n[a]) % n[a]; };
    for (int k = 0; k < n[2]; ++k) // one particle per cell, weights by offset and cell
        for (int j = 0; j < n[1]; ++j)
            for (int i = 0; i < n[0]; ++i)
                for (int dz = -reach; dz <= reach; ++dz)
                    for (int dy = -reach; dy <= reach; ++dy)
                        for (int dx = -reach; dx <= reach; ++dx) {
                            if (!grid.periodic(2) && (k + dz < 0 || k + dz >= n[2])) continue;
                            for (int c = 0; c < components; ++c) {
                                const double w = 1 + (i + 2 * j + 3 * k + 5 * c) % 7 +
                                                 (dx + 3 * dy + 9 * dz + 40);
                                serial(wrap(0, i + dx), wrap(1, j + dy),
                                       grid.periodic(2) ? wrap(2, k + dz) : k + dz, c) += w;
                                if (slab.interior().contains(i, j, k))
                                    slab(i + dx, j + dy, k + dz, c) += w;
                            }
                        }
    parallel::addGhostsToOwners(slab, slabs, comm);
    int wrong = 0;
    for (int c = 0; c < components; ++c)
        for (int k = all.lo[2]; k <= all.hi[2]; ++k)
            for (int j = all.lo[1]; j <= all.hi[1]; ++j)
                for (int i = all.lo[0]; i <= all.hi[0]; ++i) {
                    double expected = 0.0; // ghosts end zeroed, wall ghosts keep the sentinel
                    if (slab.interior().contains(i, j, k))
                        expected = serial(i, j, k, c);
                    else if (!grid.periodic(2) && (k < 0 || k >= n[2]))
                        expected = sentinel;
                    if (slab(i, j, k, c) != expected && wrong++ < 5)
                        ADD_FAILURE()
                            << "rank " << comm.rank() << " (" << i << "," << j << "," << k << ","
                            << c << "): " << slab(i, j, k, c) << " != " << expected;
                }
    EXPECT_EQ(wrong, 0);
}

} // namespace

TEST(Halo, AddGhostsToOwnersEqualsTheSerialPeriodicScatter) {
    expectSerialScatter(periodicGrid({5, 4, 7}), 3, 2, 2);
    expectSerialScatter(periodicGrid({4, 3, 9}), 1, 1, 2); // ghosts wider than the footprint
}

TEST(Halo, AddGhostsToOwnersReachesRanksBeyondTheNeighbour) {
    expectSerialScatter(periodicGrid({3, 4, 6}), 2, 3, 3); // slabs of 2 or 3 planes, reach 3
}

TEST(Halo, AddGhostsToOwnersLeavesWallGhostsAlone) {
    expectSerialScatter(wallsInZ({4, 3, 8}), 2, 2, 2);
}

TEST(ParticleMigration, EveryParticleEndsOnItsOwnerOnceInStableOrder) {
    const auto& comm = world();
    const Grid grid = periodicGrid({4, 4, 7});
    const parallel::SlabDecomposition slabs(grid, comm);
    ParticleSet p;
    p.enableCirculation();
    const int count = 40 + 3 * comm.rank(); // ranks hold different numbers
    for (int q = 0; q < count; ++q) {
        // Spread over the whole box, so particles leave for every rank; the id in mass.
        const Vec3 x(0.9 * ((q * 7) % 10) / 10.0, 1.9 * ((q * 3) % 10) / 10.0,
                     3.0 * ((q * 37 + 11 * comm.rank()) % 100) / 100.0);
        const double id = 1000.0 * comm.rank() + q;
        p.push_back(x, Vec3(id, -id, 2 * id), id);
        for (int a = 0; a < 3; ++a) p.alpha[std::size_t(a)].back() = id + a;
    }
    std::size_t stayed = 0;
    for (std::size_t q = 0; q < p.size(); ++q)
        stayed += slabs.ownerOf(p.position(q)) == comm.rank();
    const std::size_t left = parallel::migrateParticles(p, slabs, comm);
    EXPECT_EQ(left + stayed, std::size_t(count));
    EXPECT_EQ(comm.sum(std::int64_t(p.size())),
              comm.sum(std::int64_t(count))); // none lost, none doubled (ids checked below)
    double previous = -1.0;
    int previousSource = comm.rank();
    bool arrivals = false;
    for (std::size_t q = 0; q < p.size(); ++q) {
        EXPECT_EQ(slabs.ownerOf(p.position(q)), comm.rank());
        const double id = p.mass[q];
        EXPECT_EQ(p.v[0][q], id);
        EXPECT_EQ(p.v[1][q], -id);
        EXPECT_EQ(p.v[2][q], 2 * id);
        for (int a = 0; a < 3; ++a) EXPECT_EQ(p.alpha[std::size_t(a)][q], id + a);
        // Kept particles first in their order, then each source rank's in its order.
        const int source = int(id / 1000.0);
        if (q < stayed) {
            EXPECT_EQ(source, comm.rank());
            EXPECT_GT(id, previous);
        } else {
            EXPECT_NE(source, comm.rank());
            if (arrivals && source == previousSource) {
                EXPECT_GT(id, previous);
            } else if (arrivals) {
                EXPECT_GT(source, previousSource);
            }
            arrivals = true;
        }
        previous = id;
        previousSource = source;
    }
    // Every id once over all ranks: the sum of ids is that of the particles made.
    double made = 0.0, held = 0.0;
    for (int q = 0; q < count; ++q) made += 1000.0 * comm.rank() + q;
    for (double id : p.mass) held += id;
    EXPECT_EQ(comm.sum(held), comm.sum(made));
}

// Last in this file: the process-wide stop flag stays set.
TEST(StopFlag, SignalOnOneRankStopsEveryRankAfterTheSameStep) {
    const auto& comm = world();
    EXPECT_FALSE(stopRequestedOnAnyRank(comm));
    if (comm.rank() == comm.size() - 1) requestStop(); // as SIGTERM reaching one rank first
    EXPECT_TRUE(stopRequestedOnAnyRank(comm));
}
