#include "vortex/CovectorStep.hpp"

#include "core/Loop.hpp"
#include "parallel/Halo.hpp"
#include "particles/NodeBuffer.hpp"
#include "vortex/VortexTransfer.hpp"

namespace fieldkit::vortex {

void covectorDerived(CovectorState& s, VortexSpectral& spectral) {
    spectral.gradient(s.U, s.gradU);
    vorticityFromGradient(s.gradU, s.omega);
}

void centralGradient4(const VectorField& d, GradientField& grad) {
    const Grid& g = d.grid();
    const auto v = d.view();
    const auto out = grad.view();
    const Index3 n = g.cells();
    const Box cells = g.local();
    parallelFor(cells, [&](int i, int j, int k) {
        const int at[3] = {i, j, k};
        for (int e = 0; e < 3; ++e) {
            // An axis the slab does not span is read from the ghost planes, unwrapped.
            const bool whole = cells.lo[e] == 0 && cells.hi[e] == n[e] - 1;
            auto shifted = [&](int by, int c) {
                int idx[3] = {at[0], at[1], at[2]};
                idx[e] = whole ? ((idx[e] + by) % n[e] + n[e]) % n[e] : idx[e] + by;
                return v(idx[0], idx[1], idx[2], c);
            };
            const double inv = 1.0 / (12.0 * g.spacing(e));
            for (int c = 0; c < 3; ++c)
                out(i, j, k, 3 * c + e) = n[e] == 1 ? 0.0
                                                    : (-shifted(2, c) + 8.0 * shifted(1, c) -
                                                       8.0 * shifted(-1, c) + shifted(-2, c)) *
                                                          inv;
        }
    });
}

void covectorStep(CovectorState& s, VortexSpectral& spectral, const Settings& settings, double nu,
                  double dt) {
    const Grid& g = s.U.grid();
    const Box cells = g.local(); // the whole grid, or this rank's slab
    const std::size_t np = std::size_t(cells.count());
    const NodeNumbering number(g);
    const parallel::SlabDecomposition* slabs = spectral.slabs();
    const int ghosts = slabGhostPlanes(settings.interpolation);
    // Samples of a field at the back-traced points: on a slab from its ghosted copy.
    auto sample = [&](const VectorField& f, const PointArrays& x, PointArrays& values) {
        if (!slabs) return sampleVector(f, settings.interpolation, x, values);
        sampleVectorOnSlab(parallel::withGhosts(f, ghosts, *slabs, *spectral.communicator()),
                           settings.interpolation, x, values);
    };

    // 1. ū, the extrapolated midpoint velocity
    VectorField ubar(s.U);
    if (s.previousDeltaT > 0) {
        const double f = 0.5 * dt / s.previousDeltaT;
        const double* un = s.U.data();
        const double* uo = s.Uprevious.data();
        double* ub = ubar.data();
        const std::int64_t size = ubar.size();
#pragma omp parallel for schedule(static)
        for (std::int64_t q = 0; q < size; ++q) ub[q] = un[q] + f * (un[q] - uo[q]);
    }

    // 2. Φ(x): dX/ds = −ū(X) from the cell centres
    PointArrays x0;
    for (auto& a : x0) a.resize(np);
    parallelFor(cells, [&](int i, int j, int k) {
        const std::size_t q = std::size_t(number(i, j, k - cells.lo[2]));
        const Vec3 c = g.cellCentre(i, j, k);
        for (int a = 0; a < 3; ++a) x0[std::size_t(a)][q] = c[a];
    });
    const ButcherTableau t = butcherTableau(settings.timeScheme);
    std::array<PointArrays, 4> kv;
    PointArrays X;
    for (auto& a : X) a.resize(np);
    for (int st = 0; st < t.stages; ++st) {
        for (int c = 0; c < 3; ++c) {
            double* xs = X[std::size_t(c)].data();
            const double* xb = x0[std::size_t(c)].data();
#pragma omp parallel for schedule(static)
            for (std::size_t q = 0; q < np; ++q) {
                double sum = 0;
                for (int j = 0; j < st; ++j)
                    sum += t.a[st][j] * kv[std::size_t(j)][std::size_t(c)][q];
                xs[q] = xb[q] - dt * sum;
            }
        }
        sample(ubar, X, kv[std::size_t(st)]);
    }
    VectorField displacement(g, 3, 0, "d");
    for (int c = 0; c < 3; ++c) {
        double* d = displacement.component(c);
        double* xs = X[std::size_t(c)].data();
        const double* xb = x0[std::size_t(c)].data();
#pragma omp parallel for schedule(static)
        for (std::size_t q = 0; q < np; ++q) {
            double sum = 0;
            for (int j = 0; j < t.stages; ++j)
                sum += t.b[j] * kv[std::size_t(j)][std::size_t(c)][q];
            d[q] = -dt * sum;
            xs[q] = xb[q] + d[q];
        }
    }

    // 3. ∇Φ = I + ∇d;  4. u* = (∇Φ)ᵀ uⁿ(Φ)
    GradientField gradD = makeGradientField(g);
    if (slabs)
        centralGradient4(parallel::withGhosts(displacement, 2, *slabs, *spectral.communicator()),
                         gradD);
    else
        centralGradient4(displacement, gradD);
    PointArrays uAtPhi;
    sample(s.U, X, uAtPhi);
    s.Uprevious = s.U;
    s.previousDeltaT = dt;
    for (int e = 0; e < 3; ++e) {
        double* out = s.U.component(e);
#pragma omp parallel for schedule(static)
        for (std::size_t q = 0; q < np; ++q) {
            double sum = uAtPhi[std::size_t(e)][q]; // the identity part
            for (int i = 0; i < 3; ++i)
                sum += gradD.component(3 * i + e)[q] * uAtPhi[std::size_t(i)][q];
            out[q] = sum;
        }
    }

    // 5. projection, dealiasing, viscosity
    spectral.project(s.U, {settings.dealias, nu, dt}, settings.meanVelocity);
    covectorDerived(s, spectral);
}

} // namespace fieldkit::vortex
