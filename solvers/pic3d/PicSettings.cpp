#include "PicSettings.hpp"

#include "particles/Seeding.hpp"

namespace fieldkit::pic3d {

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
    s.optional<int>("diagnosticsInterval", 1,
                    "steps between rows of postProcessing/diagnostics.csv", atLeast(1));
    return s;
}

Settings readSettings(const Case& c) {
    const Dictionary d = c.read(pic3dDictSchema(), true);
    Settings s;
    s.transfer = *transferSchemeFromName(d.get<std::string>("transfer"));
    s.flipRatio = d.get<double>("flipRatio");
    s.kernel = *kernelTypeFromName(d.get<std::string>("kernel"));
    s.particlesPerCell = d.get<int>("particlesPerCell");
    if (!seedingLattice(c.grid(), s.particlesPerCell))
        throw d.error("particlesPerCell",
                      "a cube number (1, 8, 27, ...), or a square (4, 9, ...) on a 2D grid");
    s.seed = std::uint64_t(d.get<int>("seed"));
    const std::string advection = d.get<std::string>("advection");
    s.advection = advection == "euler" ? AdvectionScheme::forwardEuler
                  : advection == "rk2" ? AdvectionScheme::rk2
                                       : AdvectionScheme::rk3;
    const std::string projection = d.get<std::string>("projection");
    s.projection = projection == "spectral"            ? Projection::spectral
                   : projection == "centralDifference" ? Projection::centralDifference
                                                       : Projection::none;
    s.diagnosticsInterval = d.get<int>("diagnosticsInterval");
    if (s.projection != Projection::none && !c.grid().fullyPeriodic())
        throw d.error("projection",
                      "none on a box with walls (the FFT projection needs every face periodic)");
    return s;
}

} // namespace fieldkit::pic3d
