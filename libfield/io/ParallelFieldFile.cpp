#include "io/ParallelFieldFile.hpp"

#include <stdexcept>
#include <type_traits>

#include "io/FieldFile.hpp"
#include "io/FieldLayout.hpp"
#include "io/ParallelHdf5.hpp"
#include "io/WriteFault.hpp"

namespace fieldkit::io {

namespace fs = std::filesystem;

struct ParallelFieldFileWriter::Impl {
    fs::path path;
    std::unique_ptr<FieldFileWriter> serial; // the serial stand-in's writer
    h5::Context ctx;
    Grid grid;
    h5::Handle file;
    parallel::Communicator comm = parallel::Communicator::serial();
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
    impl_->comm = comm;
    impl_->file = h5::createParallelFile(path, comm);
    beforeCollectiveWrite(path, comm); // the header attributes count as one write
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
    const detail::Layout l = detail::layoutOf(m.grid, field, componentMajor);
    std::vector<T> packed;
    if (l.packed) packed = detail::pack(field);
    const h5::ElementType type = h5::elementType<T>();
    beforeCollectiveWrite(m.path, m.comm);
    h5::Handle dataset = h5::createDataset(m.file.get(), m.ctx, name, type, l.fileDims);
    h5::Handle fileSpace = h5::selectBlock(l.fileDims, l.fileStart, l.fileCount);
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
    beforeCollectiveWrite(impl_->path, impl_->comm);
    h5::writeAttribute(impl_->file.get(), impl_->ctx, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {},
                       &value);
}
void ParallelFieldFileWriter::writeAttribute(const std::string& name, std::int64_t value) {
    if (impl_->serial) return impl_->serial->writeAttribute(name, value);
    beforeCollectiveWrite(impl_->path, impl_->comm);
    h5::writeAttribute(impl_->file.get(), impl_->ctx, name, H5T_STD_I64LE, H5T_NATIVE_INT64, {},
                       &value);
}
void ParallelFieldFileWriter::writeAttribute(const std::string& name, const std::string& value) {
    if (impl_->serial) return impl_->serial->writeAttribute(name, value);
    beforeCollectiveWrite(impl_->path, impl_->comm);
    h5::writeStringAttribute(impl_->file.get(), impl_->ctx, name, value);
}
void ParallelFieldFileWriter::writeAttribute(const std::string& name,
                                             const std::vector<double>& values) {
    if (impl_->serial) return impl_->serial->writeAttribute(name, values);
    beforeCollectiveWrite(impl_->path, impl_->comm);
    h5::writeAttribute(impl_->file.get(), impl_->ctx, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                       {values.size()}, values.data());
}
void ParallelFieldFileWriter::writeAttribute(const std::string& name,
                                             const std::vector<std::uint64_t>& values) {
    if (impl_->serial) return impl_->serial->writeAttribute(name, values);
    beforeCollectiveWrite(impl_->path, impl_->comm);
    h5::writeAttribute(impl_->file.get(), impl_->ctx, name, H5T_STD_U64LE, H5T_NATIVE_UINT64,
                       {values.size()}, values.data());
}

void ParallelFieldFileWriter::close() {
    if (impl_->serial) return impl_->serial->close();
    if (impl_->file.close() < 0) impl_->ctx.fail("cannot close HDF5 file");
}

} // namespace fieldkit::io
