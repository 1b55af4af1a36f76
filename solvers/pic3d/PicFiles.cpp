#include "PicFiles.hpp"

#include "core/Error.hpp"
#include "io/FieldFile.hpp"
#include "io/ParticleFile.hpp"
#include "parallel/Halo.hpp"
#include "particles/Interpolation.hpp"
#include "particles/Seeding.hpp"

namespace fieldkit::pic3d {

namespace {

// Every rank checks its part; the verdict is shared so that all ranks throw together.
void checkFinite(const double* values, std::int64_t n, const std::filesystem::path& file,
                 const std::string& name, const parallel::Communicator& comm) {
    bool bad = false;
    for (std::int64_t i = 0; i < n; ++i)
        if (!std::isfinite(values[i])) bad = true;
    if (comm.anyTrue(bad))
        throw InputError(file.string() + ": dataset '" + name +
                         "' holds a non-finite value; expected finite numbers");
}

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
    checkFinite(s.gridVelocity.data(), s.gridVelocity.size(), fieldsPath, "U", comm);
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
            checkFinite(s.particles.v[std::size_t(a)].data(),
                        std::int64_t(s.particles.v[std::size_t(a)].size()), particlesPath, "v",
                        comm);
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
