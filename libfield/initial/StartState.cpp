#include "initial/StartState.hpp"

#include <stdexcept>

#include "core/Loop.hpp"
#include "initial/PoissonPressure.hpp"
#include "initial/RandomSolenoidal.hpp"
#include "initial/VortexRings.hpp"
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

StartState makeSharedStartState(const SetFieldsSpec& spec, const Grid& grid, double rho,
                                Spectral* spectral, VectorField* conditionU) {
    const InitialCondition& ic = spec.initial;
    StartState s;
    s.U = conditionVelocity(ic, grid, spectral);

    s.pressure = pressureKind(ic.type, grid);
    s.p = ScalarField(grid, 1, 0, "p");
    if (s.pressure == PressureKind::analytic) {
        const PressureFunction p = analyticPressure(ic, grid, rho);
        parallelFor(grid.global(),
                    [&](int i, int j, int k) { s.p(i, j, k) = p(grid.cellCentre(i, j, k)); });
    } else if (s.pressure == PressureKind::poisson) {
        poissonPressure(needSpectral(spectral, ic.type), s.U, rho, s.p);
    }

    if (conditionU) *conditionU = s.U;
    applyRegionVelocity(spec.regions, s.U);
    return s;
}

void addObstacles(StartState& s, const std::vector<Region>& regions, const Grid& grid) {
    s.solid = solidMask(regions, grid);
    s.solidDistance = solidDistance(regions, grid);
    const auto solid = s.solid->view();
    auto u = s.U.view();
    parallelFor(grid.global(), [&](int i, int j, int k) {
        if (solid(i, j, k))
            for (int c = 0; c < 3; ++c) u(i, j, k, c) = 0;
    });
}

} // namespace fieldkit
