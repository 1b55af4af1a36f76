#include "PicSteps.hpp"

#include <algorithm>
#include <cmath>

#include "core/Loop.hpp"
#include "parallel/Halo.hpp"
#include "parallel/ParticleMigration.hpp"

namespace fieldkit::pic3d {

void advectParticles(State& s, const Settings& settings, double dt,
                     const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm) {
    if (!comm.isParallel() || settings.advection == AdvectionScheme::forwardEuler) {
        advect(s.particles, settings.advection, dt, s.gridVelocity, settings.kernel);
    } else {
        const VectorField u =
            parallel::withGhosts(s.gridVelocity, advectionGhostPlanes, slabs, comm);
        advect(s.particles, settings.advection, dt, u, settings.kernel);
    }
    if (comm.isParallel()) parallel::migrateParticles(s.particles, slabs, comm); // wrapped above
}

void transferToGrid(State& s, const Settings& settings, const parallel::SlabDecomposition& slabs,
                    const parallel::Communicator& comm) {
    const bool affine = settings.transfer == TransferScheme::apic;
    if (!comm.isParallel()) {
        particleToGrid(s.particles, settings.kernel, affine, s.gridMass, s.gridVelocity);
        std::copy(s.gridVelocity.data(), s.gridVelocity.data() + s.gridVelocity.size(),
                  s.gridVelocityOld.data());
        return;
    }
    particleToGridMomentum(s.particles, settings.kernel, affine, s.gridMass, s.gridVelocity);
    parallel::addGhostsToOwners(s.gridMass, slabs, comm);
    parallel::addGhostsToOwners(s.gridVelocity, slabs, comm);
    velocityFromMomentum(s.gridMass, s.gridVelocity, s.gridVelocity);
    // FLIP and the blend read v_i^old across the slab faces too.
    if (settings.transfer == TransferScheme::flip || settings.transfer == TransferScheme::blend)
        parallel::fillGhosts(s.gridVelocity, slabs, comm);
    std::copy(s.gridVelocity.data(), s.gridVelocity.data() + s.gridVelocity.size(),
              s.gridVelocityOld.data());
}

void applyForces(State& s, const PhysicalProperties& physics, Spectral* spectral, double dt) {
    if (physics.g.squaredNorm() > 0) {
        auto v = s.gridVelocity.view();
        const auto m = s.gridMass.view();
        const Vec3 dv = dt * physics.g;
        parallelFor(s.gridVelocity.interior(), [&](int i, int j, int k) {
            if (m(i, j, k) > 0)
                for (int c = 0; c < 3; ++c) v(i, j, k, c) += dv[c];
        });
    }
    if (physics.nu > 0) spectral->diffuse(s.gridVelocity, physics.nu, dt);
}

void projectVelocity(State& s, const Settings& settings, Spectral* spectral, double rho,
                     double dt) {
    if (settings.projection == Projection::none) return;
    const Derivative d = settings.projection == Projection::spectral
                             ? Derivative::spectral
                             : Derivative::centralDifference;
    spectral->project(s.gridVelocity, s.pressure, rho, dt, d);
}

void transferToParticles(State& s, const Settings& settings,
                         const parallel::SlabDecomposition& slabs,
                         const parallel::Communicator& comm) {
    parallel::fillGhosts(s.gridVelocity, slabs, comm);
    gridToParticle(s.particles, settings.kernel, settings.transfer, settings.flipRatio,
                   s.gridVelocity, s.gridVelocityOld);
}

namespace {
double maxParticleSpeedOverSpacing(const State& s, const Grid& g) {
    const auto& v = s.particles.v;
    const std::size_t n = s.particles.size();
    double m = 0;
#pragma omp parallel for reduction(max : m)
    for (std::size_t p = 0; p < n; ++p) {
        const double c = std::abs(v[0][p]) / g.spacing(0) + std::abs(v[1][p]) / g.spacing(1) +
                         std::abs(v[2][p]) / g.spacing(2);
        m = std::max(m, c);
    }
    return m;
}

std::optional<double> deltaTFromRate(double rate, std::optional<double> maxCo) {
    if (!maxCo || !(rate > 0)) return std::nullopt;
    return *maxCo / rate;
}
} // namespace

// The Courant number of a particle is sum_a |v_a| dt / dx_a (the 3D advective limit).
double courantNumber(const State& s, const Grid& g, double dt, const parallel::Communicator& comm) {
    return dt * comm.max(maxParticleSpeedOverSpacing(s, g));
}

std::optional<double> courantDeltaT(const State& s, const Grid& g, std::optional<double> maxCo,
                                    const parallel::Communicator& comm) {
    if (!maxCo) return std::nullopt;
    return deltaTFromRate(comm.max(maxParticleSpeedOverSpacing(s, g)), maxCo);
}

} // namespace fieldkit::pic3d
