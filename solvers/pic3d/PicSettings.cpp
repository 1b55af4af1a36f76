#include "PicSettings.hpp"

#include "particles/Seeding.hpp"
#include "pressure/StaggeredFields.hpp"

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
    const std::string solver = d.get<std::string>("pressureSolver");
    if (solver == "spectral") s.pressureSolver = pressure::PoissonMethod::spectral;
    if (solver == "cosine") s.pressureSolver = pressure::PoissonMethod::cosine;
    if (solver == "multigrid") s.pressureSolver = pressure::PoissonMethod::multigrid;
    s.pressureControls.tolerance = d.get<double>("pressureTolerance");
    s.pressureControls.maxIterations = d.get<int>("pressureMaxIterations");
    s.wallSlip = c.physics().nu > 0 ? WallSlip::noSlip : WallSlip::free;
    if (!c.grid().fullyPeriodic() && c.physics().nu > 0) {
        // The explicit viscous step with walls (pressure/StaggeredFields.hpp), checked before
        // anything is read or written.
        s.viscousLimit = pressure::explicitViscousLimit(c.grid(), c.physics().nu);
        if (!c.control().maxCo && c.control().deltaT > *s.viscousLimit)
            throw c.controlDict().error(
                "deltaT", "a step within the explicit viscous limit dx^2 / (2 d nu) = " +
                              std::to_string(*s.viscousLimit) +
                              " (pic3d's viscosity with walls is explicit)");
    }
    // Inlets and outlets need particles seeded and removed at the faces (not yet built).
    for (int f = 0; f < 6; ++f) {
        const BoundaryKind kind = c.grid().face(Face(f)).kind;
        if (kind == BoundaryKind::inlet || kind == BoundaryKind::outlet)
            throw c.meshDict().error(std::string("boundary.") + faceNames[std::size_t(f)],
                                     "periodic, wall or movingWall for pic3d (inlets and "
                                     "outlets are not yet supported by pic3d; lbm3d takes them)");
    }
    return s;
}

} // namespace fieldkit::pic3d
