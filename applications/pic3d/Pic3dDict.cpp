#include "Pic3dCase.hpp"

namespace fieldkit {

DictionarySchema pic3dDictSchema() {
    DictionarySchema s("pic3dDict", "system/pic3dDict", "the particle-grid solver");
    s.choice("transfer", {"pic", "flip", "blend", "apic"}, "apic",
             "particle-grid transfer (METHODS 2)");
    s.optional<double>("flipRatio", 0.97, "alpha of the blend: alpha FLIP + (1 - alpha) PIC",
                       inRange(0, 1));
    s.choice("kernel", {"linear", "quadratic", "cubic"}, "quadratic",
             "B-spline transfer kernel (METHODS 1)");
    s.optional<int>(
        "particlesPerCell", 8,
        "particles seeded per cell on a jittered regular lattice (a cube, or a square in 2D)",
        atLeast(1));
    s.optional<int>("seed", 1, "random seed of the seeding jitter", atLeast(0));
    s.choice("advection", {"euler", "rk2", "rk3"}, "rk2",
             "particle advection: euler with v_p, rk2/rk3 through the grid velocity");
    s.choice("projection", {"spectral", "centralDifference", "none"}, "spectral",
             "pressure projection (none: no pressure step)");
    s.choice("splitting", {"firstOrder", "reflection"}, "firstOrder",
             "the step: firstOrder (METHODS 2, one projection) or reflection (METHODS 2a, "
             "advection-reflection, second order in deltaT, two projections)");
    s.choice("pressureSolver", {"auto", "spectral", "cosine", "multigrid"}, "auto",
             "the pressure solve (METHODS 3a): spectral on a periodic box, cosine on a closed "
             "box full of fluid (both exact, FFTW), multigrid (hypre's PCG + PFMG) anywhere, "
             "obstacles included; auto picks the first that applies");
    s.optional<double>("pressureTolerance", 1e-8,
                       "multigrid: the relative residual |b - L p| / |b| at which a solve stops",
                       positive());
    s.optional<int>("pressureMaxIterations", 200,
                    "multigrid: the iterations after which a solve short of pressureTolerance "
                    "stops the run",
                    atLeast(1));
    s.optional<int>("diagnosticsInterval", 1,
                    "steps between rows of postProcessing/diagnostics.csv", atLeast(1));
    return s;
}

} // namespace fieldkit
