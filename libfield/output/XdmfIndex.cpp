#include "output/XdmfIndex.hpp"

#include <sstream>

#include "io/AtomicFile.hpp"
#include "io/FieldFile.hpp"
#include "io/TimeDirectories.hpp"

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

// One cell-centred attribute per dataset shaped (nz, ny, nx[, n]); others (populations) skipped.
void writeAttributes(std::ostringstream& out, const io::FieldFileReader& file,
                     const std::string& relative, const Grid& grid) {
    const auto& n = grid.cells();
    for (const auto& name : file.datasets()) {
        const auto info = file.info(name);
        const auto& d = info.dims;
        if (d.size() < 3 || d[0] != std::uint64_t(n[2]) || d[1] != std::uint64_t(n[1]) ||
            d[2] != std::uint64_t(n[0]))
            continue;
        const std::uint64_t comps = d.size() == 4 ? d[3] : 1;
        const char* type = comps == 1   ? "Scalar"
                           : comps == 3 ? "Vector"
                           : comps == 6 ? "Tensor6"
                                        : nullptr;
        if (!type || d.size() > 4) continue;
        const char* number = info.typeClass == io::DatasetInfo::Class::floating ? "Float" : "UChar";
        out << "        <Attribute Name=\"" << name << "\" AttributeType=\"" << type
            << "\" Center=\"Cell\">\n"
            << "          <DataItem Dimensions=\"" << d[0] << " " << d[1] << " " << d[2];
        if (d.size() == 4) out << " " << d[3];
        out << "\" NumberType=\"" << number << "\" Precision=\"" << info.elementSize
            << "\" Format=\"HDF\">" << relative << ":/" << name << "</DataItem>\n"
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
        << "    <Grid Name=\"" << caseName(caseDir)
        << "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const auto& t : io::listTimes(caseDir)) {
        const auto fields = t.path / "fields.h5";
        if (!std::filesystem::exists(fields)) continue;
        const io::FieldFileReader file(fields, grid);
        std::ostringstream time;
        time.precision(17);
        time << t.value;
        out << "      <Grid Name=\"" << t.name << "\" GridType=\"Uniform\">\n"
            << "        <Time Value=\"" << time.str() << "\"/>\n"
            << "        <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << n[2] + 1 << " "
            << n[1] + 1 << " " << n[0] + 1 << "\"/>\n"
            << "        <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
            << "          <DataItem Name=\"Origin\" Dimensions=\"3\" NumberType=\"Float\" "
               "Precision=\"8\" "
               "Format=\"XML\">"
            << numbers(o[2], o[1], o[0]) << "</DataItem>\n"
            << "          <DataItem Name=\"Spacing\" Dimensions=\"3\" NumberType=\"Float\" "
               "Precision=\"8\" "
               "Format=\"XML\">"
            << numbers(h[2], h[1], h[0]) << "</DataItem>\n"
            << "        </Geometry>\n";
        writeAttributes(out, file, t.name + "/fields.h5", grid);
        out << "      </Grid>\n";
    }
    out << "    </Grid>\n  </Domain>\n</Xdmf>\n";
    io::atomicWriteFile(xdmfIndexPath(caseDir), out.str());
}

} // namespace fieldkit
