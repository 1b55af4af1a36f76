// plotSlice: a PNG heat map of one plane of a grid field, drawn by gnuplot, for a quick look
// at a result without ParaView.
//
// Usage: plotSlice [-case DIR] -field U [-component x|y|z|magnitude|N] [-plane z=0.5]
//                  [-time RANGES | -latestTime]
//
// -plane AXIS=VALUE: the layer of cells whose centres are nearest the coordinate VALUE (in the
// case's units) on AXIS; default the layer at the box centre across z. -component: of a vector
// field (default magnitude), or the component number N of any field; a scalar field has none.
// -time RANGES (OpenFOAM's: 1, 0.5:2, :1, 3,5) or -latestTime: the times to plot, one picture
// each (default the latest). Writes postProcessing/<field>_<component>_<axis><value>_<time>.png
// and prints its path. The picture keeps the plane's aspect ratio (cells are drawn square when
// they are), its canvas sized to it.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>

#include "applications/Registry.hpp"
#include "case/Case.hpp"
#include "case/TimeSelection.hpp"
#include "io/FieldFile.hpp"
#include "io/TimeName.hpp"
#include "output/Gnuplot.hpp"
#include "output/GridDataset.hpp"
#include "run/Main.hpp"

namespace po = boost::program_options;
using namespace fieldkit;

namespace {

Application plotSliceApplication() {
    Application app =
        caseApplication("plotSlice", "A PNG heat map of one plane of a grid field (gnuplot).");
    app.options.add_options()("field", po::value<std::string>()->value_name("NAME"),
                              "the field to plot, e.g. U (required)")(
        "component", po::value<std::string>()->value_name("x|y|z|magnitude|N"),
        "what of the field (default: magnitude of a vector, the value of a scalar)")(
        "plane", po::value<std::string>()->value_name("AXIS=VALUE"),
        "the plane of cells, e.g. z=0.5 (default: the box centre across z)");
    addTimeSelectionOptions(app); // one picture per selected time; default the latest
    return app;
}

struct Plane {
    int axis = 2;  // normal to the plane
    int layer = 0; // cell index along axis
    double value = 0;
};

Plane parsePlane(const std::optional<std::string>& text, const Grid& g) {
    Plane p;
    if (!text) {
        p.value = g.centre()[2];
    } else {
        const auto eq = text->find('=');
        const std::string axis = text->substr(0, std::min(eq, text->size()));
        if (eq == std::string::npos || axis.size() != 1 || axis[0] < 'x' || axis[0] > 'z')
            throw InputError("-plane '" + printable(*text) +
                             "': expected AXIS=VALUE with AXIS x, y or z, e.g. z=0.5");
        p.axis = axis[0] - 'x';
        const std::string number = text->substr(eq + 1);
        std::size_t used = 0;
        try {
            p.value = std::stod(number, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != number.size())
            throw InputError("-plane '" + printable(*text) + "': '" + printable(number) +
                             "' is not a number");
    }
    const double lo = g.origin()[p.axis];
    const double hi = lo + g.length()[p.axis];
    if (!(p.value >= lo && p.value <= hi))
        throw InputError("-plane: " + std::string(1, char('x' + p.axis)) + " = " +
                         std::to_string(p.value) + " is outside the box [" + std::to_string(lo) +
                         ", " + std::to_string(hi) + "]");
    p.layer =
        std::clamp(int(std::floor((p.value - lo) / g.spacing(p.axis))), 0, g.cells(p.axis) - 1);
    return p;
}

// -1 for the magnitude, else the component index.
int parseComponent(const std::optional<std::string>& text, int components,
                   const std::string& field) {
    if (!text) return components == 1 ? 0 : -1;
    const std::string& c = *text;
    int index = -2;
    if (c == "magnitude")
        index = -1;
    else if (c == "x" || c == "y" || c == "z")
        index = c[0] - 'x';
    else if (!c.empty() && c.find_first_not_of("0123456789") == std::string::npos)
        index = std::stoi(c);
    if (index == -2 || index >= components || (components == 1 && c != "0"))
        throw InputError("-component '" + printable(c) + "': field '" + field + "' has " +
                         std::to_string(components) + " component" +
                         (components == 1 ? " (plot it without -component)"
                                          : "s; expected x, y, z, magnitude or 0 to " +
                                                std::to_string(components - 1)));
    return index;
}

double valueOf(const AnyField& f, int i, int j, int k, int component) {
    if (component >= 0) return valueAt(f, i, j, k, component);
    double sum = 0;
    for (int c = 0; c < componentsOf(f); ++c)
        sum += valueAt(f, i, j, k, c) * valueAt(f, i, j, k, c);
    return std::sqrt(sum);
}

// The picture of one time: postProcessing/<field>[_<component>]_<axis><value>_<time>.png.
void plotTime(const Case& c, const io::TimeEntry& t, const std::string& field,
              const std::optional<std::string>& componentOption,
              const std::optional<std::string>& planeOption) {
    const Grid& g = c.grid();
    const auto path = t.path / "fields.h5";
    if (!std::filesystem::exists(path))
        throw InputError(path.string() + ": not found; time " + t.name + " has no grid fields");
    const io::FieldFileReader file(path, g);
    if (!file.has(field)) {
        std::string names;
        for (const auto& n : file.datasets()) names += (names.empty() ? "" : " ") + n;
        throw InputError(path.string() + ": no field '" + printable(field) +
                         "'; the fields are: " + names);
    }
    const AnyField data = readGridDataset(file, field, g);
    const int component = parseComponent(componentOption, componentsOf(data), field);
    const Plane plane = parsePlane(planeOption, g);

    // The plane's two in-plane axes, in x, y, z order.
    const int a = plane.axis == 0 ? 1 : 0;
    const int b = plane.axis == 2 ? 1 : 2;
    if (g.cells(a) < 2 || g.cells(b) < 2)
        throw InputError("-plane: the plane normal to " + std::string(1, char('x' + plane.axis)) +
                         " has a single cell across; choose another axis");
    std::vector<std::vector<double>> rows;
    std::vector<std::size_t> breaks;
    for (int jb = 0; jb < g.cells(b); ++jb) {
        if (jb > 0) breaks.push_back(rows.size());
        for (int ia = 0; ia < g.cells(a); ++ia) {
            int idx[3];
            idx[plane.axis] = plane.layer;
            idx[a] = ia;
            idx[b] = jb;
            const Vec3 x = g.cellCentre(idx[0], idx[1], idx[2]);
            rows.push_back({x[a], x[b], valueOf(data, idx[0], idx[1], idx[2], component)});
        }
    }

    const std::string what = component == -1 ? "magnitude"
                             : componentsOf(data) == 3 && component < 3
                                 ? std::string(1, char('x' + component))
                                 : std::to_string(component);
    const char axisName = char('x' + plane.axis);
    std::ostringstream planeText;
    planeText << axisName << io::timeName(plane.value, 6);
    const auto png = c.postProcessing() / (field + (componentsOf(data) > 1 ? "_" + what : "") +
                                           "_" + planeText.str() + "_" + t.name + ".png");
    std::filesystem::create_directories(png.parent_path());

    const double cellLo = g.origin()[plane.axis] + plane.layer * g.spacing(plane.axis);
    std::ostringstream title;
    title << field << (componentsOf(data) > 1 ? " " + what : "") << " at " << axisName << " = "
          << io::timeName(cellLo + 0.5 * g.spacing(plane.axis), 6) << ", time " << t.name;
    // A canvas of the plane's shape (the plot keeps the aspect ratio: size ratio -1), within
    // 300 .. 1200 pixels high for 900 wide; the margins take the title, labels and colour box.
    const double aspect = g.length()[b] / g.length()[a];
    const int height = std::clamp(int(std::lround(140 + 680 * aspect)), 300, 1200);
    GnuplotScript script(900, height);
    script.datablock("slice", rows, breaks);
    script.output(png);
    const auto range = [&](int axis) {
        std::ostringstream r;
        r.precision(17);
        r << "[" << g.origin()[axis] << ":" << g.origin()[axis] + g.length()[axis] << "]";
        return r.str();
    };
    script << "set title " + gnuplotQuote(title.str()) + " noenhanced\n"
           << "set xlabel '" + std::string(1, char('x' + a)) + "'\n"
           << "set ylabel '" + std::string(1, char('x' + b)) + "'\n"
           << "set size ratio -1\nset xrange " + range(a) + "\nset yrange " + range(b) + "\n"
           << "set palette rgbformulae 33,13,10\n"
           << "plot $slice using 1:2:3 with image notitle\n";
    script.run();
    std::cout << png.string() << "\n";
}

} // namespace

int main(int argc, char* argv[]) {
    return runMain("plotSlice", [&] {
        const CommandLine cl = parseCommandLine(argc, argv, plotSliceApplication());
        if (!cl.has("field")) throw InputError("-field: required; e.g. plotSlice -field U");
        const std::string field = cl.options["field"].as<std::string>();
        auto option = [&](const char* name) -> std::optional<std::string> {
            if (!cl.has(name)) return std::nullopt;
            return cl.options[name].as<std::string>();
        };
        const Case c(cl);
        const TimeSelection selection = cl.has("time") || cl.has("latestTime")
                                            ? timeSelectionFrom(cl)
                                            : TimeSelection::latest();
        for (const io::TimeEntry& t : selectTimes(c.dir(), selection, c.control().timePrecision))
            plotTime(c, t, field, option("component"), option("plane"));
        return 0;
    });
}
