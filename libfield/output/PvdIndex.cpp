#include "output/PvdIndex.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "output/Xml.hpp"

namespace fieldkit {

namespace fs = std::filesystem;

namespace {

// The time of `<prefix><time><suffix>`, if the file name has that form.
std::optional<double> timeOf(const std::string& name, const std::string& prefix,
                             const std::string& suffix) {
    if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
        return std::nullopt;
    const std::string middle =
        name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
    double t = 0;
    const char* end = middle.data() + middle.size();
    const auto [ptr, ec] = std::from_chars(middle.data(), end, t);
    if (ec != std::errc() || ptr != end || !std::isfinite(t)) return std::nullopt;
    return t;
}

} // namespace

std::vector<PvdEntry> listVtkFiles(const fs::path& vtkDir, const std::string& caseName) {
    std::vector<PvdEntry> entries;
    std::error_code ec;
    for (fs::directory_iterator it(vtkDir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (name.empty() || name[0] == '.') continue; // hidden temporaries
        if (auto t = timeOf(name, caseName + "_particles_", ".vtp"))
            entries.push_back({*t, 1, name});
        else if (auto g = timeOf(name, caseName + "_", ".vti"))
            entries.push_back({*g, 0, name});
    }
    if (ec) throw InputError(vtkDir.string() + ": cannot list directory (" + ec.message() + ")");
    std::sort(entries.begin(), entries.end(), [](const PvdEntry& a, const PvdEntry& b) {
        return a.time < b.time || (a.time == b.time && a.part < b.part);
    });
    return entries;
}

std::string pvdText(const std::vector<PvdEntry>& entries) {
    std::ostringstream out;
    out.precision(17);
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const PvdEntry& e : entries)
        out << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"" << e.part
            << "\" file=\"" << xmlEscape(e.file) << "\"/>\n";
    out << "  </Collection>\n</VTKFile>\n";
    return out.str();
}

fs::path writePvdIndex(const fs::path& vtkDir, const std::string& caseName) {
    const fs::path path = vtkDir / (caseName + ".pvd");
    io::atomicWriteFile(path, pvdText(listVtkFiles(vtkDir, caseName)));
    return path;
}

} // namespace fieldkit
