#include "io/Hdf5.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>
#include <stdexcept>

#include "core/Error.hpp"
#include "io/WriteFault.hpp"

namespace fieldkit::io::h5 {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t chunkBytes = 512 * 1024; // well inside HDF5's default 1 MiB chunk cache
constexpr unsigned deflateLevel = 4;
constexpr char signature[] = "\x89HDF\r\n\x1a\n";

// Errors become exceptions with file and object names; HDF5's own printing to stderr is off.
void silenceAutomaticErrorPrinting() {
    static std::once_flag once;
    std::call_once(once, [] { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

// A file access list: the v1.10 format (checksummed metadata) on both bounds, so every writer
// produces the same bytes whatever the library version. This is where H5Pset_fapl_mpio goes.
Handle fileAccess(const Context& ctx) {
    Handle fapl = checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, ctx, "cannot create HDF5 fapl");
    checked(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110), ctx,
            "cannot set HDF5 format bounds");
    // Lock where the filesystem can, without failing where it cannot (some NFS, Lustre).
    checked(H5Pset_file_locking(fapl.get(), true, true), ctx, "cannot set HDF5 file locking");
    return fapl;
}

} // namespace

Handle checked(hid_t id, Handle::Closer closer, const Context& ctx, const std::string& what) {
    if (id < 0) ctx.fail(what);
    return Handle(id, closer);
}

void checked(herr_t status, const Context& ctx, const std::string& what) {
    if (status < 0) ctx.fail(what);
}

std::string typeName(hid_t type) {
    const std::string bits = std::to_string(8 * H5Tget_size(type));
    switch (H5Tget_class(type)) {
    case H5T_FLOAT: return "float" + bits;
    case H5T_INTEGER: return (H5Tget_sign(type) == H5T_SGN_NONE ? "uint" : "int") + bits;
    case H5T_STRING: return "string";
    default: return "HDF5 type class " + std::to_string(int(H5Tget_class(type)));
    }
}

void Context::fail(const std::string& what) const {
    std::string message = file + ": " + what;
    if (const std::string detail = takeErrorMessage(); !detail.empty())
        message += " (" + detail + ")";
    if (reading) throw InputError(message);
    throw RunError(message);
}

std::string takeErrorMessage() {
    std::string innermost;
    H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_UPWARD,
        [](unsigned n, const H5E_error2_t* err, void* out) -> herr_t {
            if (n == 0 && err->desc) *static_cast<std::string*>(out) = err->desc;
            return 0;
        },
        &innermost);
    H5Eclear2(H5E_DEFAULT);
    return printable(innermost, 200);
}

std::string toString(const Dims& dims) {
    std::string s = "(";
    for (std::size_t a = 0; a < dims.size(); ++a) {
        if (a) s += ", ";
        s += dims[a] == anyExtent ? "N" : std::to_string(dims[a]);
    }
    return s + (dims.size() == 1 ? ",)" : ")");
}

template <>
ElementType elementType<double>() {
    return {H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, H5T_FLOAT, 8, "float64"};
}
template <>
ElementType elementType<float>() {
    return {H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, H5T_FLOAT, 4, "float32"};
}
template <>
ElementType elementType<std::uint8_t>() {
    return {H5T_STD_U8LE, H5T_NATIVE_UINT8, H5T_INTEGER, 1, "uint8"};
}

Handle createFile(const fs::path& path) {
    silenceAutomaticErrorPrinting();
    const Context ctx{path.string(), false};
    Handle fapl = fileAccess(ctx);
    // The root group would otherwise carry its creation times: same input, same bytes.
    Handle fcpl = checked(H5Pcreate(H5P_FILE_CREATE), H5Pclose, ctx, "cannot create HDF5 fcpl");
    checked(H5Pset_obj_track_times(fcpl.get(), false), ctx, "cannot set HDF5 time tracking");
    return checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose, ctx,
                   "cannot create HDF5 file");
}

Handle openFile(const fs::path& path) {
    silenceAutomaticErrorPrinting();
    const Context ctx{path.string(), true};
    std::error_code ec;
    const auto status = fs::status(path, ec);
    if (!fs::exists(status))
        throw InputError(path.string() + ": cannot open (" +
                         (ec ? ec.message() : std::string(std::strerror(ENOENT))) + ")");
    if (!fs::is_regular_file(status))
        throw InputError(path.string() + ": not a regular file (expected an HDF5 file)");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string() + ": cannot open (" + std::strerror(errno) + ")");
    char head[8] = {};
    in.read(head, sizeof head);
    const std::string found(head, std::size_t(in.gcount()));
    if (found.size() < 8 || std::memcmp(head, signature, 8) != 0)
        throw InputError(path.string() +
                         ": not an HDF5 file (expected the signature \\x89HDF\\r\\n\\x1a\\n at "
                         "offset 0, found '" +
                         printable(found) + "')");
    Handle fapl = fileAccess(ctx);
    return checked(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose, ctx,
                   "cannot be opened as HDF5 (damaged or truncated?)");
}

Handle openFileForWriting(const fs::path& path) {
    openFile(path); // the checks and messages of a read
    const Context ctx{path.string(), false};
    Handle fapl = fileAccess(ctx);
    return checked(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose, ctx,
                   "cannot be opened for writing");
}

void checkName(const std::string& name) {
    if (name.empty() || name == "." || name.find('/') != std::string::npos)
        throw std::invalid_argument("HDF5 dataset name '" + name +
                                    "' must be a plain name (no '/')");
}

Dims chunkShape(const Dims& dims, std::size_t elementSize) {
    Dims chunk = dims;
    for (auto& c : chunk) c = std::max<hsize_t>(c, 1);
    for (std::size_t a = 0; a < chunk.size(); ++a) {
        hsize_t rest = elementSize;
        for (std::size_t b = a + 1; b < chunk.size(); ++b) rest *= chunk[b];
        if (chunk[a] * rest <= chunkBytes) break;
        chunk[a] = std::max<hsize_t>(1, chunkBytes / rest);
        if (rest <= chunkBytes) break;
    }
    return chunk;
}

Handle createDataset(hid_t file, const Context& ctx, const std::string& name,
                     const ElementType& type, const Dims& dims, bool extendible) {
    checkName(name);
    if (H5Lexists(file, name.c_str(), H5P_DEFAULT) > 0)
        throw std::invalid_argument(ctx.file + ": dataset '" + name + "' written twice");
    const std::string what = "dataset '" + name + "': cannot create";
    Dims maxDims = dims;
    if (extendible) maxDims[0] = H5S_UNLIMITED;
    Handle space = checked(H5Screate_simple(int(dims.size()), dims.data(), maxDims.data()),
                           H5Sclose, ctx, what);
    Handle dcpl = checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, ctx, what);
    const Dims chunk = chunkShape(dims, type.size);
    checked(H5Pset_chunk(dcpl.get(), int(chunk.size()), chunk.data()), ctx, what);
    // Fletcher32 last, so a damaged chunk is caught before it is inflated.
    checked(H5Pset_shuffle(dcpl.get()), ctx, what);
    checked(H5Pset_deflate(dcpl.get(), deflateLevel), ctx, what);
    checked(H5Pset_fletcher32(dcpl.get()), ctx, what);
    checked(H5Pset_obj_track_times(dcpl.get(), false), ctx, what); // same input, same bytes
    return checked(H5Dcreate2(file, name.c_str(), type.file, space.get(), H5P_DEFAULT, dcpl.get(),
                              H5P_DEFAULT),
                   H5Dclose, ctx, what);
}

Dims datasetDims(hid_t dataset) {
    Handle space(H5Dget_space(dataset), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    Dims dims(std::size_t(std::max(rank, 0)));
    if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
    return dims;
}

Handle openDataset(hid_t file, const Context& ctx, const std::string& name, const ElementType& type,
                   const Dims& expected) {
    const std::string wanted = std::string(type.name) + " " + toString(expected);
    if (!hasDataset(file, ctx, name))
        ctx.fail("no dataset '" + name + "' (expected " + wanted + ")");
    Handle dataset = checked(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose, ctx,
                             "dataset '" + name + "': cannot open");
    Handle stored = checked(H5Dget_type(dataset.get()), H5Tclose, ctx,
                            "dataset '" + name + "': cannot read type");
    const bool sameType =
        H5Tget_class(stored.get()) == type.typeClass && H5Tget_size(stored.get()) == type.size &&
        (type.typeClass != H5T_INTEGER || H5Tget_sign(stored.get()) == H5Tget_sign(type.memory));
    const Dims dims = datasetDims(dataset.get());
    bool sameShape = dims.size() == expected.size();
    for (std::size_t a = 0; sameShape && a < dims.size(); ++a)
        sameShape = expected[a] == anyExtent || dims[a] == expected[a];
    if (!sameType || !sameShape)
        ctx.fail("dataset '" + name + "' is " + typeName(stored.get()) + " " + toString(dims) +
                 ", expected " + wanted);
    return dataset;
}

bool hasDataset(hid_t file, const Context& ctx, const std::string& name) {
    if (name.empty() || name == "." || name.find('/') != std::string::npos) return false;
    const htri_t exists = H5Lexists(file, name.c_str(), H5P_DEFAULT);
    if (exists < 0) ctx.fail("cannot look up '" + name + "'");
    if (exists == 0) return false;
    Handle object = checked(H5Oopen(file, name.c_str(), H5P_DEFAULT), H5Oclose, ctx,
                            "'" + name + "': cannot open");
    return H5Iget_type(object.get()) == H5I_DATASET;
}

std::vector<std::string> datasetNames(hid_t file, const Context& ctx) {
    std::vector<std::string> links;
    checked(H5Literate(
                file, H5_INDEX_NAME, H5_ITER_INC, nullptr,
                [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
                    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
                    return 0;
                },
                &links),
            ctx, "cannot list datasets");
    std::vector<std::string> names;
    for (auto& link : links)
        if (hasDataset(file, ctx, link)) names.push_back(std::move(link));
    return names;
}

Handle selectBlock(const Dims& dims, const Dims& start, const Dims& count) {
    const Context none{"<memory>", false};
    Handle space = checked(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose, none,
                           "cannot create dataspace");
    if (std::find(count.begin(), count.end(), hsize_t(0)) != count.end())
        checked(H5Sselect_none(space.get()), none, "cannot select");
    else
        checked(H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start.data(), nullptr,
                                    count.data(), nullptr),
                none, "cannot select");
    return space;
}

void write(hid_t dataset, const Context& ctx, const std::string& name, hid_t memType,
           hid_t memSpace, hid_t fileSpace, const void* data) {
    beforeWrite(ctx.file);
    // H5P_DEFAULT is the independent transfer; an MPI-IO build passes a collective one here.
    checked(H5Dwrite(dataset, memType, memSpace, fileSpace, H5P_DEFAULT, data), ctx,
            "dataset '" + name + "': cannot write");
}

void read(hid_t dataset, const Context& ctx, const std::string& name, hid_t memType, hid_t memSpace,
          hid_t fileSpace, void* data) {
    checked(H5Dread(dataset, memType, memSpace, fileSpace, H5P_DEFAULT, data), ctx,
            "dataset '" + name + "': cannot read data (damaged file?)");
}

} // namespace fieldkit::io::h5
