#include "PicFiles.hpp"

#include "core/Error.hpp"
#include "io/FieldFile.hpp"
#include "io/ParticleFile.hpp"
#include "particles/Interpolation.hpp"
#include "particles/Seeding.hpp"

namespace fieldkit::pic3d {

namespace {

void checkFinite(const Field<double>& f, const std::filesystem::path& file,
                 const std::string& name) {
    for (std::int64_t n = 0; n < f.size(); ++n)
        if (!std::isfinite(f.data()[n]))
            throw InputError(file.string() + ": dataset '" + name +
                             "' holds a non-finite value; expected finite numbers");
}

// C_p from one APIC grid-to-particle of the grid velocity, keeping v_p.
void affineFromGrid(ParticleSet& p, const Settings& settings, const VectorField& U) {
    if (!p.hasAffine()) p.enableAffine();
    const auto v = p.v;
    gridToParticle(p, settings.kernel, TransferScheme::apic, 0.0, U, U);
    p.v = v;
}

} // namespace

Start readStartTime(const Case& c, const Settings& settings, const io::TimeEntry& start, State& s) {
    const Grid& g = c.grid();
    const auto fieldsPath = start.path / "fields.h5";
    if (!std::filesystem::exists(fieldsPath))
        throw InputError(fieldsPath.string() +
                         ": not found; expected the start time's fields (run setFields)");
    const io::FieldFileReader fields(fieldsPath, g);
    fields.read("U", s.gridVelocity);
    checkFinite(s.gridVelocity, fieldsPath, "U");
    if (fields.has("p")) fields.read("p", s.pressure);
    Start result;
    result.time = fields.meta().time;
    result.step = fields.meta().step;

    const auto particlesPath = start.path / "particles.h5";
    if (std::filesystem::exists(particlesPath)) {
        s.particles = io::readParticles(particlesPath, g);
        for (int a = 0; a < 3; ++a)
            for (double x : s.particles.v[std::size_t(a)])
                if (!std::isfinite(x))
                    throw InputError(particlesPath.string() +
                                     ": dataset 'v' holds a non-finite value");
    } else {
        s.particles = seedParticles(g, settings.particlesPerCell, settings.seed, c.physics().rho);
        interpolate(s.gridVelocity, settings.kernel, s.particles.x, s.particles.v);
        result.seeded = true;
    }
    if (settings.transfer == TransferScheme::apic && !s.particles.hasAffine())
        affineFromGrid(s.particles, settings, s.gridVelocity);
    return result;
}

void writeTimeFiles(const std::filesystem::path& dir, const io::FileMeta& meta, const Case& c,
                    const Settings& settings, const State& s) {
    io::FieldFileWriter fields(dir / "fields.h5", c.grid(), meta);
    fields.write("U", s.gridVelocity);
    fields.write("p", s.pressure);
    fields.close();
    (void)settings;
    io::writeParticles(dir / "particles.h5", c.grid(), meta, s.particles);
}

} // namespace fieldkit::pic3d
