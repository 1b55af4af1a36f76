#include "io/ParallelParticleFile.hpp"

#include <array>
#include <stdexcept>
#include <vector>

#include "io/ParallelHdf5.hpp"
#include "io/ParticleFile.hpp"
#include "io/WriteFault.hpp"

namespace fieldkit::io {

namespace {

template <std::size_t n>
std::vector<double> interleave(const std::array<std::vector<double>, n>& columns,
                               std::size_t count) {
    std::vector<double> rows(count * n);
    for (std::size_t c = 0; c < n; ++c)
        for (std::size_t p = 0; p < count; ++p) rows[p * n + c] = columns[c][p];
    return rows;
}

// This rank's rows [offset, offset + count) of a (total, ...) dataset.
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
    if (rows.total > 0) { // all ranks agree on the total, so all skip or all write
        beforeCollectiveWrite(ctx.file, comm); // counted like the serial file's dataset write
        h5::Handle fileSpace = h5::selectBlock(dims, start, count);
        h5::Dims memDims = count;
        h5::Handle memSpace = h5::selectBlock(memDims, h5::Dims(count.size(), 0), count);
        h5::writeCollective(dataset.get(), ctx, name, type.memory, memSpace.get(), fileSpace.get(),
                            data.data());
    }
    if (dataset.close() < 0) ctx.fail("dataset '" + name + "': cannot write");
}

} // namespace

void writeParticlesCollective(const std::filesystem::path& path, const Grid& grid,
                              const FileMeta& meta, const ParticleSet& particles,
                              const parallel::Communicator& comm) {
    if (!comm.isParallel()) return writeParticles(path, grid, meta, particles);
    if (!comm.allTrue(particles.hasAffine()) && comm.anyTrue(particles.hasAffine()))
        throw std::invalid_argument("writeParticlesCollective: " + path.string() +
                                    ": some ranks have C and some do not");
    if (!comm.allTrue(particles.hasCirculation()) && comm.anyTrue(particles.hasCirculation()))
        throw std::invalid_argument("writeParticlesCollective: " + path.string() +
                                    ": some ranks have alpha and some do not");
    const h5::Context ctx{path.string(), false};
    h5::Handle file = h5::createParallelFile(path, comm);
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

ParticleSet readParticlesOfSlab(const std::filesystem::path& path, const Grid& grid,
                                const parallel::SlabDecomposition& slabs, FileMeta& meta) {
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
