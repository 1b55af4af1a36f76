// The attributes of fields.h5 and particles.h5: the grid and run header, and extra ones.
#include "io/Hdf5.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "io/WriteFault.hpp"

namespace fieldkit::io::h5 {

namespace {

Handle openAttribute(hid_t obj, const Context& ctx, const std::string& name,
                     const std::string& expected) {
    if (!hasAttribute(obj, ctx, name))
        ctx.fail("attribute '" + name + "' missing (expected " + expected + ")");
    return checked(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, ctx,
                   "attribute '" + name + "': cannot open");
}

template <class T>
std::vector<T> readNumbers(hid_t obj, const Context& ctx, const std::string& name,
                           std::size_t count, H5T_class_t typeClass, hid_t memType,
                           const char* expectedName) {
    std::string expected = expectedName;
    expected.append("[").append(count ? std::to_string(count) : "").append("]");
    Handle attr = openAttribute(obj, ctx, name, expected);
    Handle type = checked(H5Aget_type(attr.get()), H5Tclose, ctx, "attribute '" + name + "'");
    Handle space = checked(H5Aget_space(attr.get()), H5Sclose, ctx, "attribute '" + name + "'");
    const hssize_t n = H5Sget_simple_extent_npoints(space.get());
    if (H5Tget_class(type.get()) != typeClass || n < 0 || (count && std::size_t(n) != count))
        ctx.fail("attribute '" + name + "' is " + typeName(type.get()) + "[" + std::to_string(n) +
                 "], expected " + expected);
    std::vector<T> values(static_cast<std::size_t>(n));
    if (n > 0)
        checked(H5Aread(attr.get(), memType, values.data()), ctx,
                "attribute '" + name + "': cannot read");
    return values;
}

bool closeTo(double a, double b, double scale) {
    return std::abs(a - b) <= 1e-12 * std::max({std::abs(a), std::abs(b), scale});
}

std::string threeValues(const double* v) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g", v[0], v[1], v[2]);
    return buf;
}

} // namespace

void writeMeta(hid_t file, const Context& ctx, const Grid& grid, const FileMeta& meta) {
    const std::int32_t cells[3] = {grid.cells(0), grid.cells(1), grid.cells(2)};
    const double origin[3] = {grid.origin()[0], grid.origin()[1], grid.origin()[2]};
    const double spacing[3] = {grid.spacing(0), grid.spacing(1), grid.spacing(2)};
    writeAttribute(file, ctx, "time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {}, &meta.time);
    writeAttribute(file, ctx, "step", H5T_STD_I64LE, H5T_NATIVE_INT64, {}, &meta.step);
    writeAttribute(file, ctx, "cells", H5T_STD_I32LE, H5T_NATIVE_INT32, {3}, cells);
    writeAttribute(file, ctx, "origin", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {3}, origin);
    writeAttribute(file, ctx, "spacing", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, {3}, spacing);
    writeStringAttribute(file, ctx, "solver", meta.solver);
}

FileMeta readMeta(hid_t file, const Context& ctx, const Grid& expected) {
    FileMeta meta;
    meta.time = readDoubles(file, ctx, "time", 1)[0];
    meta.step = readInt64s(file, ctx, "step", 1)[0];
    // Informational only: a variable-length string is not read, since libhdf5 1.10 can crash
    // on a damaged one (its global heap is not checksummed); fieldkit writes fixed-length ones.
    meta.solver = readString(file, ctx, "solver", false);

    const auto cells = readInt64s(file, ctx, "cells", 3);
    const auto origin = readDoubles(file, ctx, "origin", 3);
    const auto spacing = readDoubles(file, ctx, "spacing", 3);
    const Index3& n = expected.cells();
    if (cells[0] != n[0] || cells[1] != n[1] || cells[2] != n[2])
        ctx.fail("grid mismatch: attribute 'cells' is " + std::to_string(cells[0]) + " " +
                 std::to_string(cells[1]) + " " + std::to_string(cells[2]) + ", expected " +
                 std::to_string(n[0]) + " " + std::to_string(n[1]) + " " + std::to_string(n[2]));
    const double o[3] = {expected.origin()[0], expected.origin()[1], expected.origin()[2]};
    const double d[3] = {expected.spacing(0), expected.spacing(1), expected.spacing(2)};
    for (int a = 0; a < 3; ++a) {
        // Origins are compared relative to the box length too: 0 and 1e-17 are the same origin.
        if (!closeTo(origin[a], o[a], expected.length()[a]))
            ctx.fail("grid mismatch: attribute 'origin' is " + threeValues(origin.data()) +
                     ", expected " + threeValues(o));
        if (!closeTo(spacing[a], d[a], 0.0))
            ctx.fail("grid mismatch: attribute 'spacing' is " + threeValues(spacing.data()) +
                     ", expected " + threeValues(d));
    }
    return meta;
}

void writeAttribute(hid_t obj, const Context& ctx, const std::string& name, hid_t fileType,
                    hid_t memType, const Dims& dims, const void* data) {
    if (H5Aexists(obj, name.c_str()) > 0)
        throw std::invalid_argument(ctx.file + ": attribute '" + name + "' written twice");
    Handle space =
        dims.empty()   ? checked(H5Screate(H5S_SCALAR), H5Sclose, ctx, "cannot create dataspace")
        : dims[0] == 0 ? checked(H5Screate(H5S_NULL), H5Sclose, ctx, "cannot create dataspace")
                       : checked(H5Screate_simple(int(dims.size()), dims.data(), nullptr), H5Sclose,
                                 ctx, "cannot create dataspace");
    Handle attr =
        checked(H5Acreate2(obj, name.c_str(), fileType, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                H5Aclose, ctx, "attribute '" + name + "': cannot create");
    if (!dims.empty() && dims[0] == 0) return;
    checked(H5Awrite(attr.get(), memType, data), ctx, "attribute '" + name + "': cannot write");
}

void writeStringAttribute(hid_t obj, const Context& ctx, const std::string& name,
                          const std::string& value) {
    // Fixed length, so the text sits in the checksummed object header (a variable-length
    // string would live in the global heap, which has no checksum).
    Handle type = checked(H5Tcopy(H5T_C_S1), H5Tclose, ctx, "cannot create string type");
    checked(H5Tset_size(type.get(), value.size() + 1), ctx, "cannot size string type");
    checked(H5Tset_strpad(type.get(), H5T_STR_NULLTERM), ctx, "cannot set string padding");
    checked(H5Tset_cset(type.get(), H5T_CSET_UTF8), ctx, "cannot set string character set");
    writeAttribute(obj, ctx, name, type.get(), type.get(), {}, value.c_str());
}

bool hasAttribute(hid_t obj, const Context& ctx, const std::string& name) {
    const htri_t exists = H5Aexists(obj, name.c_str());
    if (exists < 0) ctx.fail("attribute '" + name + "': cannot look up");
    return exists > 0;
}

std::vector<double> readDoubles(hid_t obj, const Context& ctx, const std::string& name,
                                std::size_t count) {
    return readNumbers<double>(obj, ctx, name, count, H5T_FLOAT, H5T_NATIVE_DOUBLE, "float64");
}

std::vector<std::int64_t> readInt64s(hid_t obj, const Context& ctx, const std::string& name,
                                     std::size_t count) {
    return readNumbers<std::int64_t>(obj, ctx, name, count, H5T_INTEGER, H5T_NATIVE_INT64, "int64");
}

std::vector<std::uint64_t> readUInt64s(hid_t obj, const Context& ctx, const std::string& name,
                                       std::size_t count) {
    return readNumbers<std::uint64_t>(obj, ctx, name, count, H5T_INTEGER, H5T_NATIVE_UINT64,
                                      "uint64");
}

std::string readString(hid_t obj, const Context& ctx, const std::string& name,
                       bool readVariableLength) {
    Handle attr = openAttribute(obj, ctx, name, "string");
    Handle type = checked(H5Aget_type(attr.get()), H5Tclose, ctx, "attribute '" + name + "'");
    Handle space = checked(H5Aget_space(attr.get()), H5Sclose, ctx, "attribute '" + name + "'");
    if (H5Tget_class(type.get()) != H5T_STRING || H5Sget_simple_extent_npoints(space.get()) != 1)
        ctx.fail("attribute '" + name + "' is " + typeName(type.get()) + ", expected a string");
    const htri_t variable = H5Tis_variable_str(type.get());
    if (variable < 0) ctx.fail("attribute '" + name + "': cannot read string type");
    if (variable > 0 && !readVariableLength) return {};
    if (variable > 0) { // as h5py writes by default
        char* text = nullptr;
        checked(H5Aread(attr.get(), type.get(), &text), ctx,
                "attribute '" + name + "': cannot read");
        std::string value = text ? text : "";
        H5free_memory(text);
        return value;
    }
    std::string buffer(H5Tget_size(type.get()), '\0');
    checked(H5Aread(attr.get(), type.get(), buffer.data()), ctx,
            "attribute '" + name + "': cannot read");
    return buffer.substr(0, buffer.find('\0'));
}

} // namespace fieldkit::io::h5
