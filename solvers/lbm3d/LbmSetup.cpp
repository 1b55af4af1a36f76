#include "LbmSetup.hpp"

#include <cmath>
#include <sstream>

#include "applications/lbm3d/Lbm3dCase.hpp"

namespace fieldkit::lbm3d {

namespace {

lbm::LatticeFaces latticeFaces(const Grid& g, const lbm::Units& units) {
    lbm::LatticeFaces faces{};
    for (int f = 0; f < 6; ++f) {
        const FaceCondition& fc = g.face(Face(f));
        faces[std::size_t(f)].kind = fc.kind;
        faces[std::size_t(f)].velocity = units.velocityToLattice(fc.velocity);
        faces[std::size_t(f)].density = units.densityFromPressure(fc.pressure);
    }
    return faces;
}

// Drag along the inflow, else along the body force, else along x.
Vec3 dragDirection(const Grid& g, const Vec3& acceleration) {
    for (int f = 0; f < 6; ++f)
        if (g.face(Face(f)).kind == BoundaryKind::inlet && g.face(Face(f)).velocity.norm() > 0)
            return g.face(Face(f)).velocity.normalized();
    if (acceleration.norm() > 0) return acceleration.normalized();
    return Vec3::UnitX();
}

} // namespace

Setup readSetup(const Case& c) {
    const Dictionary d = c.read(lbm3dDictSchema(), true);
    const Grid& g = c.grid();
    const PhysicalProperties& phys = c.physics();
    Setup s;
    s.control = c.control();

    if (c.control().maxCo)
        throw c.controlDict().error(
            "maxCo", "no maxCo: lbm3d takes the fixed step deltaT (or lbm3dDict tau)");
    const Vec3 h = g.spacing();
    if (std::abs(h[1] - h[0]) > 1e-12 * h[0] || std::abs(h[2] - h[0]) > 1e-12 * h[0])
        throw c.meshDict().error("length", "a box with the same cell size on every axis (the "
                                           "lattice is cubic); length / cells differ per axis");
    const auto physical = c.dir() / "constant" / "physicalProperties";
    // A missing file would read as nu = 0 (the inviscid solvers' default): say what is missing.
    if (!std::filesystem::exists(physical))
        throw InputError(physical.string() +
                         ": not found; lbm3d needs the fluid's viscosity there (nu = ..., > 0)");
    if (!(phys.nu > 0))
        throw InputError(physical.string() +
                         ": key 'nu': value 0 gives tau = 0.5; expected nu > 0 (lbm3d needs "
                         "tau = 1/2 + 3 nu deltaT/dx^2 > 1/2)");
    if (d.isSet("tau")) {
        s.tauGiven = true;
        s.units = lbm::Units::fromTau(phys.nu, h[0], d.get<double>("tau"), phys.rho);
        s.control.deltaT = s.units.dt();
    } else {
        s.units = lbm::Units::fromTimeStep(phys.nu, h[0], c.control().deltaT, phys.rho);
    }
    if (!(s.units.tau() > 0.5))
        throw c.controlDict().error("deltaT", "a step giving tau > 1/2 (tau = 1/2 + 3 nu deltaT / "
                                              "dx^2 is at the stability limit)");

    const std::string lattice = d.get<std::string>("lattice");
    s.lattice.lattice = lattice == "D3Q27" ? lbm::LatticeType::D3Q27 : lbm::LatticeType::D3Q19;
    const std::string collision = d.get<std::string>("collision");
    s.lattice.collision = collision == "bgk"           ? lbm::CollisionModel::bgk
                          : collision == "trt"         ? lbm::CollisionModel::trt
                          : collision == "regularized" ? lbm::CollisionModel::regularized
                                                       : lbm::CollisionModel::none;
    s.lattice.relaxation = lbm::Relaxation::fromTau(s.units.tau(), d.get<double>("trtMagic"));
    s.lattice.g = s.units.accelerationToLattice(phys.g);
    s.lattice.precision = d.get<std::string>("precision") == "float" ? lbm::Precision::float32
                                                                     : lbm::Precision::float64;
    if (s.lattice.collision == lbm::CollisionModel::none && phys.g.norm() > 0)
        throw d.error("collision", "a collision model other than none with a body force g (none "
                                   "is free streaming without forces)");
    s.lattice.streaming = d.get<std::string>("streaming") == "inPlace" ? lbm::Streaming::inPlace
                                                                       : lbm::Streaming::twoLattice;
    s.streamingByDefault = !d.isSet("streaming");

    s.faces = latticeFaces(g, s.units);
    s.diagnosticsInterval = d.get<int>("diagnosticsInterval");
    s.referenceVelocity = d.find<double>("referenceVelocity");
    s.referenceArea = d.find<double>("referenceArea");
    if (s.referenceVelocity.has_value() != s.referenceArea.has_value())
        throw d.error(s.referenceVelocity ? "referenceVelocity" : "referenceArea",
                      "referenceVelocity and referenceArea together (Cd = 2 F/(rho U^2 A))");
    s.writeStress = d.get<bool>("writeStress");
    s.consistentStart = d.get<std::string>("initialisation") == "consistent";
    s.interpolatedObstacles = d.get<std::string>("obstacleBoundary") == "bouzidi";
    s.dragDirection = dragDirection(g, phys.g);
    return s;
}

MachCheck checkMach(const Case& c, const Setup& s, double fastestInitialSpeed) {
    double speed = fastestInitialSpeed;
    std::string where = "the initial velocity";
    for (int f = 0; f < 6; ++f) {
        const FaceCondition& fc = c.grid().face(Face(f));
        if ((fc.kind == BoundaryKind::movingWall || fc.kind == BoundaryKind::inlet) &&
            fc.velocity.norm() > speed) {
            speed = fc.velocity.norm();
            where = std::string("the velocity of face ") + faceNames[std::size_t(f)];
        }
    }
    MachCheck m;
    m.mach = s.units.mach(speed);
    std::ostringstream text;
    text << "lattice Mach number " << m.mach << " of " << where;
    if (m.mach > 0.3)
        throw InputError(
            (s.tauGiven ? (c.dir() / "system/lbm3dDict").string() + ": key 'tau'"
                        : (c.dir() / "system/controlDict").string() + ": key 'deltaT'") +
            ": " + text.str() + " exceeds 0.3; expected a smaller step (lattice velocity " +
            "u dt/dx < 0.17)");
    if (m.mach > 0.1)
        m.warning = text.str() + " is above 0.1: compressibility errors of order Ma^2";
    return m;
}

} // namespace fieldkit::lbm3d
