#include "lbm/Units.hpp"

#include <cmath>

namespace fieldkit::lbm {

Units Units::fromTimeStep(double nu, double dx, double dt, double rho0) {
    return Units(dx, dt, nu * dt / (dx * dx), rho0);
}

Units Units::fromTau(double nu, double dx, double tau, double rho0) {
    const double nuLattice = (tau - 0.5) / 3.0;
    return Units(dx, nuLattice * dx * dx / nu, nuLattice, rho0);
}

double Units::mach(double speed) const { return velocityToLattice(speed) * std::sqrt(3.0); }

} // namespace fieldkit::lbm
