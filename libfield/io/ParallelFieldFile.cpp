#include "io/ParallelFieldFile.hpp"

#include <stdexcept>
#include <type_traits>

#include "io/FieldFile.hpp"
#include "io/ParallelHdf5.hpp"

namespace fieldkit::io {

namespace fs = std::filesystem;

namespace {

// The rank's slab in the global dataset and in its allocated buffer (as FieldFile.cpp lays a
// field out): scalar and component-major fields are selected in place, point-major
// (nz, ny, nx, n) ones go through a packed copy of the interior.
struct SlabLayout {
    h5::Dims fileDims, fileStart, count;
    h5::Dims memDims, memStart, memCount;
    bool packed = false;
};

template <class T>
SlabLayout slabLayout(const Grid& grid, const Field<T>& f, bool componentMajor) {
    const Box in = f.interior();
    const Box all = f.allocated();
    const auto nc = hsize_t(f.components());
    auto zyx = [](Index3 v) { return h5::Dims{hsize_t(v[2]), hsize_t(v[1]), hsize_t(v[0])}; };
    const h5::Dims global = zyx(grid.cells());
    const h5::Dims start = zyx(in.lo);
    const h5::Dims count = zyx({in.size(0), in.size(1), in.size(2)});
    const h5::Dims allocated = zyx({all.size(0), all.size(1), all.size(2)});
    const h5::Dims offset = zyx({in.lo[0] - all.lo[0], in.lo[1] - all.lo[1], in.lo[2] - all.lo[2]});
    auto with = [](hsize_t first, const h5::Dims& d) {
        h5::Dims r{first};
        r.insert(r.end(), d.begin(), d.end());
        return r;
    };
    SlabLayout l;
    if (componentMajor || nc == 1) {
        l.fileDims = componentMajor ? with(nc, global) : global;
        l.fileStart = componentMajor ? with(0, start) : start;
        l.count = componentMajor ? with(nc, count) : count;
        l.memDims = with(nc, allocated); // (1, nz, ny, nx) for a scalar: same element count
        l.memStart = with(0, offset);
        l.memCount = with(nc, count);
    } else {
        l.fileDims = global;
        l.fileDims.push_back(nc);
        l.fileStart = start;
        l.fileStart.push_back(0);
        l.count = count;
        l.count.push_back(nc);
        l.memDims = l.count;
        l.memStart = h5::Dims(4, 0);
        l.memCount = l.count;
        l.packed = true;
    }
    return l;
}

template <class T>
std::vector<T> packInterior(const Field<T>& f) {
    const Box in = f.interior();
    const int nc = f.components();
    std::vector<T> out(std::size_t(in.count() * nc));
    const auto v = f.view();
    std::size_t n = 0;
    for (int k = in.lo[2]; k <= in.hi[2]; ++k)
        for (int j = in.lo[1]; j <= in.hi[1]; ++j)
            for (int i = in.lo[0]; i <= in.hi[0]; ++i)
                for (int c = 0; c < nc; ++c) out[n++] = v(i, j, k, c);
    return out;
}

} // namespace

struct ParallelFieldFileWriter::Impl {
    fs::path path;
    std::unique_ptr<FieldFileWriter> serial; // the serial stand-in's writer
    h5::Context ctx;
    Grid grid;
    h5::Handle file;
};

ParallelFieldFileWriter::ParallelFieldFileWriter(const fs::path& path, const Grid& grid,
                                                 const FileMeta& meta,
                                                 const parallel::Communicator& comm)
    : impl_(std::make_unique<Impl>()) {
    impl_->path = path;
    if (!comm.isParallel()) {
        impl_->serial = std::make_unique<FieldFileWriter>(path, grid, meta);
        return;
    }
    impl_->ctx = {path.string(), false};
    impl_->grid = grid;
    impl_->file = h5::createParallelFile(path, comm);
    h5::writeMeta(impl_->file.get(), impl_->ctx, grid, meta);
}

ParallelFieldFileWriter::~ParallelFieldFileWriter() = default;
ParallelFieldFileWriter::ParallelFieldFileWriter(ParallelFieldFileWriter&&) noexcept = default;
ParallelFieldFileWriter&
ParallelFieldFileWriter::operator=(ParallelFieldFileWriter&&) noexcept = default;

const fs::path& ParallelFieldFileWriter::path() const { return impl_->path; }

template <class T>
void ParallelFieldFileWriter::writeField(const std::string& name, const Field<T>& field,
                                         bool componentMajor) {
    Impl& m = *impl_;
    if (m.serial) {
        if constexpr (std::is_same_v<T, std::uint8_t>)
            m.serial->write(name, field);
        else if (componentMajor)
            m.serial->writeComponentMajor(name, field);
        else
            m.serial->write(name, field);
        return;
    }
    if (m.file.get() < 0)
        throw std::logic_error("ParallelFieldFileWriter: " + m.path.string() + " is closed");
    if (field.grid().cells() != m.grid.cells() || !(field.interior() == m.grid.local()))
        throw std::invalid_argument("ParallelFieldFileWriter: field '" + name + "' for " +
                                    m.path.string() + " is not this rank's slab of the grid");
    const SlabLayout l = slabLayout(m.grid, field, componentMajor);
    std::vector<T> packed;
    if (l.packed) packed = packInterior(field);
    const h5::ElementType type = h5::elementType<T>();
    h5::Handle dataset = h5::createDataset(m.file.get(), m.ctx, name, type, l.fileDims);
    h5::Handle fileSpace = h5::selectBlock(l.fileDims, l.fileStart, l.count);
    h5::Handle memSpace = h5::selectBlock(l.memDims, l.memStart, l.memCount);
    h5::writeCollective(dataset.get(), m.ctx, name, type.memory, memSpace.get(), fileSpace.get(),
                        l.packed ? static_cast<const void*>(packed.data())
                                 : static_cast<const void*>(field.data()));
    if (dataset.close() < 0) m.ctx.fail("dataset '" + name + "': cannot write");
}

void ParallelFieldFileWriter::write(const std::string& name, const Field<double>& field) {
    writeField(name, field, false);
}
void ParallelFieldFileWriter::write(const std::string& name, const Field<float>& field) {
    writeField(name, field, false);
}
void ParallelFieldFileWriter::write(const std::string& name, const Field<std::uint8_t>& field) {
    writeField(name, field, false);
}
void ParallelFieldFileWriter::writeComponentMajor(const std::string& name,
                                                  const Field<double>& field) {
    writeField(name, field, true);
}
void ParallelFieldFileWriter::writeComponentMajor(const std::string& name,
                                                  const Field<float>& field) {
    writeField(name, field, true);
}

void ParallelFieldFileWriter::writeAttribute(const std::string& name, double value) {
    if (impl_->serial) return impl_->serial->writeAttribute(name, value);
    h5::writeAttribute(impl_->file.get(), impl_->ctx, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {},
                       &value);
}
void ParallelFieldFileWriter::writeAttribute(const std::string& name, std::int64_t value) {
    if (impl_->serial) return impl_->serial->writeAttribute(name, value);
    h5::writeAttribute(impl_->file.get(), impl_->ctx, name, H5T_STD_I64LE, H5T_NATIVE_INT64, {},
                       &value);
}
void ParallelFieldFileWriter::writeAttribute(const std::string& name, const std::string& value) {
    if (impl_->serial) return impl_->serial->writeAttribute(name, value);
    h5::writeStringAttribute(impl_->file.get(), impl_->ctx, name, value);
}
void ParallelFieldFileWriter::writeAttribute(const std::string& name,
                                             const std::vector<double>& values) {
    if (impl_->serial) return impl_->serial->writeAttribute(name, values);
    h5::writeAttribute(impl_->file.get(), impl_->ctx, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                       {values.size()}, values.data());
}
void ParallelFieldFileWriter::writeAttribute(const std::string& name,
                                             const std::vector<std::uint64_t>& values) {
    if (impl_->serial) return impl_->serial->writeAttribute(name, values);
    h5::writeAttribute(impl_->file.get(), impl_->ctx, name, H5T_STD_U64LE, H5T_NATIVE_UINT64,
                       {values.size()}, values.data());
}

void ParallelFieldFileWriter::close() {
    if (impl_->serial) return impl_->serial->close();
    if (impl_->file.close() < 0) impl_->ctx.fail("cannot close HDF5 file");
}

} // namespace fieldkit::io
