// fieldDiagnostics: the METHODS §6 diagnostics of stored time directories, by the library code
// the solvers use for their in-run rows (computeDiagnostics), so the two agree at written times.
//
// Usage: fieldDiagnostics [-case DIR] [-time RANGES | -latestTime]
//
// For each selected time: mass, momenta and kinetic energy from particles.h5 when it exists
// (with APIC's affine part of the angular momentum when the particles carry C, D_p from
// pic3dDict's kernel), else from the grid velocity U (density from a rho dataset, else
// physicalProperties' rho in the fluid cells: none in the cells a solid dataset marks); vorticity
// from an omega dataset when there is one (adding maxDivergenceOmega) when the solver keeps omega
// as state (vortex3d), else the curl of U (a function object's derived omega changes no column).
// Writes postProcessing/fieldDiagnostics.csv (the selected times' rows added to, or replacing, the
// file's earlier rows: `-latestTime` keeps the others) and prints the table. Spectral curls are
// planned with FFTW_ESTIMATE: a solver's measured plans differ from them by round-off only.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <omp.h>
#include <optional>

#include "applications/Registry.hpp"
#include "case/Case.hpp"
#include "case/TimeSelection.hpp"
#include "core/Error.hpp"
#include "io/FieldFile.hpp"
#include "io/ParticleFile.hpp"
#include "io/Temporaries.hpp"
#include "output/DiagnosticsCsv.hpp"
#include "particles/FaceTransfer.hpp"
#include "particles/Kernels.hpp"
#include "pressure/StaggeredFields.hpp"
#include "run/Log.hpp"
#include "run/Main.hpp"
#include "spectral/Spectral.hpp"

using namespace fieldkit;

namespace {

Application fieldDiagnosticsApplication() {
    Application app =
        caseApplication("fieldDiagnostics", "The METHODS 6 diagnostics of stored times into "
                                            "postProcessing/fieldDiagnostics.csv, as the solvers "
                                            "compute them.");
    for (const auto& a : solverApplications())
        if (a.affineKernel) app.dictionaries.push_back(a.dictionary());
    addTimeSelectionOptions(app);
    return app;
}

struct Sample {
    double time = 0;
    Diagnostics diagnostics;
};

// The diagnostics of one time directory, at the time its fields.h5 records (the solver's
// clock, not the rounded directory name). kernel: pic3dDict's kernel, read when particles
// carry C.
Sample sampleOf(const Case& c, const io::TimeEntry& t, Spectral* spectral,
                const std::function<KernelType()>& kernel) {
    const Grid& g = c.grid();
    const auto fieldsPath = t.path / "fields.h5";
    if (!std::filesystem::exists(fieldsPath))
        throw InputError(fieldsPath.string() + ": not found; expected the grid fields of time " +
                         t.name);
    const io::FieldFileReader fields(fieldsPath, g);
    VectorField U(g, 3);
    fields.read("U", U);
    std::optional<VectorField> omega;
    if (applicationOf(c).vorticityIsState && fields.has("omega"))
        fields.read("omega", omega.emplace(g, 3));
    std::optional<ScalarField> rho;
    if (fields.has("rho")) {
        fields.read("rho", rho.emplace(g, 1));
    } else if (fields.has("solid")) {
        // A start time with obstacles and no density (setFields'): the fluid at rho0, nothing in
        // the solid cells, as the solver's own row counts them.
        Field<std::uint8_t> solid(g, 1);
        fields.read("solid", solid);
        rho.emplace(g, 1);
        for (std::size_t n = 0; n < std::size_t(g.cellCount()); ++n)
            rho->data()[n] = solid.data()[n] ? 0.0 : c.physics().rho;
    }

    std::optional<ParticleSet> particles;
    if (std::filesystem::exists(t.path / "particles.h5"))
        particles = io::readParticles(t.path / "particles.h5", g);

    DiagnosticsInput in;
    in.grid = &g;
    in.U = &U;
    in.omega = omega ? &*omega : nullptr;
    in.rho = rho ? &*rho : nullptr;
    in.rho0 = c.physics().rho;
    in.nu = c.physics().nu;
    in.particles = particles ? &*particles : nullptr;
    in.spectral = spectral;
    const bool staggered = applicationOf(c).staggeredVelocity;
    if (particles && particles->hasAffine()) {
        const KernelType k = kernel();
        const std::array<Grid, 3> lattices =
            staggered ? std::array<Grid, 3>{faceGrid(g, 0), faceGrid(g, 1), faceGrid(g, 2)}
                      : std::array<Grid, 3>{g, g, g};
        in.inertia = [k, lattices](const Vec3& x, int a) {
            return kernelInertia(k, lattices[std::size_t(a)], x);
        };
    }
    if (staggered && fields.has("Uf")) {
        VectorField Uf(g, 3);
        fields.read("Uf", Uf);
        const auto serial = parallel::Communicator::serial();
        const pressure::PressureDomain domain(parallel::SlabDecomposition(g, serial), serial);
        in.maxDivergence = pressure::maxFaceDivergence(domain, Uf);
    }
    return {fields.meta().time, computeDiagnostics(in)};
}

bool anyHasOmega(const Case& c, const std::vector<io::TimeEntry>& times) {
    if (!applicationOf(c).vorticityIsState) return false; // a derived omega is not read
    for (const auto& t : times) {
        const auto path = t.path / "fields.h5";
        if (std::filesystem::exists(path) && io::FieldFileReader(path, c.grid()).has("omega"))
            return true;
    }
    return false;
}

// The rows of an earlier postProcessing/fieldDiagnostics.csv (its data lines, verbatim) and
// whether it has the omega column; none when there is no such file.
struct EarlierRows {
    std::vector<std::string> rows;
    bool withOmega = false;
};
EarlierRows earlierRows(const std::filesystem::path& file) {
    EarlierRows out;
    std::ifstream in(file);
    bool columns = false;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        if (!columns) {
            columns = true;
            out.withOmega = line.find("maxDivergenceOmega") != std::string::npos;
            continue;
        }
        out.rows.push_back(line);
    }
    return out;
}

double rowTime(const std::string& row) { return std::strtod(row.c_str(), nullptr); }

// postProcessing/fieldDiagnostics.csv with the rows of these samples added, or replacing the
// earlier rows of the same times (at timePrecision); the other earlier rows are kept, so
// `-latestTime` after a full pass leaves every row. Rows are sorted by time. An earlier file
// without the omega column gets it empty (nan) when these samples have it. The file is written
// to a hidden temporary and renamed over the old one only when complete.
std::filesystem::path writeCsv(const Case& c, const std::vector<Sample>& samples, bool withOmega,
                               const EarlierRows& earlier) {
    const auto target = c.postProcessing() / "fieldDiagnostics.csv";
    std::filesystem::create_directories(target.parent_path());
    const io::LiveTemporary temp(io::temporaryFor(target));
    std::filesystem::remove(temp.path());
    {
        DiagnosticsCsv csv(temp.path(), c.grid(), withOmega, {},
                           applicationOf(c).staggeredVelocity ? staggeredDivergence
                                                              : centralDivergence);
        for (const Sample& s : samples) csv.write(s.time, s.diagnostics);
        csv.flush();
    }
    std::vector<std::string> header, rows;
    {
        std::ifstream in(temp.path());
        bool columns = false;
        for (std::string line; std::getline(in, line);) {
            if (columns) {
                rows.push_back(line);
                continue;
            }
            header.push_back(line); // comments, then the column names
            columns = !line.empty() && line[0] != '#';
        }
    }
    const int precision = c.control().timePrecision;
    for (const std::string& row : earlier.rows) {
        const double t = rowTime(row);
        const bool replaced = std::any_of(samples.begin(), samples.end(), [&](const Sample& s) {
            return sameTime(s.time, t, precision);
        });
        if (!replaced) rows.push_back(withOmega && !earlier.withOmega ? row + ",nan" : row);
    }
    std::stable_sort(rows.begin(), rows.end(), [](const std::string& a, const std::string& b) {
        return rowTime(a) < rowTime(b);
    });
    {
        std::ofstream out(temp.path(), std::ios::trunc);
        for (const auto& line : header) out << line << '\n';
        for (const auto& line : rows) out << line << '\n';
        if (!out.flush()) throw RunError(temp.path().string() + ": could not write");
    }
    std::filesystem::rename(temp.path(), target);
    return target;
}

void printTable(const std::vector<Sample>& samples, bool withOmega) {
    std::vector<std::string> columns{"time"};
    for (const auto& name : diagnosticsColumns(withOmega)) columns.push_back(name);
    for (const auto& name : columns) std::printf("%-19s", name.c_str());
    std::printf("\n");
    for (const Sample& s : samples) {
        std::printf("%-19.10g", s.time);
        for (double v : diagnosticsValues(s.diagnostics)) std::printf("%-19.10g", v);
        std::printf("\n");
    }
    std::fflush(stdout);
}

} // namespace

int main(int argc, char* argv[]) {
    return runMain("fieldDiagnostics", [&] {
        const CommandLine commandLine = parseCommandLine(argc, argv, fieldDiagnosticsApplication());
        const TimeSelection selection = timeSelectionFrom(commandLine);
        const Case c(commandLine);
        const auto times = selectTimes(c.dir(), selection, c.control().timePrecision);

        Log log(std::cout);
        log.header("fieldDiagnostics", commandLine.invocation, c.dir().string(), 1,
                   omp_get_max_threads());

        // The transfer kernel of particles that carry C, from the application's dictionary.
        std::optional<KernelType> kernel;
        const auto affineKernel = [&] {
            if (!kernel) {
                const SolverApplication& app = applicationOf(c);
                if (!app.affineKernel)
                    throw InputError(c.dir().string() + ": particles.h5 carries C, which " +
                                     app.name + " (controlDict.application) does not make");
                kernel = app.affineKernel(c);
            }
            return *kernel;
        };
        std::unique_ptr<Spectral> spectral;
        if (c.grid().fullyPeriodic())
            spectral = std::make_unique<Spectral>(c.grid(), FftPlanner::estimate);
        const EarlierRows earlier = earlierRows(c.postProcessing() / "fieldDiagnostics.csv");
        const bool withOmega = anyHasOmega(c, times) || earlier.withOmega;

        std::vector<Sample> samples;
        for (const auto& t : times) {
            Sample s = sampleOf(c, t, spectral.get(), affineKernel);
            // A time without omega among times with it: no value for its column.
            if (withOmega && !s.diagnostics.maxDivergenceOmega)
                s.diagnostics.maxDivergenceOmega = std::numeric_limits<double>::quiet_NaN();
            samples.push_back(s);
        }
        printTable(samples, withOmega);
        const auto csv = writeCsv(c, samples, withOmega, earlier);
        log.info("");
        log.info("Wrote " + csv.string() + " (" + std::to_string(samples.size()) + " times)");
        log.end();
        return 0;
    });
}
