#include "vortex/VicStep.hpp"

#include "parallel/Halo.hpp"
#include "parallel/ParticleMigration.hpp"
#include "vortex/Pse.hpp"
#include "vortex/VortexTransfer.hpp"

namespace fieldkit::vortex {

namespace {

SpectralFilter dealiasOnly(const Settings& settings) { return {settings.dealias, 0.0, 0.0}; }

// The particle-grid transfers of the run: on the whole grid, or on this rank's slab of a
// parallel run (spectral made on slabs), through ghost planes (vicGhostPlanes()), with the
// particles handed to the rank of their slab after each step and a particle halo for PSE.
// Every call is collective there.
class Transfers {
public:
    explicit Transfers(const Spectral& spectral)
        : spectral_(spectral), grid_(spectral.grid()),
          slabs_(spectral.communicator().isParallel() ? &spectral.slabs() : nullptr),
          comm_(&spectral.communicator()) {}

    void spread(const ParticleSet& p, VectorField& omega) const {
        spreadVorticity(p, spectral_.slabs(), *comm_, omega);
    }
    void sampleVelocity(const VectorField& u, const PointArrays& x, PointArrays& v) const {
        if (!slabs_) return sampleVector(u, InterpolationKernel::m4prime, x, v);
        sampleVectorOnSlab(ghosted(u), InterpolationKernel::m4prime, x, v);
    }
    void sampleVelocityAndGradient(const VectorField& u, const GradientField& gradU,
                                   const PointArrays& x, VelocitySamples& out) const {
        if (!slabs_) return vortex::sampleVelocityAndGradient(u, gradU, x, out);
        sampleVelocityAndGradientOnSlab(ghosted(u), ghosted(gradU), x, out);
    }
    // Positions wrapped into the box, then (parallel) each particle to its slab's rank.
    void relocate(ParticleSet& p) const {
        p.wrapPeriodic(grid_);
        if (slabs_) parallel::migrateParticles(p, *slabs_, *comm_);
    }
    // PSE diffusion rates; on slabs with the halo of the other ranks' particles.
    void addPse(const PointArrays& x, const PointArrays& alpha, double nu,
                PointArrays& rate) const {
        if (!slabs_) return addPseRate(x, alpha, grid_, nu, rate);
        addPseRateOnSlab(x, alpha, grid_, nu, *slabs_, *comm_, rate);
    }

private:
    Field<double> ghosted(const Field<double>& f) const {
        return parallel::withGhosts(f, vicGhostPlanes(), *slabs_, *comm_);
    }
    const Spectral& spectral_;
    Grid grid_;
    const parallel::SlabDecomposition* slabs_;
    const parallel::Communicator* comm_;
};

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
    const Transfers transfers(spectral);
    transfers.spread(s.particles, s.spread);
    spectral.velocityFromVorticity(s.spread, dealiasOnly(settings), settings.meanVelocity, s.U,
                                   s.gradU);
    vorticityFromGradient(s.gradU, s.omega);
    transfers.sampleVelocity(s.U, s.particles.x, s.particles.v);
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
    const Transfers transfers(spectral);
    for (int st = 0; st < t.stages; ++st) {
        const ParticleSet* at = &p;
        if (st > 0) { // the stage's particles, spread and solved for their own velocity
            combine(p.x, kx, t.a[st], st, dt, stage.x);
            combine(p.alpha, ka, t.a[st], st, dt, stage.alpha);
            stage.mass.resize(p.size());
            transfers.spread(stage, s.spread);
            spectral.velocityFromVorticity(s.spread, dealiasOnly(settings), settings.meanVelocity,
                                           s.U, s.gradU);
            at = &stage;
        }
        transfers.sampleVelocityAndGradient(s.U, s.gradU, at->x, smp);
        kx[std::size_t(st)] = smp.u;
        stretchingRate(smp, at->alpha, ka[std::size_t(st)]);
        if (pse) transfers.addPse(at->x, at->alpha, nu, ka[std::size_t(st)]);
    }
    combine(PointArrays(p.x), kx, t.b, t.stages, dt, p.x);
    combine(PointArrays(p.alpha), ka, t.b, t.stages, dt, p.alpha);
    transfers.relocate(p);
    s.timeSinceRemesh += dt;
    if (remesh) {
        transfers.spread(p, s.spread);
        const double diffusionNu = settings.diffusion == Diffusion::spectral ? nu : 0.0;
        particlesFromVorticity(s, spectral, settings, s.spread, rho, diffusionNu,
                               s.timeSinceRemesh);
    } else {
        solveParticles(s, spectral, settings);
    }
}

} // namespace fieldkit::vortex
