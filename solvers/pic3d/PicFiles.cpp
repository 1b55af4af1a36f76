#include "PicFiles.hpp"

#include <functional>

#include "PicSteps.hpp"
#include "core/Error.hpp"
#include "io/FieldFile.hpp"
#include "io/FiniteCheck.hpp"
#include "io/ParticleFile.hpp"
#include "io/SolidFields.hpp"
#include "parallel/Halo.hpp"
#include "particles/FaceTransfer.hpp"
#include "particles/Seeding.hpp"
#include "pressure/StaggeredFields.hpp"

namespace fieldkit::pic3d {

namespace {

// C_p from one APIC grid-to-particle of the face velocity (ghosts filled), keeping v_p.
void affineFromFaces(ParticleSet& p, const Settings& settings, const VectorField& faces) {
    if (!p.hasAffine()) p.enableAffine();
    const auto v = p.v;
    facesToParticles(p, settings.kernel, TransferScheme::apic, 0.0, faces, faces);
    p.v = v;
}

} // namespace

void readObstacles(const io::TimeEntry& start, State& s, const parallel::SlabDecomposition& slabs,
                   const parallel::Communicator& comm, int ghosts) {
    const auto fieldsPath = start.path / "fields.h5";
    if (!std::filesystem::exists(fieldsPath)) return; // readStartTime says what is missing
    Field<std::uint8_t> solid;
    if (!io::readSolid(fieldsPath, slabs.localGrid(), solid, comm)) return;
    s.solid = comm.isParallel() ? parallel::withGhosts(solid, ghosts, slabs, comm) : solid;
    if (io::FieldFileReader(fieldsPath, slabs.localGrid()).has("solidDistance"))
        s.solidDistance =
            io::readSolidDistance(fieldsPath, slabs.localGrid(), "pic3d's obstacles", comm);
}

Start readStartTime(const Case& c, const Settings& settings, const io::TimeEntry& start, State& s,
                    const pressure::PressureDomain& domain) {
    const Grid& g = c.grid();
    const parallel::SlabDecomposition& slabs = domain.slabs();
    const parallel::Communicator& comm = domain.communicator();
    const auto fieldsPath = start.path / "fields.h5";
    if (!std::filesystem::exists(fieldsPath))
        throw InputError(fieldsPath.string() +
                         ": not found; expected the start time's fields (run setFields)");
    const io::FieldFileReader fields(fieldsPath, slabs.localGrid());
    fields.read("U", s.cellVelocity);
    io::requireFinite(s.cellVelocity, fieldsPath, "U", comm);
    // A time pic3d wrote holds its faces; a start from setFields' cell-centred U gets their
    // means.
    if (fields.has("Uf")) {
        fields.read("Uf", s.faceVelocity);
        io::requireFinite(s.faceVelocity, fieldsPath, "Uf", comm);
    } else {
        pressure::facesFromCells(domain, s.cellVelocity, s.faceVelocity);
    }
    if (fields.has("p")) fields.read("p", s.pressure);
    Start result;
    result.time = fields.meta().time;
    result.step = fields.meta().step;
    parallel::fillGhosts(s.faceVelocity, slabs, comm); // APIC's C reads across slab faces

    const auto particlesPath = start.path / "particles.h5";
    if (std::filesystem::exists(particlesPath)) {
        io::FileMeta meta;
        s.particles = io::readParticles(particlesPath, g, slabs, meta);
        for (int a = 0; a < 3; ++a)
            io::requireFinite(s.particles.v[std::size_t(a)], particlesPath, "v", comm);
    } else {
        std::function<bool(const Vec3&)> fluid; // every cell without obstacles
        if (s.solid)
            fluid = [&](const Vec3& centre) {
                const Vec3 at = (centre - g.origin()).cwiseQuotient(g.spacing());
                return (*s.solid)(int(at[0]), int(at[1]), int(at[2])) == 0;
            };
        s.particles = seedParticlesOfCells(g, slabs.localGrid().local(), settings.particlesPerCell,
                                           settings.seed, c.physics().rho, fluid);
        // The condition's velocity, U, as setFields seeds it (cell-centred, across slab faces).
        const VectorField U =
            comm.isParallel()
                ? parallel::withGhosts(s.cellVelocity, transferGhostPlanes, slabs, comm)
                : s.cellVelocity;
        interpolate(U, settings.kernel, s.particles.x, s.particles.v);
        result.seeded = true;
    }
    if (settings.transfer == TransferScheme::apic && !s.particles.hasAffine())
        affineFromFaces(s.particles, settings, s.faceVelocity);
    return result;
}

void writeTimeFiles(const std::filesystem::path& dir, const io::FileMeta& meta, const Case& c,
                    const State& s, const parallel::Communicator& comm) {
    io::FieldFileWriter fields(dir / "fields.h5", s.faceVelocity.grid(), meta, comm);
    fields.write("U", s.cellVelocity);
    fields.write("Uf", s.faceVelocity);
    fields.write("p", s.pressure);
    if (s.solid) fields.write("solid", *s.solid);
    if (s.solidDistance) fields.write("solidDistance", *s.solidDistance);
    fields.close();
    io::writeParticles(dir / "particles.h5", c.grid(), meta, s.particles, comm);
}

} // namespace fieldkit::pic3d
