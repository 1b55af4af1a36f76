#include "VortexFiles.hpp"

#include <cmath>

#include "core/Error.hpp"
#include "io/FieldFile.hpp"
#include "io/FiniteCheck.hpp"
#include "io/ParticleFile.hpp"

namespace fieldkit::vortex3d {

using namespace fieldkit::vortex;

namespace {

constexpr const char* solverName = "vortex3d";

// ω = ∇ × P U, for a start from a velocity alone.
VectorField vorticityOfVelocity(VectorField U, Spectral& spectral, const Settings& settings) {
    spectral.project(U, {settings.dealias, 0, 0}, settings.meanVelocity);
    GradientField grad = makeGradientField(U.grid());
    spectral.velocityGradient(U, grad);
    VectorField omega(U.grid(), 3, 0, "omega");
    vorticityFromGradient(grad, omega);
    return omega;
}

} // namespace

Start readStartTime(const Case& c, const Settings& settings, const io::TimeEntry& start,
                    Spectral& spectral, SolverState& s) {
    const Grid& g = spectral.grid(); // the whole grid, or this rank's slab
    const parallel::Communicator& comm = spectral.communicator();
    const auto fieldsPath = start.path / "fields.h5";
    if (!std::filesystem::exists(fieldsPath))
        throw InputError(fieldsPath.string() +
                         ": not found; expected the start time's fields (run setFields)");
    const io::FieldFileReader fields(fieldsPath, g);
    const bool hasU = fields.has("U"), hasOmega = fields.has("omega");
    if (!hasU && !hasOmega)
        throw InputError(fieldsPath.string() + ": expected a dataset 'U' or 'omega'");
    VectorField U(g, 3, 0, "U"), omega(g, 3, 0, "omega");
    if (hasU) {
        fields.read("U", U);
        io::requireFinite(U, fieldsPath, "U", comm);
    }
    if (hasOmega) {
        fields.read("omega", omega);
        io::requireFinite(omega, fieldsPath, "omega", comm);
    }
    // A time this solver wrote continues exactly; anything else is a fresh initial state.
    const bool ours = fields.meta().solver == solverName;
    if (ours && fields.hasAttribute("energyHistory"))
        s.energyRate.restore(fields.attribute<std::vector<double>>("energyHistory"));
    if (ours && fields.hasAttribute("centroid")) {
        const auto v = fields.attribute<std::vector<double>>("centroid");
        if (v.size() == 3) s.centroid.restore({v[0], v[1], v[2]});
    }
    Start result;
    result.time = fields.meta().time;
    result.step = fields.meta().step;
    const double rho = c.physics().rho;

    if (settings.method == Method::vic) {
        s.vic = std::make_unique<VicState>(g);
        const auto particlesPath = start.path / "particles.h5";
        if (std::filesystem::exists(particlesPath)) {
            // On slabs: the particles of this rank's slab, from a file of any rank count.
            io::FileMeta particlesMeta;
            ParticleSet p = comm.isParallel() ? io::readParticles(particlesPath, c.grid(),
                                                                  spectral.slabs(), particlesMeta)
                                              : io::readParticles(particlesPath, g);
            if (p.hasCirculation()) {
                for (int a = 0; a < 3; ++a)
                    io::requireFinite(p.alpha[std::size_t(a)], particlesPath, "alpha", comm);
                s.vic->particles = std::move(p);
                if (ours && fields.hasAttribute("timeSinceRemesh"))
                    s.vic->timeSinceRemesh = fields.attribute<double>("timeSinceRemesh");
                solveParticles(*s.vic, spectral, settings);
                result.from = "the particles' circulation alpha";
                return result;
            }
        }
        if (!hasOmega) omega = vorticityOfVelocity(U, spectral, settings);
        particlesFromVorticity(*s.vic, spectral, settings, omega, rho, 0.0, 0.0);
        result.from = hasOmega ? "omega, one particle per cell" : "curl U, one particle per cell";
        return result;
    }

    s.covector = std::make_unique<CovectorState>(g);
    CovectorState& cv = *s.covector;
    if (ours && hasU) {
        cv.U = U;
        if (fields.has("Uprevious") && fields.hasAttribute("previousDeltaT")) {
            fields.read("Uprevious", cv.Uprevious);
            cv.previousDeltaT = fields.attribute<double>("previousDeltaT");
        }
        result.from = "U";
    } else if (hasU) {
        cv.U = U;
        spectral.project(cv.U, {settings.dealias, 0, 0}, settings.meanVelocity);
        result.from = "U, projected";
    } else {
        spectral.velocityFromVorticity(omega, {settings.dealias, 0, 0}, settings.meanVelocity, cv.U,
                                       cv.gradU);
        result.from = "the velocity of omega";
    }
    covectorDerived(cv, spectral);
    return result;
}

void writeTimeFiles(const std::filesystem::path& dir, const io::FileMeta& meta, const Case& c,
                    const Settings& settings, const SolverState& s,
                    const parallel::Communicator& comm) {
    io::FieldFileWriter fields(dir / "fields.h5", s.U().grid(), meta, comm);
    fields.write("U", s.U());
    fields.write("omega", s.omega());
    fields.writeAttribute("method",
                          std::string(settings.method == Method::vic ? "vic" : "covector"));
    if (!s.energyRate.history().empty())
        fields.writeAttribute("energyHistory", s.energyRate.history());
    if (const auto cen = s.centroid.last())
        fields.writeAttribute("centroid", std::vector<double>{(*cen)[0], (*cen)[1], (*cen)[2]});
    if (s.covector) {
        fields.write("Uprevious", s.covector->Uprevious);
        fields.writeAttribute("previousDeltaT", s.covector->previousDeltaT);
    } else {
        fields.writeAttribute("timeSinceRemesh", s.vic->timeSinceRemesh);
    }
    fields.close();
    if (s.vic) io::writeParticles(dir / "particles.h5", c.grid(), meta, s.vic->particles, comm);
}

} // namespace fieldkit::vortex3d
