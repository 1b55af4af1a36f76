#include "Vortex3dCase.hpp"
#include "core/Loop.hpp"
#include "diagnostics/Diagnostics.hpp"

namespace fieldkit {

namespace {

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

StartState vortex3dStartState(const SetFieldsSpec& spec, const Grid& grid, double rho,
                              Spectral* spectral) {
    StartState s = makeSharedStartState(spec, grid, rho, spectral);
    s.omega = VectorField(grid, 3, 0, "omega");
    vorticityOf(s.U, *s.omega, spectral);
    s.particles = vortexParticles(grid, s.U, *s.omega, rho);
    s.particlesNote = " at the cell centres, alpha = omega dV";
    return s;
}

SolverApplication describeVortex3d() {
    SolverApplication a;
    a.name = "vortex3d";
    a.dictionary = vortex3dDictSchema;
    a.vorticityIsState = true;
    a.startState = [](const Case& c, const SetFieldsSpec& spec, Spectral* spectral) {
        return vortex3dStartState(spec, c.grid(), c.physics().rho, spectral);
    };
    return a;
}

} // namespace fieldkit
