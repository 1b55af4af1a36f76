#include "Vortex3dCase.hpp"

namespace fieldkit {

DictionarySchema vortex3dDictSchema() {
    DictionarySchema s("vortex3dDict", "system/vortex3dDict",
                       "the vortex-in-cell and covector solver (METHODS 5)");
    s.choice("method", {"vic", "covector"}, "vic",
             "vic: vortex particles carrying alpha = omega dV; covector: the velocity 1-form "
             "transported by the backward flow map, then projected");
    s.choice("diffusion", {"spectral", "pse", "none"}, "spectral",
             "viscosity: the exact factor exp(-nu k^2 dt) on the grid, particle strength "
             "exchange (vic only), or none (inviscid)");
    s.choice("timeScheme", {"rk2", "rk3", "rk4"}, "rk3",
             "Runge-Kutta scheme: of the particles (vic) or of the backward trace (covector)");
    s.optional<int>("remeshInterval", 1, "vic: steps between remeshings onto the grid", atLeast(1));
    s.optional<double>("lagrangianCfl", 0.5, "largest deltaT * max|grad u| (row-sum norm)",
                       positive());
    s.choice("interpolation", {"m4prime", "lagrange4", "lagrange6"}, "lagrange6",
             "covector: kernel sampling u along the backward trace (M4', cubic or quintic "
             "Lagrange)");
    s.choice("dealiasing", {"twoThirds", "none"}, "twoThirds",
             "products on the grid: 2/3 rule (modes with 3|m| >= n zeroed) or none");
    s.optional<Vec3>("meanVelocity", Vec3::Zero(), "the mean flow (k = 0 mode of U)");
    s.optional<int>("diagnosticsInterval", 1,
                    "steps between rows of postProcessing/diagnostics.csv", atLeast(1));
    return s;
}

} // namespace fieldkit
