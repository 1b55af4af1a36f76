#pragma once
// What lbm3d reads from the case besides the fields: lbm3dDict, the units (τ from deltaT, or
// deltaT from τ), the faces in lattice units, and the checks that need several dictionaries.
#include <optional>

#include "case/Case.hpp"
#include "lbm/BoundaryLinks.hpp"
#include "lbm/LatticeBoltzmann.hpp"
#include "lbm/Units.hpp"

namespace fieldkit::lbm3d {

struct Setup {
    lbm::Units units = lbm::Units::fromTimeStep(1, 1, 1, 1); // replaced by readSetup
    lbm::LbmSettings lattice;
    lbm::LatticeFaces faces;
    ControlSettings control; // controlDict, with the step actually taken
    bool tauGiven = false;
    bool streamingByDefault = false; // lbm3dDict does not set streaming (the log says the default)
    int diagnosticsInterval = 100;
    std::optional<double> referenceVelocity, referenceArea;
    bool writeStress = false;
    bool consistentStart = true;        // lbm3dDict.initialisation: f_eq plus the strain's f_neq
    bool interpolatedObstacles = false; // obstacleBoundary bouzidi
    Vec3 dragDirection = Vec3::UnitX(); // the direction of the drag in Cd
};

Setup readSetup(const Case& c);

// The largest lattice Mach number of the initial velocity and the moving faces; an InputError
// above 0.3, a warning line (returned) above 0.1.
struct MachCheck {
    double mach = 0;
    std::optional<std::string> warning;
};
MachCheck checkMach(const Case& c, const Setup& s, double fastestInitialSpeed);

} // namespace fieldkit::lbm3d
