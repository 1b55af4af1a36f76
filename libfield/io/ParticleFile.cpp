#include "io/ParticleFile.hpp"

#include <array>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include "io/Hdf5.hpp"
#include "io/ParallelHdf5.hpp"
#include "io/WriteFault.hpp"

namespace fieldkit::io {

namespace fs = std::filesystem;

namespace {

// Interleaves n structure-of-arrays columns into rows of n values, as the file stores them.
template <std::size_t n>
std::vector<double> interleave(const std::array<std::vector<double>, n>& columns,
                               std::size_t count) {
    std::vector<double> rows(count * n);
    for (std::size_t c = 0; c < n; ++c)
        for (std::size_t p = 0; p < count; ++p) rows[p * n + c] = columns[c][p];
    return rows;
}

template <std::size_t n>
void deinterleave(const std::vector<double>& rows, std::array<std::vector<double>, n>& columns,
                  std::size_t count) {
    for (std::size_t c = 0; c < n; ++c)
        for (std::size_t p = 0; p < count; ++p) columns[c][p] = rows[p * n + c];
}

// This rank's rows [offset, offset + count) of a (total, rowShape...) dataset; serially all.
struct Rows {
    hsize_t total, offset, count;
};

void writeRows(hid_t file, const h5::Context& ctx, const std::string& name, const Rows& rows,
               const h5::Dims& rowShape, const std::vector<double>& data,
               const parallel::Communicator& comm) {
    h5::Dims dims{rows.total}, start{rows.offset}, count{rows.count};
    for (hsize_t d : rowShape) {
        dims.push_back(d);
        start.push_back(0);
        count.push_back(d);
    }
    const h5::ElementType type = h5::elementType<double>();
    h5::Handle dataset = h5::createDataset(file, ctx, name, type, dims, true);
    if (rows.total > 0 && !comm.isParallel()) { // h5::write counts the write
        h5::write(dataset.get(), ctx, name, type.memory, H5S_ALL, H5S_ALL, data.data());
    } else if (rows.total > 0) { // all ranks agree on the total, so all skip or all write
        beforeCollectiveWrite(ctx.file, comm); // counted like the serial file's dataset write
        h5::Handle fileSpace = h5::selectBlock(dims, start, count);
        h5::Handle memSpace = h5::selectBlock(count, h5::Dims(count.size(), 0), count);
        h5::writeCollective(dataset.get(), ctx, name, type.memory, memSpace.get(), fileSpace.get(),
                            data.data());
    }
    if (dataset.close() < 0) ctx.fail("dataset '" + name + "': cannot write");
}

std::vector<double> readRows(hid_t file, const h5::Context& ctx, const std::string& name,
                             const h5::Dims& expected) {
    const h5::ElementType type = h5::elementType<double>();
    h5::Handle dataset = h5::openDataset(file, ctx, name, type, expected);
    std::size_t count = 1;
    for (hsize_t d : h5::datasetDims(dataset.get())) count *= std::size_t(d);
    std::vector<double> rows(count);
    if (count > 0) h5::read(dataset.get(), ctx, name, type.memory, H5S_ALL, H5S_ALL, rows.data());
    return rows;
}

void checkInsideBox(const ParticleSet& ps, const Grid& grid, const h5::Context& ctx) {
    const Vec3 lo = grid.origin();
    const Vec3 hi = grid.origin() + grid.length();
    for (std::size_t p = 0; p < ps.size(); ++p) {
        const Vec3 x = ps.position(p);
        bool inside = true;
        for (int a = 0; a < 3; ++a) inside = inside && x[a] >= lo[a] && x[a] < hi[a];
        if (inside) continue;
        char buf[320];
        std::snprintf(buf, sizeof buf,
                      "particle %zu at (%.17g, %.17g, %.17g) is outside the box [%.17g, %.17g) x "
                      "[%.17g, %.17g) x [%.17g, %.17g)",
                      p, x[0], x[1], x[2], lo[0], hi[0], lo[1], hi[1], lo[2], hi[2]);
        ctx.fail(buf);
    }
}

} // namespace

void writeParticles(const fs::path& path, const Grid& grid, const FileMeta& meta,
                    const ParticleSet& particles, const parallel::Communicator& comm) {
    if (!comm.allTrue(particles.hasAffine()) && comm.anyTrue(particles.hasAffine()))
        throw std::invalid_argument("writeParticles: " + path.string() +
                                    ": some ranks have C and some do not");
    if (!comm.allTrue(particles.hasCirculation()) && comm.anyTrue(particles.hasCirculation()))
        throw std::invalid_argument("writeParticles: " + path.string() +
                                    ": some ranks have alpha and some do not");
    const h5::Context ctx{path.string(), false};
    h5::Handle file = comm.isParallel() ? h5::createParallelFile(path, comm) : h5::createFile(path);
    beforeCollectiveWrite(path, comm); // the header attributes count as one write
    h5::writeMeta(file.get(), ctx, grid, meta);
    const std::size_t n = particles.size();
    const Rows rows{hsize_t(comm.sum(std::int64_t(n))),
                    hsize_t(comm.exclusiveScan(std::int64_t(n))), hsize_t(n)};
    writeRows(file.get(), ctx, "x", rows, {3}, interleave(particles.x, n), comm);
    writeRows(file.get(), ctx, "v", rows, {3}, interleave(particles.v, n), comm);
    writeRows(file.get(), ctx, "mass", rows, {}, particles.mass, comm);
    if (particles.hasAffine())
        writeRows(file.get(), ctx, "C", rows, {3, 3}, interleave(particles.C, n), comm);
    if (particles.hasCirculation())
        writeRows(file.get(), ctx, "alpha", rows, {3}, interleave(particles.alpha, n), comm);
    if (file.close() < 0) ctx.fail("cannot close HDF5 file");
}

ParticleSet readParticles(const fs::path& path, const Grid& grid, FileMeta& meta) {
    const h5::Context ctx{path.string(), true};
    h5::Handle file = h5::openFile(path);
    meta = h5::readMeta(file.get(), ctx, grid);

    const std::vector<double> x = readRows(file.get(), ctx, "x", {h5::anyExtent, 3});
    const std::size_t n = x.size() / 3;
    const hsize_t rows = n;
    ParticleSet ps;
    if (h5::hasDataset(file.get(), ctx, "C")) ps.enableAffine();
    if (h5::hasDataset(file.get(), ctx, "alpha")) ps.enableCirculation();
    ps.resize(n);
    deinterleave(x, ps.x, n);
    deinterleave(readRows(file.get(), ctx, "v", {rows, 3}), ps.v, n);
    ps.mass = readRows(file.get(), ctx, "mass", {rows});
    if (ps.hasAffine()) deinterleave(readRows(file.get(), ctx, "C", {rows, 3, 3}), ps.C, n);
    if (ps.hasCirculation())
        deinterleave(readRows(file.get(), ctx, "alpha", {rows, 3}), ps.alpha, n);
    checkInsideBox(ps, grid, ctx);
    return ps;
}

ParticleSet readParticles(const fs::path& path, const Grid& grid) {
    FileMeta meta;
    return readParticles(path, grid, meta);
}

ParticleSet readParticles(const fs::path& path, const Grid& grid,
                          const parallel::SlabDecomposition& slabs, FileMeta& meta) {
    if (slabs.ranks() == 1) return readParticles(path, grid, meta);
    const ParticleSet all = readParticles(path, grid, meta);
    ParticleSet mine;
    if (all.hasAffine()) mine.enableAffine();
    if (all.hasCirculation()) mine.enableCirculation();
    std::vector<std::size_t> kept;
    for (std::size_t p = 0; p < all.size(); ++p)
        if (slabs.ownerOf(all.position(p)) == slabs.rank()) kept.push_back(p);
    mine.resize(kept.size());
    for (std::size_t q = 0; q < kept.size(); ++q) {
        const std::size_t p = kept[q];
        for (int a = 0; a < 3; ++a) {
            mine.x[a][q] = all.x[a][p];
            mine.v[a][q] = all.v[a][p];
            if (all.hasCirculation()) mine.alpha[a][q] = all.alpha[a][p];
        }
        for (int c = 0; all.hasAffine() && c < 9; ++c) mine.C[c][q] = all.C[c][p];
        mine.mass[q] = all.mass[p];
    }
    return mine;
}

} // namespace fieldkit::io
