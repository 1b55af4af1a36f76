#include "output/XdmfIndex.hpp"

#include <sstream>

#include "io/AtomicFile.hpp"
#include "io/FieldFile.hpp"
#include "io/TimeDirectories.hpp"
#include "output/GridDataset.hpp"
#include "output/Xml.hpp"

namespace fieldkit {

namespace {

std::string caseName(const std::filesystem::path& caseDir) {
    auto abs = std::filesystem::absolute(caseDir).lexically_normal();
    if (abs.filename().empty()) abs = abs.parent_path();
    return abs.filename().string();
}

std::string numbers(double a, double b, double c) {
    std::ostringstream s;
    s.precision(17);
    s << a << " " << b << " " << c;
    return s.str();
}

// XDMF's AttributeType for n components per cell; nullptr when it has none.
const char* attributeType(std::uint64_t n) {
    switch (n) {
    case 1: return "Scalar";
    case 3: return "Vector";
    case 6: return "Tensor6";
    case 9: return "Tensor";
    default: return nullptr;
    }
}

// XDMF's NumberType for a stored element; nullptr for types XDMF cannot name.
const char* numberType(const io::DatasetInfo& info) {
    using C = io::DatasetInfo::Class;
    if (info.typeClass == C::floating) return "Float";
    if (info.typeClass == C::integer) return info.elementSize == 1 ? "UChar" : "Int";
    return nullptr;
}

// One cell-centred attribute per point-major grid dataset, (nz, ny, nx[, n]) as XDMF's
// slowest-first dimensions; component-major ones (the LBM populations) have no XDMF attribute
// type and are left out.
void writeAttributes(std::ostringstream& out, const io::FieldFileReader& file,
                     const std::string& relative, const Grid& grid) {
    for (const auto& name : file.datasets()) {
        const auto info = file.info(name);
        const auto shape = gridDatasetShape(info, grid);
        if (!shape || shape->layout != DatasetLayout::pointMajor) continue;
        const char* type = attributeType(std::uint64_t(shape->components));
        const char* number = numberType(info);
        if (!type || !number) continue;
        const auto& d = info.dims;
        out << "        <Attribute Name=\"" << xmlEscape(name) << "\" AttributeType=\"" << type
            << "\" Center=\"Cell\">\n"
            << "          <DataItem Dimensions=\"" << d[0] << " " << d[1] << " " << d[2];
        if (d.size() == 4) out << " " << d[3];
        out << "\" NumberType=\"" << number << "\" Precision=\"" << info.elementSize
            << "\" Format=\"HDF\">" << xmlEscape(relative) << ":/" << xmlEscape(name)
            << "</DataItem>\n"
            << "        </Attribute>\n";
    }
}

} // namespace

std::filesystem::path xdmfIndexPath(const std::filesystem::path& caseDir) {
    return caseDir / (caseName(caseDir) + ".xmf");
}

void writeXdmfIndex(const std::filesystem::path& caseDir, const Grid& grid) {
    const auto& n = grid.cells();
    const Vec3& o = grid.origin();
    const Vec3& h = grid.spacing();
    std::ostringstream out;
    out << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf "
           "Version=\"3.0\">\n  <Domain>\n"
        << "    <Grid Name=\"" << xmlEscape(caseName(caseDir))
        << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& t : io::listTimes(caseDir)) {
        const auto fields = t.path / "fields.h5";
        if (!std::filesystem::exists(fields)) continue;
        const io::FieldFileReader file(fields, grid);
        std::ostringstream time;
        time.precision(17);
        time << t.value;
        out << "      <Grid Name=\"" << xmlEscape(t.name) << "\" GridType=\"Uniform\">\n"
            << "        <Time Value=\"" << time.str() << "\"/>\n"
            << "        <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << n[2] + 1 << " "
            << n[1] + 1 << " " << n[0] + 1 << "\"/>\n"
            << "        <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
            << "          <DataItem Name=\"Origin\" Dimensions=\"3\" NumberType=\"Float\" "
               "Precision=\"8\" Format=\"XML\">"
            << numbers(o[2], o[1], o[0]) << "</DataItem>\n"
            << "          <DataItem Name=\"Spacing\" Dimensions=\"3\" NumberType=\"Float\" "
               "Precision=\"8\" Format=\"XML\">"
            << numbers(h[2], h[1], h[0]) << "</DataItem>\n"
            << "        </Geometry>\n";
        writeAttributes(out, file, t.name + "/fields.h5", grid);
        out << "      </Grid>\n";
    }
    out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
    io::atomicWriteFile(xdmfIndexPath(caseDir), out.str());
}

} // namespace fieldkit
