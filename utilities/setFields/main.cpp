// setFields: writes the start time directory of a case from system/setFieldsDict, for the
// solver controlDict.application names (pic3d, lbm3d, vortex3d): U and p always, omega and
// vortex particles for vortex3d, the solid mask for lbm3d and pic3d, seeded particles for pic3d
// (their number and seed from system/pic3dDict). An existing start directory is replaced whole, as
// OpenFOAM's setFields overwrites; the case's XDMF index is refreshed after it.
#include <iostream>
#include <memory>
#include <omp.h>
#include <sstream>

#include "applications/Registry.hpp"
#include "case/Case.hpp"
#include "case/CommandLine.hpp"
#include "diagnostics/Diagnostics.hpp"
#include "initial/SetFieldsDict.hpp"
#include "initial/StartState.hpp"
#include "io/FieldFile.hpp"
#include "io/ParticleFile.hpp"
#include "io/TimeDirectories.hpp"
#include "output/XdmfIndex.hpp"
#include "run/Log.hpp"
#include "run/Main.hpp"
#include "spectral/Spectral.hpp"

using namespace fieldkit;

namespace {

Application setFieldsApplication() {
    Application app = caseApplication(
        "setFields",
        "Writes the start time directory from system/setFieldsDict for the solver that\n"
        "controlDict.application names: U and p; omega and vortex particles (vortex3d); the\n"
        "solid mask and its signed distance solidDistance (lbm3d, pic3d); particles seeded as\n"
        "system/pic3dDict says (pic3d). An existing start directory is replaced whole.\n"
        "setFieldsDict sections: [initial] (type and its keys), [ring.NAME] per vortex ring\n"
        "(type = vortexRing), [region.NAME] (box, sphere, cylinder: U, solid, seedParticles\n"
        "inside), NAME any word; keys of another type or shape are errors.");
    app.dictionaries.push_back(setFieldsDictSchema());
    for (const auto& a : solverApplications())
        if (a.startStateReadsDictionary) app.dictionaries.push_back(a.dictionary());
    return app;
}

std::string pressureText(PressureKind kind) {
    switch (kind) {
    case PressureKind::analytic: return "the condition's closed form (METHODS 7)";
    case PressureKind::poisson: return "Poisson pressure, lap p = -rho d_i u_j d_j u_i (spectral)";
    case PressureKind::zero: return "zero (no periodic closed form, or a box with walls)";
    }
    return {};
}

void writeStartTime(const std::filesystem::path& dir, const Case& c, const StartState& s,
                    std::vector<std::string>& written) {
    io::FileMeta meta;
    meta.time = c.control().startTime;
    meta.step = 0;
    meta.solver = "setFields";
    io::FieldFileWriter fields(dir / "fields.h5", c.grid(), meta);
    fields.write("U", s.U);
    fields.write("p", s.p);
    written = {"U", "p"};
    if (s.omega) {
        fields.write("omega", *s.omega);
        written.push_back("omega");
    }
    if (s.solid) {
        fields.write("solid", *s.solid);
        written.push_back("solid");
    }
    if (s.solidDistance) {
        fields.write("solidDistance", *s.solidDistance);
        written.push_back("solidDistance");
    }
    fields.close();
    if (s.particles) io::writeParticles(dir / "particles.h5", c.grid(), meta, *s.particles);
}

// The divergence the spectral projection makes zero (the central one above is METHODS §6's).
double maxSpectralDivergence(const VectorField& U, Spectral& spectral) {
    ScalarField div(U.grid(), 1);
    spectral.divergence(U, div);
    double m = 0;
    for (std::int64_t n = 0; n < div.size(); ++n) m = std::max(m, std::abs(div.data()[n]));
    return m;
}

} // namespace

int main(int argc, char* argv[]) {
    return runMain("setFields", [&] {
        const CommandLine commandLine = parseCommandLine(argc, argv, setFieldsApplication());
        const Case pcase(commandLine);
        const SetFieldsDict dict = readSetFieldsDict(pcase);
        const Grid& grid = pcase.grid();
        const SolverApplication& application = applicationOf(pcase);
        const InitialType type = dict.spec.initial.type;

        Log log(std::cout);
        log.header("setFields", commandLine.invocation, pcase.dir().string(), 1,
                   omp_get_max_threads());
        for (const auto& w : dict.warnings) log.warning(w);
        for (const auto& w : regionWarnings(application, dict.spec)) log.warning(w);
        io::removeStaleTemporaries(pcase.dir());

        std::unique_ptr<Spectral> spectral;
        if (grid.fullyPeriodic()) spectral = std::make_unique<Spectral>(grid, FftPlanner::estimate);
        const StartState state = application.startState(pcase, dict.spec, spectral.get());

        if (state.particles && state.particles->size() == 0)
            throw InputError(dict.file.string() +
                             ": key 'initial.seedParticles': no particle would be seeded; expected "
                             "true, or a [region.NAME] with seedParticles = true around a cell "
                             "centre");
        const std::string timeName =
            io::timeName(pcase.control().startTime, pcase.control().timePrecision);
        log.info("Initial condition " + std::string(toString(type)) + " for " + application.name +
                 " from " + dict.file.string());
        log.info("Regions: " + std::to_string(dict.spec.regions.size()));
        log.info("Pressure: " + pressureText(state.pressure));
        if (std::filesystem::exists(pcase.dir() / timeName))
            log.info("Replacing the existing time directory " + timeName + " whole");

        std::vector<std::string> written;
        io::TimeDirectoryWriter writer(pcase.dir(), pcase.control().startTime,
                                       pcase.control().timePrecision);
        writeStartTime(writer.path(), pcase, state, written);
        writer.commit();
        writeXdmfIndex(pcase.dir(), grid);

        std::string names;
        for (const auto& w : written) names += " " + w;
        log.info("Wrote " + timeName + "/fields.h5:" + names);
        if (state.particles)
            log.info("Wrote " + timeName + "/particles.h5: " +
                     std::to_string(state.particles->size()) + " particles" + state.particlesNote);
        log.info("Wrote " + xdmfIndexPath(pcase.dir()).filename().string());

        DiagnosticsInput in;
        in.grid = &grid;
        in.U = &state.U;
        in.omega = state.omega ? &*state.omega : nullptr;
        in.rho0 = pcase.physics().rho;
        in.nu = pcase.physics().nu;
        in.spectral = spectral.get();
        const Diagnostics d = computeDiagnostics(in);
        std::ostringstream out;
        out.precision(10);
        out << "\nkineticEnergy E(0) = " << d.kineticEnergy << "\nenstrophy(0) = " << d.enstrophy
            << "\nmaxDivergence = " << d.maxDivergence;
        if (d.maxDivergenceOmega) out << "\nmaxDivergenceOmega = " << *d.maxDivergenceOmega;
        if (spectral)
            out << "\nmaxDivergence (spectral) = " << maxSpectralDivergence(state.U, *spectral);
        out << "\nparticles = " << (state.particles ? state.particles->size() : 0);
        if (state.particles && state.particlesAreTheFluid) {
            in.particles = &*state.particles;
            out << " (kineticEnergy " << computeDiagnostics(in).kineticEnergy << ")";
        }
        log.info(out.str() + "\n");
        log.executionTime();
        log.end();
        return 0;
    });
}
