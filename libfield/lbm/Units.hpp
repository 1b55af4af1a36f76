#pragma once
// Physical and lattice units (METHODS §4: dx = dt = 1, c_s² = 1/3 on the lattice). Everything in
// files is physical; the solver converts at its edges only. ρ0 (physicalProperties rho) is the
// lattice density 1, and the lattice pressure is p = c_s² (ρ − 1).
#include <array>

#include "core/Vec3.hpp"

namespace fieldkit::lbm {

class Units {
public:
    // τ = ½ + 3 ν Δt / Δx² from the step.
    static Units fromTimeStep(double nu, double dx, double dt, double rho0);
    // Δt = (τ − ½) Δx² / (3 ν) from the relaxation time.
    static Units fromTau(double nu, double dx, double tau, double rho0);

    double dx() const { return dx_; }
    double dt() const { return dt_; }
    double rho0() const { return rho0_; }
    double tau() const { return 0.5 + nuLattice_ / (1.0 / 3.0); }
    double nuLattice() const { return nuLattice_; }

    double velocityToLattice(double u) const { return u * dt_ / dx_; }
    std::array<double, 3> velocityToLattice(const Vec3& u) const {
        return {velocityToLattice(u[0]), velocityToLattice(u[1]), velocityToLattice(u[2])};
    }
    double velocityToPhysical(double u) const { return u * dx_ / dt_; }
    std::array<double, 3> accelerationToLattice(const Vec3& g) const {
        const double s = dt_ * dt_ / dx_;
        return {g[0] * s, g[1] * s, g[2] * s};
    }
    // ρ = 1 + p/c_s² with p in lattice units.
    double densityFromPressure(double p) const {
        return 1.0 + 3.0 * p / (rho0_ * (dx_ / dt_) * (dx_ / dt_));
    }
    // Its inverse for a physical density: p = (ρ − ρ0) c_s² with c_s² = (Δx/Δt)²/3 (physical).
    double pressureFromDensity(double rho) const {
        return (rho - rho0_) * (dx_ / dt_) * (dx_ / dt_) / 3.0;
    }
    double densityToLattice(double rho) const { return rho / rho0_; }
    double densityToPhysical(double rho) const { return rho * rho0_; }
    double stressToPhysical(double s) const { return s * rho0_ * (dx_ / dt_) * (dx_ / dt_); }
    // A force (mass · length / time²) from lattice units: ρ0 dx³ · dx/dt².
    Vec3 forceToPhysical(const Vec3& f) const {
        return f * (rho0_ * dx_ * dx_ * dx_ * dx_ / (dt_ * dt_));
    }
    // The lattice Mach number |u|/c_s of a physical velocity.
    double mach(double speed) const;

private:
    Units(double dx, double dt, double nuLattice, double rho0)
        : dx_(dx), dt_(dt), nuLattice_(nuLattice), rho0_(rho0) {}
    double dx_, dt_, nuLattice_, rho0_;
};

} // namespace fieldkit::lbm
