#include "Lbm3dCase.hpp"
#include "core/Loop.hpp"

namespace fieldkit {

StartState lbm3dStartState(const SetFieldsSpec& spec, const Grid& grid, double rho,
                           Spectral* spectral) {
    StartState s = makeSharedStartState(spec, grid, rho, spectral);
    s.solid = solidMask(spec.regions, grid);
    s.solidDistance = solidDistance(spec.regions, grid);
    const auto solid = s.solid->view();
    auto u = s.U.view();
    parallelFor(grid.global(), [&](int i, int j, int k) {
        if (solid(i, j, k))
            for (int c = 0; c < 3; ++c) u(i, j, k, c) = 0;
    });
    return s;
}

SolverApplication describeLbm3d() {
    SolverApplication a;
    a.name = "lbm3d";
    a.dictionary = lbm3dDictSchema;
    a.regionKeys = {"solid"};
    a.startState = [](const Case& c, const SetFieldsSpec& spec, Spectral* spectral) {
        return lbm3dStartState(spec, c.grid(), c.physics().rho, spectral);
    };
    return a;
}

} // namespace fieldkit
