// Collective fields.h5 and particles.h5 against the serial writers, slab reads on any rank
// count, and the time directory written by all ranks.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

#include "MpiTest.hpp"
#include "core/Field.hpp"
#include "io/FieldFile.hpp"
#include "io/Hdf5Inspect.hpp"
#include "io/ParticleFile.hpp"
#include "io/TimeDirectories.hpp"
#include "io/TimeDirectoryWriter.hpp"
#include "parallel/SlabDecomposition.hpp"

using namespace fieldkit;
using fieldkit::test::sharedScratch;
using fieldkit::test::world;

namespace {

const Grid smallGrid({6, 5, 7}, Vec3(0.5, -1.0, 0.0), Vec3(3.0, 2.5, 3.5));
const io::FileMeta meta{1.25, 42, "test_parallel_io"};

// Values unique per cell and component with full mantissas, so any misplaced or rounded value
// shows.
double value(int i, int j, int k, int c) {
    return std::sin(1.0 + i + 7.0 * j + 49.0 * k + 0.3 * c);
}

template <class T>
Field<T> tagged(const Grid& g, int components, int ghosts) {
    Field<T> f(g, components, ghosts);
    f.fill(T(-7));
    const Box in = f.interior();
    for (int c = 0; c < components; ++c)
        for (int k = in.lo[2]; k <= in.hi[2]; ++k)
            for (int j = in.lo[1]; j <= in.hi[1]; ++j)
                for (int i = in.lo[0]; i <= in.hi[0]; ++i)
                    f(i, j, k, c) = std::is_same_v<T, std::uint8_t>
                                        ? T((i + 3 * j + 5 * k + c) % 251)
                                        : T(value(i, j, k, c));
    return f;
}

template <class T>
void expectInteriorBitsEqual(const Field<T>& a, const Field<T>& b, const std::string& what) {
    const Box in = a.interior();
    ASSERT_EQ(in, b.interior());
    int wrong = 0;
    for (int c = 0; c < a.components(); ++c)
        for (int k = in.lo[2]; k <= in.hi[2]; ++k)
            for (int j = in.lo[1]; j <= in.hi[1]; ++j)
                for (int i = in.lo[0]; i <= in.hi[0]; ++i)
                    if (std::memcmp(&a(i, j, k, c), &b(i, j, k, c), sizeof(T)) != 0 && wrong++ < 3)
                        ADD_FAILURE() << what << " rank " << world().rank() << " (" << i << "," << j
                                      << "," << k << "," << c << ")";
    EXPECT_EQ(wrong, 0) << what;
}

// Every kind of dataset the serial writer has, from this grid (whole or a slab).
void writeAll(io::FieldFileWriter& w, const Grid& g) {
    w.write("p", tagged<double>(g, 1, 1));
    w.write("U", tagged<double>(g, 3, 2));
    w.write("rhoFloat", tagged<float>(g, 1, 0));
    w.write("solid", tagged<std::uint8_t>(g, 1, 0));
    w.writeComponentMajor("f", tagged<double>(g, 4, 1));
    w.writeAttribute("nu", 0.01);
    w.writeAttribute("substeps", std::int64_t(3));
    w.writeAttribute("collision", std::string("TRT"));
    w.writeAttribute("g", std::vector<double>{0.0, 0.0, -9.81});
    w.close();
}

std::filesystem::path writeSerialReference(const std::filesystem::path& dir, const Grid& g) {
    const auto path = dir / "serial.h5";
    if (world().isRoot()) {
        io::FieldFileWriter w(path, g, meta, parallel::Communicator::serial());
        writeAll(w, g);
    }
    world().barrier();
    return path;
}

} // namespace

void expectCollectiveFileIsSerialFile(const Grid& grid, const std::string& label) {
    SCOPED_TRACE(label);
    const auto dir = sharedScratch("collective_" + label);
    const auto serialPath = writeSerialReference(dir, grid);
    const parallel::SlabDecomposition slabs(grid, world());
    const auto path = dir / "parallel.h5";
    {
        io::FieldFileWriter w(path, slabs.localGrid(), meta, world());
        writeAll(w, slabs.localGrid());
    }
    // Every rank reads the whole file serially, as the utilities do.
    const io::FieldFileReader serial(serialPath, grid), parallel(path, grid);
    EXPECT_EQ(parallel.datasets(), serial.datasets());
    EXPECT_EQ(parallel.meta().time, meta.time);
    EXPECT_EQ(parallel.meta().step, meta.step);
    EXPECT_EQ(parallel.meta().solver, meta.solver);
    EXPECT_EQ(parallel.attribute<std::string>("collision"), "TRT");
    EXPECT_EQ(parallel.attribute<std::vector<double>>("g"), (std::vector<double>{0, 0, -9.81}));
    for (const auto& name : serial.datasets())
        EXPECT_EQ(parallel.info(name).dims, serial.info(name).dims) << name;
    auto readBoth = [&](auto field, const std::string& name, bool componentMajor) {
        auto fromSerial = field;
        if constexpr (!std::is_same_v<decltype(field), Field<std::uint8_t>>) {
            if (componentMajor) {
                parallel.readComponentMajor(name, field);
                serial.readComponentMajor(name, fromSerial);
                return expectInteriorBitsEqual(field, fromSerial, name);
            }
        }
        parallel.read(name, field);
        serial.read(name, fromSerial);
        expectInteriorBitsEqual(field, fromSerial, name);
    };
    readBoth(Field<double>(grid, 1, 0), "p", false);
    readBoth(Field<double>(grid, 3, 0), "U", false);
    readBoth(Field<float>(grid, 1, 0), "rhoFloat", false);
    readBoth(Field<std::uint8_t>(grid, 1, 0), "solid", false);
    readBoth(Field<double>(grid, 4, 0), "f", true);
    // Same chunks, same filters: every stored (filtered) chunk has the serial file's size.
    for (const auto& name : serial.datasets()) {
        const auto a = io::storedChunks(path, name), b = io::storedChunks(serialPath, name);
        ASSERT_EQ(a.size(), b.size()) << name;
        for (std::size_t c = 0; c < a.size(); ++c) EXPECT_EQ(a[c].size, b[c].size) << name;
    }
    world().barrier();
}

TEST(FieldFileOnRanks, CollectiveWriteReadsBackBitIdenticalToSerialWriter) {
    expectCollectiveFileIsSerialFile(smallGrid, "one_chunk");
    // 16 planes of 64 x 64 doubles per 512 KiB chunk: slabs of 20 or 14 planes share chunks.
    expectCollectiveFileIsSerialFile(Grid({64, 64, 40}, Vec3::Zero(), Vec3::Ones()),
                                     "shared_chunks");
}

TEST(FieldFileOnRanks, FileWrittenOnTwoRanksReadsBackOnThisRankCount) {
    const auto dir = sharedScratch("restart");
    const auto path = dir / "two.h5";
    // Ranks 0 and 1 write (rank 0 alone on one rank); all ranks read their own slab.
    const int writers = std::min(world().size(), 2);
    MPI_Comm sub;
    MPI_Comm_split(world().comm(), world().rank() < writers ? 0 : MPI_UNDEFINED, world().rank(),
                   &sub);
    if (sub != MPI_COMM_NULL) {
        const auto comm = parallel::Communicator::fromHandle(sub);
        const parallel::SlabDecomposition slabs(smallGrid, comm);
        ASSERT_EQ(slabs.ranks(), writers);
        io::FieldFileWriter w(path, slabs.localGrid(), meta, comm);
        w.write("U", tagged<double>(slabs.localGrid(), 3, 1));
        w.writeComponentMajor("f", tagged<double>(slabs.localGrid(), 2, 0));
        w.close();
        MPI_Comm_free(&sub);
    }
    world().barrier();
    const parallel::SlabDecomposition slabs(smallGrid, world());
    const io::FieldFileReader reader(path, smallGrid);
    Field<double> u(slabs.localGrid(), 3, 1), f(slabs.localGrid(), 2, 0);
    reader.read("U", u);
    reader.readComponentMajor("f", f);
    expectInteriorBitsEqual(u, tagged<double>(slabs.localGrid(), 3, 1), "U");
    expectInteriorBitsEqual(f, tagged<double>(slabs.localGrid(), 2, 0), "f");
    world().barrier();
}

TEST(ParticleFileOnRanks, RowsAreInRankOrderAndReadBySerialReader) {
    const auto dir = sharedScratch("particles");
    const auto path = dir / "particles.h5";
    const int r = world().rank();
    // Rank 1 has none: an empty selection still takes part in the collective write.
    const std::size_t n = r == 1 ? 0 : std::size_t(3 + 2 * r);
    ParticleSet mine;
    mine.enableAffine();
    mine.enableCirculation();
    mine.resize(n);
    auto val = [&](std::size_t p, int q) { return 0.01 * (100 * r + 10 * double(p) + q) + 0.001; };
    for (std::size_t p = 0; p < n; ++p) {
        for (int a = 0; a < 3; ++a) {
            mine.x[a][p] = smallGrid.origin()[a] +
                           0.5 * smallGrid.length()[a] * (0.1 + 0.1 * a + 0.01 * double(p));
            mine.v[a][p] = val(p, a);
            mine.alpha[a][p] = -val(p, a);
        }
        for (int q = 0; q < 9; ++q) mine.C[q][p] = val(p, 10 + q);
        mine.mass[p] = val(p, 30);
    }
    io::writeParticles(path, smallGrid, meta, mine, world());
    world().barrier();
    const ParticleSet all = io::readParticles(path, smallGrid);
    const auto counts = world().allGather(std::int64_t(n));
    std::size_t row = std::size_t(world().exclusiveScan(std::int64_t(n)));
    std::int64_t total = 0;
    for (auto c : counts) total += c;
    ASSERT_EQ(std::int64_t(all.size()), total);
    ASSERT_TRUE(all.hasAffine());
    ASSERT_TRUE(all.hasCirculation());
    for (std::size_t p = 0; p < n; ++p, ++row) {
        for (int a = 0; a < 3; ++a) {
            EXPECT_EQ(all.x[a][row], mine.x[a][p]);
            EXPECT_EQ(all.v[a][row], mine.v[a][p]);
            EXPECT_EQ(all.alpha[a][row], mine.alpha[a][p]);
        }
        for (int q = 0; q < 9; ++q) EXPECT_EQ(all.C[q][row], mine.C[q][p]);
        EXPECT_EQ(all.mass[row], mine.mass[p]);
    }
    world().barrier();
}

TEST(ParticleFileOnRanks, RestartGivesEveryParticleToTheRankOfItsSlabOnce) {
    const auto dir = sharedScratch("particle_restart");
    const auto path = dir / "particles.h5";
    const double dz = smallGrid.spacing(2), z0 = smallGrid.origin()[2];
    const std::size_t n = 3 * std::size_t(smallGrid.cells(2)) + 1;
    if (world().isRoot()) { // serial file; masses are ids, positions on and between plane faces
        ParticleSet ps;
        ps.enableAffine();
        for (std::size_t p = 0; p < n; ++p) {
            const double z = p + 1 == n ? std::nextafter(z0 + smallGrid.length()[2], z0)
                                        : z0 + dz * (double(p) / 3.0);
            ps.push_back(Vec3(smallGrid.origin()[0] + 0.1, smallGrid.origin()[1] + 0.2, z),
                         Vec3::Zero(), double(p + 1));
        }
        io::writeParticles(path, smallGrid, meta, ps);
    }
    world().barrier();
    const parallel::SlabDecomposition slabs(smallGrid, world());
    io::FileMeta read;
    const ParticleSet mine = io::readParticles(path, smallGrid, slabs, read);
    EXPECT_EQ(read.step, meta.step);
    EXPECT_TRUE(mine.hasAffine());
    const Box slab = slabs.box(world().rank());
    double ids = 0, squares = 0;
    for (std::size_t p = 0; p < mine.size(); ++p) {
        const int k = std::min(int(std::floor((mine.x[2][p] - z0) / dz)), smallGrid.cells(2) - 1);
        EXPECT_TRUE(k >= slab.lo[2] && k <= slab.hi[2]) << "particle " << mine.mass[p];
        ids += mine.mass[p];
        squares += mine.mass[p] * mine.mass[p];
    }
    const double N = double(n);
    EXPECT_EQ(world().sum(std::int64_t(mine.size())), std::int64_t(n));
    EXPECT_EQ(world().sum(ids), N * (N + 1) / 2); // integers: exact in double
    EXPECT_EQ(world().sum(squares), N * (N + 1) * (2 * N + 1) / 6);
    world().barrier();
}

TEST(TimeDirectoryOnRanks, AppearsOnlyAfterEveryRankWroteAndCommitted) {
    const auto dir = sharedScratch("timedir");
    const parallel::SlabDecomposition slabs(smallGrid, world());
    {
        io::TimeDirectoryWriter time(dir, 0.5, 6, world());
        EXPECT_EQ(time.name(), "0.5");
        {
            io::FieldFileWriter w(time.path() / "fields.h5", slabs.localGrid(), meta, world());
            w.write("U", tagged<double>(slabs.localGrid(), 3, 0));
            w.close();
        }
        if (world().isRoot()) std::ofstream(time.path() / "rank0.txt") << "from rank 0\n";
        world().barrier();
        EXPECT_TRUE(io::listTimes(dir).empty()) << "visible before commit";
        time.commit();
    }
    const auto times = io::listTimes(dir);
    ASSERT_EQ(times.size(), 1u);
    EXPECT_TRUE(std::filesystem::exists(dir / "0.5" / "fields.h5"));
    EXPECT_TRUE(std::filesystem::exists(dir / "0.5" / "rank0.txt"));
    int entries = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++entries;
    EXPECT_EQ(entries, 1) << "a temporary was left";
    Field<double> u(slabs.localGrid(), 3, 0);
    io::FieldFileReader(dir / "0.5" / "fields.h5", smallGrid).read("U", u);
    expectInteriorBitsEqual(u, tagged<double>(slabs.localGrid(), 3, 0), "U");
    world().barrier();
}
