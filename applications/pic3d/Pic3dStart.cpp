#include <algorithm>
#include <cmath>

#include "Pic3dCase.hpp"
#include "initial/Regions.hpp"
#include "particles/Interpolation.hpp"
#include "particles/Seeding.hpp"

namespace fieldkit {

namespace {

// The centre of the cell holding x (particles are inside the box).
Vec3 cellCentreOf(const Grid& g, const Vec3& x) {
    Index3 c;
    for (int a = 0; a < 3; ++a)
        c[a] =
            std::clamp(int(std::floor((x[a] - g.origin()[a]) / g.spacing(a))), 0, g.cells(a) - 1);
    return g.cellCentre(c[0], c[1], c[2]);
}

} // namespace

ParticleSeeding readParticleSeeding(const Case& c) {
    ParticleSeeding s;
    const Dictionary d = c.read(pic3dDictSchema(), true);
    s.particlesPerCell = d.get<int>("particlesPerCell");
    if (!seedingLattice(c.grid(), s.particlesPerCell))
        throw d.error("particlesPerCell",
                      "a cube number (1, 8, 27, ...), or a square (4, 9, ...) on a 2D grid");
    s.seed = std::uint64_t(d.get<int>("seed"));
    s.kernel = *kernelTypeFromName(d.get<std::string>("kernel"));
    return s;
}

StartState pic3dStartState(const SetFieldsSpec& spec, const Grid& g, double rho,
                           const ParticleSeeding& seeding, Spectral* spectral) {
    VectorField conditionU;
    StartState s = makeSharedStartState(spec, g, rho, spectral, &conditionU);
    // Obstacles, as lbm3d's: U = 0 in their cells, which take no particles.
    const bool obstacles = std::any_of(spec.regions.begin(), spec.regions.end(),
                                       [](const Region& r) { return r.solid.value_or(false); });
    if (obstacles) addObstacles(s, spec.regions, g);
    const auto inObstacle = [&](const Vec3& centre) {
        if (!s.solid) return false;
        const Vec3 at = (centre - g.origin()).cwiseQuotient(g.spacing());
        return (*s.solid)(int(at[0]), int(at[1]), int(at[2])) == 1;
    };
    ParticleSet p =
        seedParticles(g, seeding.particlesPerCell, seeding.seed, rho, [&](const Vec3& centre) {
            return seededAt(centre, spec.seedParticles, spec.regions) && !inObstacle(centre);
        });
    s.particleVelocityInterpolated = !isPointwise(spec.initial.type);
    if (s.particleVelocityInterpolated) {
        interpolate(conditionU, seeding.kernel, p.x, p.v);
    } else {
        const VelocityFunction u = analyticVelocity(spec.initial, g);
        for (std::size_t n = 0; n < p.size(); ++n) p.setVelocity(n, u(p.position(n)));
    }
    for (std::size_t n = 0; n < p.size(); ++n) {
        const Vec3 centre = cellCentreOf(g, p.position(n));
        for (const auto& r : spec.regions)
            if (r.U && !r.solid.value_or(false) && r.contains(centre)) p.setVelocity(n, *r.U);
    }
    s.particlesNote = s.particleVelocityInterpolated
                          ? ", velocity interpolated from the grid"
                          : ", velocity of the condition at each particle";
    s.particlesAreTheFluid = true;
    s.particles = std::move(p);
    return s;
}

SolverApplication describePic3d() {
    SolverApplication a;
    a.name = "pic3d";
    a.dictionary = pic3dDictSchema;
    a.regionKeys = {"seedParticles", "solid"};
    a.startState = [](const Case& c, const SetFieldsSpec& spec, Spectral* spectral) {
        return pic3dStartState(spec, c.grid(), c.physics().rho, readParticleSeeding(c), spectral);
    };
    a.startStateReadsDictionary = true;
    a.staggeredVelocity = true;
    a.affineKernel = [](const Case& c) {
        return *kernelTypeFromName(c.read(pic3dDictSchema(), true).get<std::string>("kernel"));
    };
    return a;
}

} // namespace fieldkit
