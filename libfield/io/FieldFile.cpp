#include "io/FieldFile.hpp"

#include <stdexcept>

#include "io/FieldLayout.hpp"
#include "io/Hdf5.hpp"
#include "io/ParallelHdf5.hpp"
#include "io/WriteFault.hpp"

namespace fieldkit::io {

namespace fs = std::filesystem;
using detail::Layout;
using detail::layoutOf;
using detail::pack;

namespace {

template <class T>
void unpack(const std::vector<T>& packed, Field<T>& f) {
    const Box in = f.interior();
    const int nc = f.components();
    const auto v = f.view();
    std::size_t n = 0;
    for (int k = in.lo[2]; k <= in.hi[2]; ++k)
        for (int j = in.lo[1]; j <= in.hi[1]; ++j)
            for (int i = in.lo[0]; i <= in.hi[0]; ++i)
                for (int c = 0; c < nc; ++c) v(i, j, k, c) = packed[n++];
}

} // namespace

// ---------------------------------------------------------------------------------------------

struct FieldFileWriter::Impl {
    fs::path path;
    h5::Context ctx;
    Grid grid;
    h5::Handle file;
    parallel::Communicator comm = parallel::Communicator::serial();
    bool appending = false; // opened by append(): same-named datasets are replaced
};

FieldFileWriter::FieldFileWriter() : impl_(std::make_unique<Impl>()) {}

FieldFileWriter FieldFileWriter::append(const fs::path& path, const Grid& grid,
                                        const parallel::Communicator& comm) {
    {
        const FieldFileReader check(path, grid); // the grid it was written on
    }
    FieldFileWriter w;
    w.impl_->path = path;
    w.impl_->ctx = {path.string(), false};
    w.impl_->grid = grid;
    w.impl_->comm = comm;
    w.impl_->appending = true;
    w.impl_->file = comm.isParallel() ? h5::openParallelFileForWriting(path, comm)
                                      : h5::openFileForWriting(path);
    return w;
}

FieldFileWriter::FieldFileWriter(const fs::path& path, const Grid& grid, const FileMeta& meta,
                                 const parallel::Communicator& comm)
    : impl_(std::make_unique<Impl>()) {
    if (!comm.isParallel() && !(grid.local() == grid.global()))
        throw std::logic_error("FieldFileWriter: " + path.string() +
                               ": a slab of the grid needs the communicator of its ranks");
    impl_->path = path;
    impl_->ctx = {path.string(), false};
    impl_->grid = grid;
    impl_->comm = comm;
    impl_->file = comm.isParallel() ? h5::createParallelFile(path, comm) : h5::createFile(path);
    beforeCollectiveWrite(path, comm); // the header attributes count as one write
    h5::writeMeta(impl_->file.get(), impl_->ctx, grid, meta);
}

FieldFileWriter::~FieldFileWriter() = default;
FieldFileWriter::FieldFileWriter(FieldFileWriter&&) noexcept = default;
FieldFileWriter& FieldFileWriter::operator=(FieldFileWriter&&) noexcept = default;

const fs::path& FieldFileWriter::path() const { return impl_->path; }

template <class T>
void FieldFileWriter::writeField(const std::string& name, const Field<T>& field,
                                 bool componentMajor) {
    const Impl& m = *impl_;
    if (m.file.get() < 0)
        throw std::logic_error("FieldFileWriter: " + m.path.string() + " is closed");
    if (field.grid().cells() != m.grid.cells() || !(field.interior() == m.grid.local()))
        throw std::invalid_argument("FieldFileWriter: field '" + name + "' for " + m.path.string() +
                                    " is not on the file's grid (this rank's slab of it)");
    const Layout l = layoutOf(m.grid, field, componentMajor);
    std::vector<T> packed;
    if (l.packed) packed = pack(field);
    const h5::ElementType type = h5::elementType<T>();
    const void* data =
        l.packed ? static_cast<const void*>(packed.data()) : static_cast<const void*>(field.data());
    if (m.comm.isParallel()) beforeCollectiveWrite(m.path, m.comm);
    if (m.appending && H5Lexists(m.file.get(), name.c_str(), H5P_DEFAULT) > 0 &&
        H5Ldelete(m.file.get(), name.c_str(), H5P_DEFAULT) < 0)
        m.ctx.fail("dataset '" + name + "': cannot replace");
    h5::Handle dataset = h5::createDataset(m.file.get(), m.ctx, name, type, l.fileDims);
    h5::Handle fileSpace = h5::selectBlock(l.fileDims, l.fileStart, l.fileCount);
    h5::Handle memSpace = h5::selectBlock(l.memDims, l.memStart, l.memCount);
    if (m.comm.isParallel())
        h5::writeCollective(dataset.get(), m.ctx, name, type.memory, memSpace.get(),
                            fileSpace.get(), data);
    else // counts the write itself (h5::write)
        h5::write(dataset.get(), m.ctx, name, type.memory, memSpace.get(), fileSpace.get(), data);
    if (dataset.close() < 0) m.ctx.fail("dataset '" + name + "': cannot write"); // flushes chunks
}

void FieldFileWriter::write(const std::string& name, const Field<double>& field) {
    writeField(name, field, false);
}
void FieldFileWriter::write(const std::string& name, const Field<float>& field) {
    writeField(name, field, false);
}
void FieldFileWriter::write(const std::string& name, const Field<std::uint8_t>& field) {
    writeField(name, field, false);
}
void FieldFileWriter::writeComponentMajor(const std::string& name, const Field<double>& field) {
    writeField(name, field, true);
}
void FieldFileWriter::writeComponentMajor(const std::string& name, const Field<float>& field) {
    writeField(name, field, true);
}

void FieldFileWriter::writeAttribute(const std::string& name, double value) {
    beforeCollectiveWrite(impl_->path, impl_->comm);
    h5::writeAttribute(impl_->file.get(), impl_->ctx, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {},
                       &value);
}
void FieldFileWriter::writeAttribute(const std::string& name, std::int64_t value) {
    beforeCollectiveWrite(impl_->path, impl_->comm);
    h5::writeAttribute(impl_->file.get(), impl_->ctx, name, H5T_STD_I64LE, H5T_NATIVE_INT64, {},
                       &value);
}
void FieldFileWriter::writeAttribute(const std::string& name, const std::string& value) {
    beforeCollectiveWrite(impl_->path, impl_->comm);
    h5::writeStringAttribute(impl_->file.get(), impl_->ctx, name, value);
}
void FieldFileWriter::writeAttribute(const std::string& name, const std::vector<double>& values) {
    beforeCollectiveWrite(impl_->path, impl_->comm);
    h5::writeAttribute(impl_->file.get(), impl_->ctx, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                       {values.size()}, values.data());
}
void FieldFileWriter::writeAttribute(const std::string& name,
                                     const std::vector<std::uint64_t>& values) {
    beforeCollectiveWrite(impl_->path, impl_->comm);
    h5::writeAttribute(impl_->file.get(), impl_->ctx, name, H5T_STD_U64LE, H5T_NATIVE_UINT64,
                       {values.size()}, values.data());
}

void FieldFileWriter::close() {
    if (impl_->file.close() < 0) impl_->ctx.fail("cannot close HDF5 file");
}

// ---------------------------------------------------------------------------------------------

struct FieldFileReader::Impl {
    fs::path path;
    h5::Context ctx;
    Grid expected;
    h5::Handle file;
    FileMeta meta;
};

FieldFileReader::FieldFileReader(const fs::path& path, const Grid& expected)
    : impl_(std::make_unique<Impl>()) {
    impl_->path = path;
    impl_->ctx = {path.string(), true};
    impl_->expected = expected;
    impl_->file = h5::openFile(path);
    impl_->meta = h5::readMeta(impl_->file.get(), impl_->ctx, expected);
}

FieldFileReader::~FieldFileReader() = default;
FieldFileReader::FieldFileReader(FieldFileReader&&) noexcept = default;
FieldFileReader& FieldFileReader::operator=(FieldFileReader&&) noexcept = default;

const FileMeta& FieldFileReader::meta() const { return impl_->meta; }
const fs::path& FieldFileReader::path() const { return impl_->path; }

bool FieldFileReader::has(const std::string& name) const {
    return h5::hasDataset(impl_->file.get(), impl_->ctx, name);
}

std::vector<std::string> FieldFileReader::datasets() const {
    return h5::datasetNames(impl_->file.get(), impl_->ctx);
}

DatasetInfo FieldFileReader::info(const std::string& name) const {
    const h5::Context& ctx = impl_->ctx;
    if (!has(name)) ctx.fail("no dataset '" + name + "'");
    h5::Handle dataset(H5Dopen2(impl_->file.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    if (dataset.get() < 0) ctx.fail("dataset '" + name + "': cannot open");
    h5::Handle type(H5Dget_type(dataset.get()), H5Tclose);
    if (type.get() < 0) ctx.fail("dataset '" + name + "': cannot read type");
    DatasetInfo info;
    for (hsize_t d : h5::datasetDims(dataset.get())) info.dims.push_back(d);
    const H5T_class_t c = H5Tget_class(type.get());
    info.typeClass = c == H5T_FLOAT     ? DatasetInfo::Class::floating
                     : c == H5T_INTEGER ? DatasetInfo::Class::integer
                                        : DatasetInfo::Class::other;
    info.elementSize = H5Tget_size(type.get());
    return info;
}

template <class T>
void FieldFileReader::readField(const std::string& name, Field<T>& out, bool componentMajor) const {
    const Impl& m = *impl_;
    if (out.grid().cells() != m.expected.cells() || !m.expected.global().contains(out.interior()))
        throw std::invalid_argument("FieldFileReader: field for '" + name + "' of " +
                                    m.path.string() + " is not on the expected grid");
    const Layout l = layoutOf(m.expected, out, componentMajor);
    const h5::ElementType type = h5::elementType<T>();
    h5::Handle dataset = h5::openDataset(m.file.get(), m.ctx, name, type, l.fileDims);
    h5::Handle fileSpace = h5::selectBlock(l.fileDims, l.fileStart, l.fileCount);
    h5::Handle memSpace = h5::selectBlock(l.memDims, l.memStart, l.memCount);
    if (!l.packed) {
        h5::read(dataset.get(), m.ctx, name, type.memory, memSpace.get(), fileSpace.get(),
                 out.data());
        return;
    }
    std::vector<T> packed(std::size_t(out.interior().count() * out.components()));
    h5::read(dataset.get(), m.ctx, name, type.memory, memSpace.get(), fileSpace.get(),
             packed.data());
    unpack(packed, out);
}

void FieldFileReader::read(const std::string& name, Field<double>& out) const {
    readField(name, out, false);
}
void FieldFileReader::read(const std::string& name, Field<float>& out) const {
    readField(name, out, false);
}
void FieldFileReader::read(const std::string& name, Field<std::uint8_t>& out) const {
    readField(name, out, false);
}
void FieldFileReader::readComponentMajor(const std::string& name, Field<double>& out) const {
    readField(name, out, true);
}
void FieldFileReader::readComponentMajor(const std::string& name, Field<float>& out) const {
    readField(name, out, true);
}

bool FieldFileReader::hasAttribute(const std::string& name) const {
    return h5::hasAttribute(impl_->file.get(), impl_->ctx, name);
}
void FieldFileReader::readAttribute(const std::string& name, double& out) const {
    out = h5::readDoubles(impl_->file.get(), impl_->ctx, name, 1)[0];
}
void FieldFileReader::readAttribute(const std::string& name, std::int64_t& out) const {
    out = h5::readInt64s(impl_->file.get(), impl_->ctx, name, 1)[0];
}
void FieldFileReader::readAttribute(const std::string& name, std::string& out) const {
    out = h5::readString(impl_->file.get(), impl_->ctx, name);
}
void FieldFileReader::readAttribute(const std::string& name, std::vector<double>& out) const {
    out = h5::readDoubles(impl_->file.get(), impl_->ctx, name, 0);
}
void FieldFileReader::readAttribute(const std::string& name,
                                    std::vector<std::uint64_t>& out) const {
    out = h5::readUInt64s(impl_->file.get(), impl_->ctx, name, 0);
}

} // namespace fieldkit::io
