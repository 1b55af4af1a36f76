// toVTK: stored time directories as VTK XML files for ParaView, through the VTK library.
//
// Usage: toVTK [-case DIR] [-time RANGES | -latestTime] [-fields "U p"]
//
// For each selected time: the grid fields of fields.h5 as cell data of VTK/<case>_<time>.vti
// (ImageData), particles.h5 as point data v, mass, C, alpha of VTK/<case>_particles_<time>.vtp
// (PolyData), both appended binary with zlib; then VTK/<case>.pvd, the time series of every
// file in VTK/. A dataset (nz, ny, nx, n) becomes an array of n components in its stored type.
// Without -fields every grid field is converted except the component-major ones (n, nz, ny, nx),
// such as lbm3d's populations f, which are large and rarely looked at: name them in -fields.
#include <algorithm>
#include <iostream>
#include <map>
#include <omp.h>
#include <optional>
#include <set>
#include <sstream>

#include "applications/Registry.hpp"
#include "case/Case.hpp"
#include "case/TimeSelection.hpp"
#include "io/FieldFile.hpp"
#include "io/ParticleFile.hpp"
#include "output/PvdIndex.hpp"
#include "output/VtkFiles.hpp"
#include "run/Log.hpp"
#include "run/Main.hpp"

namespace po = boost::program_options;
using namespace fieldkit;

namespace {

Application toVTKApplication() {
    Application app = caseApplication(
        "toVTK", "Time directories as VTK XML ImageData (.vti) and PolyData (.vtp) files in VTK/, "
                 "with the time series VTK/<case>.pvd.");
    addTimeSelectionOptions(app);
    app.options.add_options()("fields", po::value<std::string>()->value_name("\"U p\""),
                              "the grid fields to convert (default: all but component-major "
                              "ones such as f)");
    return app;
}

std::vector<std::string> words(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

// What to convert at one time: the grid fields chosen, and the datasets left out (with why).
struct TimePlan {
    io::TimeEntry time;
    std::vector<std::string> fields;
    std::vector<std::string> skipped;
    bool particles = false;
};

// Decides every time's conversion before anything is written, so a bad -fields name is an
// error before any work.
std::vector<TimePlan> planConversion(const Case& c, const std::vector<io::TimeEntry>& times,
                                     const std::optional<std::vector<std::string>>& wanted) {
    std::vector<TimePlan> plans;
    std::set<std::string> seen; // grid fields of any selected time
    for (const auto& t : times) {
        TimePlan plan{t, {}, {}, std::filesystem::exists(t.path / "particles.h5")};
        const auto path = t.path / "fields.h5";
        if (std::filesystem::exists(path)) {
            const io::FieldFileReader file(path, c.grid());
            for (const auto& name : file.datasets()) {
                const auto shape = gridDatasetShape(file.info(name), c.grid());
                if (!shape) {
                    plan.skipped.push_back(name + " (not a grid field)");
                    continue;
                }
                seen.insert(name);
                const bool named =
                    wanted && std::find(wanted->begin(), wanted->end(), name) != wanted->end();
                if (named || (!wanted && shape->layout == DatasetLayout::pointMajor))
                    plan.fields.push_back(name);
                else if (!wanted)
                    plan.skipped.push_back(name + " (component-major; name it in -fields)");
            }
        }
        plans.push_back(plan);
    }
    if (wanted)
        for (const auto& name : *wanted)
            if (!seen.count(name)) {
                std::string have;
                for (const auto& s : seen) have += (have.empty() ? "" : " ") + s;
                throw InputError("-fields: no grid field '" + printable(name) +
                                 "' in the selected times of " + c.dir().string() +
                                 "; the fields are: " + (have.empty() ? "(none)" : have));
            }
    return plans;
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) s += (s.empty() ? "" : " ") + n;
    return s;
}

void convert(const Case& c, const TimePlan& plan, const std::filesystem::path& vtkDir, Log& log) {
    const Grid& g = c.grid();
    log.time(plan.time.name);
    if (!plan.fields.empty()) {
        const io::FieldFileReader file(plan.time.path / "fields.h5", g);
        std::vector<AnyField> data;
        data.reserve(plan.fields.size());
        std::vector<NamedField> named;
        for (const auto& name : plan.fields) data.push_back(readGridDataset(file, name, g));
        for (std::size_t n = 0; n < data.size(); ++n) named.push_back({plan.fields[n], &data[n]});
        const auto out = vtkDir / vtkGridFileName(c.name(), plan.time.name);
        writeVtkImageData(out, g, plan.time.value, named);
        log.info("    " + joined(plan.fields) + " -> " + out.string());
    }
    if (!plan.skipped.empty()) log.info("    skipped " + joined(plan.skipped));
    if (plan.particles) {
        const ParticleSet particles = io::readParticles(plan.time.path / "particles.h5", g);
        const auto out = vtkDir / vtkParticleFileName(c.name(), plan.time.name);
        writeVtkParticles(out, particles, plan.time.value);
        log.info("    " + std::to_string(particles.size()) + " particles -> " + out.string());
    }
}

} // namespace

int main(int argc, char* argv[]) {
    return runMain("toVTK", [&] {
        const CommandLine commandLine = parseCommandLine(argc, argv, toVTKApplication());
        const TimeSelection selection = timeSelectionFrom(commandLine);
        std::optional<std::vector<std::string>> wanted;
        if (commandLine.has("fields")) {
            wanted = words(commandLine.options["fields"].as<std::string>());
            if (wanted->empty())
                throw InputError("-fields: no field named; expected names such as \"U p\"");
        }
        const Case c(commandLine);
        const auto times = selectTimes(c.dir(), selection, c.control().timePrecision);
        const auto plans = planConversion(c, times, wanted);

        Log log(std::cout);
        log.header("toVTK", commandLine.invocation, c.dir().string(), 1, omp_get_max_threads());
        const auto vtkDir = c.dir() / "VTK";
        std::filesystem::create_directories(vtkDir);
        for (const auto& plan : plans) convert(c, plan, vtkDir, log);
        log.info("");
        log.info("Wrote " + writePvdIndex(vtkDir, c.name()).string());
        log.end();
        return 0;
    });
}
