#include "PicSettings.hpp"

#include "particles/Seeding.hpp"

namespace fieldkit::pic3d {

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
    s.splitting = d.get<std::string>("splitting") == "reflection" ? Splitting::reflection
                                                                  : Splitting::firstOrder;
    if (s.splitting == Splitting::reflection && s.projection == Projection::none)
        throw d.error("splitting", "firstOrder with projection = none (reflection reflects "
                                   "across the projection)");
    s.diagnosticsInterval = d.get<int>("diagnosticsInterval");
    if (s.projection != Projection::none && !c.grid().fullyPeriodic())
        throw d.error("projection",
                      "none on a box with walls (the FFT projection needs every face periodic)");
    return s;
}

} // namespace fieldkit::pic3d
