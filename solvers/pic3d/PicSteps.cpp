#include "PicSteps.hpp"

#include <algorithm>
#include <cmath>

#include "core/Loop.hpp"
#include "parallel/Halo.hpp"
#include "parallel/ParticleMigration.hpp"
#include "particles/FaceTransfer.hpp"
#include "particles/Obstacles.hpp"
#include "pressure/StaggeredFields.hpp"

namespace fieldkit::pic3d {

void advectParticles(State& s, const Settings& settings, double dt, const VectorField& through,
                     const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm) {
    if (!comm.isParallel() || settings.advection == AdvectionScheme::forwardEuler) {
        advectThroughFaces(s.particles, settings.advection, dt, through, settings.kernel,
                           settings.wallSlip);
    } else {
        const VectorField u = parallel::withGhosts(through, advectionGhostPlanes, slabs, comm);
        advectThroughFaces(s.particles, settings.advection, dt, u, settings.kernel,
                           settings.wallSlip);
    }
    s.particles.reflectAtWalls(through.grid());
    if (s.solid) keepOutOfSolids(s.particles, *s.solid);
    if (comm.isParallel()) parallel::migrateParticles(s.particles, slabs, comm); // wrapped above
}

void transferToGrid(State& s, const Settings& settings, const parallel::SlabDecomposition& slabs,
                    const parallel::Communicator& comm) {
    const bool affine = settings.transfer == TransferScheme::apic;
    if (!comm.isParallel()) {
        particleToFaces(s.particles, settings.kernel, affine, s.faceMass, s.faceVelocity,
                        settings.wallSlip);
        std::copy(s.faceVelocity.data(), s.faceVelocity.data() + s.faceVelocity.size(),
                  s.faceVelocityOld.data());
        return;
    }
    particleToFacesMomentum(s.particles, settings.kernel, affine, s.faceMass, s.faceVelocity,
                            settings.wallSlip);
    parallel::addGhostsToOwners(s.faceMass, slabs, comm);
    parallel::addGhostsToOwners(s.faceVelocity, slabs, comm);
    faceVelocityFromMomentum(s.faceMass, s.faceVelocity, s.faceVelocity);
    // FLIP and the blend read u^old across the slab faces too.
    if (settings.transfer == TransferScheme::flip || settings.transfer == TransferScheme::blend)
        parallel::fillGhosts(s.faceVelocity, slabs, comm);
    std::copy(s.faceVelocity.data(), s.faceVelocity.data() + s.faceVelocity.size(),
              s.faceVelocityOld.data());
}

void applyForces(State& s, const PhysicalProperties& physics, Spectral* spectral,
                 const pressure::PressureDomain* walls, double dt) {
    if (physics.g.squaredNorm() > 0) {
        auto v = s.faceVelocity.view();
        const auto m = s.faceMass.view();
        const Vec3 dv = dt * physics.g;
        parallelFor(s.faceVelocity.interior(), [&](int i, int j, int k) {
            for (int c = 0; c < 3; ++c)
                if (m(i, j, k, c) > 0) v(i, j, k, c) += dv[c];
        });
    }
    if (physics.nu > 0) {
        if (spectral && walls->everyCellFluid())
            spectral->diffuse(s.faceVelocity, physics.nu, dt);
        else
            pressure::diffuseExplicitly(*walls, s.faceVelocity, physics.nu, dt);
    }
}

pressure::PoissonReport projectVelocity(State& s, const Settings& settings,
                                        const pressure::FaceProjection* projection, double rho,
                                        double dt) {
    if (settings.projection == Projection::none) return {};
    return projection->project(s.faceVelocity, s.pressure, rho, dt);
}

void transferToParticles(State& s, const Settings& settings,
                         const parallel::SlabDecomposition& slabs,
                         const parallel::Communicator& comm) {
    parallel::fillGhosts(s.faceVelocity, slabs, comm);
    facesToParticles(s.particles, settings.kernel, settings.transfer, settings.flipRatio,
                     s.faceVelocity, s.faceVelocityOld, settings.wallSlip);
}

namespace {
// out = 2 a − b over the allocated cells, ghosts included (a and b have the same layout).
void twiceMinus(const VectorField& a, const VectorField& b, VectorField& out) {
    if (out.size() != a.size()) out = VectorField(a.grid(), 3, a.ghosts(), "U2");
    const double* pa = a.data();
    const double* pb = b.data();
    double* po = out.data();
    const std::int64_t n = a.size();
#pragma omp parallel for schedule(static)
    for (std::int64_t q = 0; q < n; ++q) po[q] = 2 * pa[q] - pb[q];
}

void copyInto(const VectorField& from, VectorField& to) {
    if (to.size() != from.size())
        to = from;
    else
        std::copy(from.data(), from.data() + from.size(), to.data());
}
} // namespace

void keepStartOfStep(State& s) { copyInto(s.faceVelocity, s.startVelocity); }

void keepUnprojectedVelocity(State& s) { copyInto(s.faceVelocity, s.unprojectedVelocity); }

void reflectToParticles(State& s, const Settings& settings,
                        const parallel::SlabDecomposition& slabs,
                        const parallel::Communicator& comm) {
    // v_p⁰ for euler's second half: advection left v_p as it was, and no particle has moved
    // between ranks since it (the second half reads it in this order).
    if (settings.advection == AdvectionScheme::forwardEuler)
        s.startParticleVelocity = s.particles.v;
    VectorField reflected;
    twiceMinus(s.faceVelocity, s.unprojectedVelocity, reflected);
    parallel::fillGhosts(reflected, slabs, comm);
    facesToParticles(s.particles, settings.kernel, settings.transfer, settings.flipRatio, reflected,
                     s.faceVelocityOld, settings.wallSlip);
}

void advectSecondHalf(State& s, const Settings& settings, double dt,
                      const parallel::SlabDecomposition& slabs,
                      const parallel::Communicator& comm) {
    if (settings.advection != AdvectionScheme::forwardEuler) {
        VectorField extrapolated;
        twiceMinus(s.faceVelocity, s.startVelocity, extrapolated);
        advectParticles(s, settings, dt, extrapolated, slabs, comm);
        return;
    }
    parallel::fillGhosts(s.faceVelocity, slabs, comm);
    std::array<std::vector<double>, 3> half;
    interpolateFaces(s.faceVelocity, settings.kernel, s.particles.x, half, settings.wallSlip);
    ParticleSet& p = s.particles;
    const std::size_t n = p.size();
    for (int c = 0; c < 3; ++c) {
        double* x = p.x[std::size_t(c)].data();
        const double* uh = half[std::size_t(c)].data();
        const double* v0 = s.startParticleVelocity[std::size_t(c)].data();
#pragma omp parallel for schedule(static)
        for (std::size_t q = 0; q < n; ++q) x[q] += dt * (2 * uh[q] - v0[q]);
    }
    p.wrapPeriodic(s.faceVelocity.grid());
    p.reflectAtWalls(s.faceVelocity.grid());
    if (s.solid) keepOutOfSolids(p, *s.solid);
    if (comm.isParallel()) parallel::migrateParticles(p, slabs, comm);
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
