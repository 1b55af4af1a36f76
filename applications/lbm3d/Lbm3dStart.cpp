#include "Lbm3dCase.hpp"

namespace fieldkit {

StartState lbm3dStartState(const SetFieldsSpec& spec, const Grid& grid, double rho,
                           Spectral* spectral) {
    StartState s = makeSharedStartState(spec, grid, rho, spectral);
    addObstacles(s, spec.regions, grid);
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
