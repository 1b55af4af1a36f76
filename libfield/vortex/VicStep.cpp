#include "vortex/VicStep.hpp"

#include "parallel/Halo.hpp"
#include "parallel/ParticleMigration.hpp"
#include "vortex/Pse.hpp"
#include "vortex/VortexTransfer.hpp"

namespace fieldkit::vortex {

namespace {

SpectralFilter dealiasOnly(const Settings& settings) { return {settings.dealias, 0.0, 0.0}; }

// A field as this rank's particles sample it: the field itself on one rank, on a slab of a
// parallel run a copy with vicGhostPlanes() ghost planes (collective).
SampledField sampled(const Field<double>& f, const Spectral& spectral) {
    return SampledField(f, vicGhostPlanes(), spectral.slabs(), spectral.communicator());
}

// Positions wrapped into the box, then (parallel) each particle to its slab's rank.
void relocate(ParticleSet& p, const Spectral& spectral) {
    p.wrapPeriodic(spectral.grid());
    parallel::migrateParticles(p, spectral.slabs(), spectral.communicator());
}

// dα/dt = ∇u α (classical stretching) from samples of ∇u at the particles.
void stretchingRate(const VelocitySamples& smp, const PointArrays& alpha, PointArrays& rate) {
    const std::size_t n = alpha[0].size();
    for (auto& r : rate) r.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t q = 0; q < n; ++q)
        for (int i = 0; i < 3; ++i) {
            double sum = 0.0;
            for (int j = 0; j < 3; ++j)
                sum += smp.grad[std::size_t(3 * i + j)][q] * alpha[std::size_t(j)][q];
            rate[std::size_t(i)][q] = sum;
        }
}

// out = base + dt Σ_j coefficient_j k_j over the stages j < count.
void combine(const PointArrays& base, const std::array<PointArrays, 4>& k,
             const double* coefficient, int count, double dt, PointArrays& out) {
    const std::size_t n = base[0].size();
    for (int c = 0; c < 3; ++c) {
        out[std::size_t(c)].resize(n);
        const double* b = base[std::size_t(c)].data();
        double* o = out[std::size_t(c)].data();
#pragma omp parallel for schedule(static)
        for (std::size_t q = 0; q < n; ++q) {
            double sum = 0.0;
            for (int j = 0; j < count; ++j)
                sum += coefficient[j] * k[std::size_t(j)][std::size_t(c)][q];
            o[q] = b[q] + dt * sum;
        }
    }
}

} // namespace

void solveParticles(VicState& s, Spectral& spectral, const Settings& settings) {
    spreadVorticity(s.particles, spectral.slabs(), spectral.communicator(), s.spread);
    spectral.velocityFromVorticity(s.spread, dealiasOnly(settings), settings.meanVelocity, s.U,
                                   s.gradU);
    vorticityFromGradient(s.gradU, s.omega);
    sampleVector(sampled(s.U, spectral), InterpolationKernel::m4prime, s.particles.x,
                 s.particles.v);
}

void particlesFromVorticity(VicState& s, Spectral& spectral, const Settings& settings,
                            VectorField omegaGrid, double rho, double nu, double tau) {
    spectral.project(omegaGrid, {settings.dealias, nu, tau}, Vec3::Zero());
    particlesOnGrid(omegaGrid, s.U, rho, s.particles); // v_p is set again by the solve
    s.timeSinceRemesh = 0;
    solveParticles(s, spectral, settings);
}

void vicStep(VicState& s, Spectral& spectral, const Settings& settings, double nu, double rho,
             double dt, bool remesh) {
    const ButcherTableau t = butcherTableau(settings.timeScheme);
    ParticleSet& p = s.particles;
    std::array<PointArrays, 4> kx, ka; // stage rates of x_p and α_p
    ParticleSet stage;
    stage.enableCirculation();
    VelocitySamples smp;
    const bool pse = settings.diffusion == Diffusion::pse && nu > 0;
    for (int st = 0; st < t.stages; ++st) {
        const ParticleSet* at = &p;
        if (st > 0) { // the stage's particles, spread and solved for their own velocity
            combine(p.x, kx, t.a[st], st, dt, stage.x);
            combine(p.alpha, ka, t.a[st], st, dt, stage.alpha);
            stage.mass.resize(p.size());
            spreadVorticity(stage, spectral.slabs(), spectral.communicator(), s.spread);
            spectral.velocityFromVorticity(s.spread, dealiasOnly(settings), settings.meanVelocity,
                                           s.U, s.gradU);
            at = &stage;
        }
        sampleVelocityAndGradient(sampled(s.U, spectral), sampled(s.gradU, spectral), at->x, smp);
        kx[std::size_t(st)] = smp.u;
        stretchingRate(smp, at->alpha, ka[std::size_t(st)]);
        if (pse)
            addPseRate(at->x, at->alpha, spectral.grid(), nu, spectral.slabs(),
                       spectral.communicator(), ka[std::size_t(st)]);
    }
    combine(PointArrays(p.x), kx, t.b, t.stages, dt, p.x);
    combine(PointArrays(p.alpha), ka, t.b, t.stages, dt, p.alpha);
    relocate(p, spectral);
    s.timeSinceRemesh += dt;
    if (remesh) {
        spreadVorticity(p, spectral.slabs(), spectral.communicator(), s.spread);
        const double diffusionNu = settings.diffusion == Diffusion::spectral ? nu : 0.0;
        particlesFromVorticity(s, spectral, settings, s.spread, rho, diffusionNu,
                               s.timeSinceRemesh);
    } else {
        solveParticles(s, spectral, settings);
    }
}

} // namespace fieldkit::vortex
