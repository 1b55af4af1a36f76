#include "PicFiles.hpp"

#include "core/Error.hpp"
#include "io/FieldFile.hpp"
#include "io/FiniteCheck.hpp"
#include "io/ParticleFile.hpp"
#include "parallel/Halo.hpp"
#include "particles/Interpolation.hpp"
#include "particles/Seeding.hpp"

namespace fieldkit::pic3d {

namespace {

// C_p from one APIC grid-to-particle of the grid velocity (ghosts filled), keeping v_p.
void affineFromGrid(ParticleSet& p, const Settings& settings, const VectorField& U) {
    if (!p.hasAffine()) p.enableAffine();
    const auto v = p.v;
    gridToParticle(p, settings.kernel, TransferScheme::apic, 0.0, U, U);
    p.v = v;
}

} // namespace

Start readStartTime(const Case& c, const Settings& settings, const io::TimeEntry& start, State& s,
                    const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm) {
    const Grid& g = c.grid();
    const auto fieldsPath = start.path / "fields.h5";
    if (!std::filesystem::exists(fieldsPath))
        throw InputError(fieldsPath.string() +
                         ": not found; expected the start time's fields (run setFields)");
    const io::FieldFileReader fields(fieldsPath, slabs.localGrid());
    fields.read("U", s.gridVelocity);
    io::requireFinite(s.gridVelocity, fieldsPath, "U", comm);
    if (fields.has("p")) fields.read("p", s.pressure);
    Start result;
    result.time = fields.meta().time;
    result.step = fields.meta().step;
    parallel::fillGhosts(s.gridVelocity, slabs, comm); // seeding and APIC's C read across faces

    const auto particlesPath = start.path / "particles.h5";
    if (std::filesystem::exists(particlesPath)) {
        io::FileMeta meta;
        s.particles = io::readParticles(particlesPath, g, slabs, meta);
        for (int a = 0; a < 3; ++a)
            io::requireFinite(s.particles.v[std::size_t(a)], particlesPath, "v", comm);
    } else {
        s.particles = seedParticlesOfCells(g, slabs.localGrid().local(), settings.particlesPerCell,
                                           settings.seed, c.physics().rho);
        interpolate(s.gridVelocity, settings.kernel, s.particles.x, s.particles.v);
        result.seeded = true;
    }
    if (settings.transfer == TransferScheme::apic && !s.particles.hasAffine())
        affineFromGrid(s.particles, settings, s.gridVelocity);
    return result;
}

void writeTimeFiles(const std::filesystem::path& dir, const io::FileMeta& meta, const Case& c,
                    const State& s, const parallel::Communicator& comm) {
    io::FieldFileWriter fields(dir / "fields.h5", s.gridVelocity.grid(), meta, comm);
    fields.write("U", s.gridVelocity);
    fields.write("p", s.pressure);
    fields.close();
    io::writeParticles(dir / "particles.h5", c.grid(), meta, s.particles, comm);
}

} // namespace fieldkit::pic3d
