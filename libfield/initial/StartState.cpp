#include "initial/StartState.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/Loop.hpp"
#include "diagnostics/Diagnostics.hpp"
#include "initial/PoissonPressure.hpp"
#include "initial/RandomSolenoidal.hpp"
#include "initial/VortexRings.hpp"
#include "particles/Interpolation.hpp"
#include "particles/Seeding.hpp"
#include "spectral/Spectral.hpp"

namespace fieldkit {

namespace {

template <class F>
void sampleVector(VectorField& f, F&& value) {
    const Grid& g = f.grid();
    auto v = f.view();
    parallelFor(f.interior(), [&](int i, int j, int k) {
        const Vec3 u = value(g.cellCentre(i, j, k));
        for (int c = 0; c < 3; ++c) v(i, j, k, c) = u[c];
    });
}

Spectral& needSpectral(Spectral* spectral, InitialType type) {
    if (!spectral)
        throw std::invalid_argument(std::string(toString(type)) + " needs a periodic box's FFT");
    return *spectral;
}

// The centre of the cell holding x (particles are inside the box).
Vec3 cellCentreOf(const Grid& g, const Vec3& x) {
    Index3 c;
    for (int a = 0; a < 3; ++a)
        c[a] =
            std::clamp(int(std::floor((x[a] - g.origin()[a]) / g.spacing(a))), 0, g.cells(a) - 1);
    return g.cellCentre(c[0], c[1], c[2]);
}

ParticleSet pic3dParticles(const SetFieldsSpec& spec, const Grid& g, double rho,
                           const ParticleSeeding& seeding, const VectorField& conditionU,
                           bool& interpolated) {
    ParticleSet p =
        seedParticles(g, seeding.particlesPerCell, seeding.seed, rho, [&](const Vec3& centre) {
            return seededAt(centre, spec.seedParticles, spec.regions);
        });
    interpolated = !isPointwise(spec.initial.type);
    if (interpolated) {
        interpolate(conditionU, seeding.kernel, p.x, p.v);
    } else {
        const VelocityFunction u = analyticVelocity(spec.initial, g);
        for (std::size_t n = 0; n < p.size(); ++n) p.setVelocity(n, u(p.position(n)));
    }
    for (std::size_t n = 0; n < p.size(); ++n) {
        const Vec3 centre = cellCentreOf(g, p.position(n));
        for (const auto& r : spec.regions)
            if (r.U && r.contains(centre)) p.setVelocity(n, *r.U);
    }
    return p;
}

// One particle per cell centre carrying the cell's circulation alpha = ω ΔV.
ParticleSet vortexParticles(const Grid& g, const VectorField& U, const VectorField& omega,
                            double rho) {
    ParticleSet p;
    p.enableCirculation();
    p.reserve(std::size_t(g.cellCount()));
    const double dV = g.cellVolume();
    loopSerial(g.global(), [&](int i, int j, int k) {
        p.push_back(g.cellCentre(i, j, k), Vec3(U(i, j, k, 0), U(i, j, k, 1), U(i, j, k, 2)),
                    rho * dV);
        for (int c = 0; c < 3; ++c) p.alpha[std::size_t(c)].back() = omega(i, j, k, c) * dV;
    });
    return p;
}

} // namespace

VectorField conditionVelocity(const InitialCondition& ic, const Grid& grid, Spectral* spectral,
                              VectorField* omega) {
    VectorField U(grid, 3, 0, "U");
    switch (ic.type) {
    case InitialType::vortexRing: {
        VectorField w(grid, 3, 0, "omega");
        ringFlow(ic.rings, needSpectral(spectral, ic.type), U, w);
        if (omega) *omega = std::move(w);
        break;
    }
    case InitialType::randomSolenoidal:
        U = randomSolenoidalVelocity(ic, needSpectral(spectral, ic.type));
        break;
    default: sampleVector(U, analyticVelocity(ic, grid));
    }
    return U;
}

StartState makeStartState(const SetFieldsSpec& spec, const Grid& grid,
                          const std::string& application, double rho,
                          const ParticleSeeding& seeding, Spectral* spectral) {
    const InitialCondition& ic = spec.initial;
    StartState s;
    const VectorField conditionU = conditionVelocity(ic, grid, spectral);

    s.pressure = pressureKind(ic.type, grid);
    s.p = ScalarField(grid, 1, 0, "p");
    if (s.pressure == PressureKind::analytic) {
        const PressureFunction p = analyticPressure(ic, grid, rho);
        parallelFor(grid.global(),
                    [&](int i, int j, int k) { s.p(i, j, k) = p(grid.cellCentre(i, j, k)); });
    } else if (s.pressure == PressureKind::poisson) {
        poissonPressure(needSpectral(spectral, ic.type), conditionU, rho, s.p);
    }

    s.U = conditionU;
    applyRegionVelocity(spec.regions, s.U);

    if (application == "lbm3d") {
        s.solid = solidMask(spec.regions, grid);
        s.solidDistance = solidDistance(spec.regions, grid);
        const auto solid = s.solid->view();
        auto u = s.U.view();
        parallelFor(grid.global(), [&](int i, int j, int k) {
            if (solid(i, j, k))
                for (int c = 0; c < 3; ++c) u(i, j, k, c) = 0;
        });
    } else if (application == "vortex3d") {
        s.omega = VectorField(grid, 3, 0, "omega");
        vorticityOf(s.U, *s.omega, spectral);
        s.particles = vortexParticles(grid, s.U, *s.omega, rho);
    } else if (application == "pic3d") {
        s.particles =
            pic3dParticles(spec, grid, rho, seeding, conditionU, s.particleVelocityInterpolated);
    } else {
        throw std::invalid_argument("makeStartState: unknown application '" + application + "'");
    }
    return s;
}

} // namespace fieldkit
