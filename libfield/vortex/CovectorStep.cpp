#include "vortex/CovectorStep.hpp"

#include <algorithm>
#include <vector>

#include "core/Loop.hpp"
#include "parallel/Halo.hpp"
#include "particles/NodeBuffer.hpp"
#include "vortex/VortexTransfer.hpp"

namespace fieldkit::vortex {

void covectorDerived(CovectorState& s, Spectral& spectral) {
    spectral.velocityGradient(s.U, s.gradU);
    vorticityFromGradient(s.gradU, s.omega);
}

void centralGradient4(const VectorField& d, GradientField& grad) {
    const Grid& g = d.grid();
    const auto v = d.view();
    const auto out = grad.view();
    const Index3 n = g.cells();
    const Box cells = g.local();
    // The index `by` nodes from idx along axis e: wrapped on an axis the slab spans, else read
    // from the ghost planes, unwrapped.
    auto along = [&](int e, int idx, int by) {
        const bool whole = cells.lo[e] == 0 && cells.hi[e] == n[e] - 1;
        return whole ? ((idx + by) % n[e] + n[e]) % n[e] : idx + by;
    };
    double inv[3];
    for (int e = 0; e < 3; ++e) inv[e] = 1.0 / (12.0 * g.spacing(e));
    // The x neighbours of a row's cells, once: xi[m] is the x offset of the row's cell m, m in
    // [-2, nx + 2).
    const int nxRow = cells.size(0);
    std::vector<int> xAt(std::size_t(nxRow + 4));
    for (int m = -2; m < nxRow + 2; ++m)
        xAt[std::size_t(m + 2)] = along(0, cells.lo[0], m) - v.box.lo[0];
    const int* xi = xAt.data() + 2;
    parallelForRows(cells, [&](int j, int k) {
        for (int c = 0; c < 3; ++c) {
            // shifted[e - 1][by + 2]: the row `by` nodes away along y (e = 1) or z (e = 2),
            // indexed by x - box.lo[0]
            const double* shifted[2][5];
            for (int by = -2; by <= 2; ++by) {
                shifted[0][by + 2] = &v(v.box.lo[0], along(1, j, by), k, c);
                shifted[1][by + 2] = &v(v.box.lo[0], j, along(2, k, by), c);
            }
            double* dx = &out(cells.lo[0], j, k, 3 * c + 0);
            double* dy = &out(cells.lo[0], j, k, 3 * c + 1);
            double* dz = &out(cells.lo[0], j, k, 3 * c + 2);
            const double* row = shifted[0][2];
            for (int i = 0; i < nxRow; ++i) {
                dx[i] = n[0] == 1 ? 0.0
                                  : (-row[xi[i + 2]] + 8.0 * row[xi[i + 1]] - 8.0 * row[xi[i - 1]] +
                                     row[xi[i - 2]]) *
                                        inv[0];
            }
            const int x0 = cells.lo[0] - v.box.lo[0];
            for (int e = 1; e < 3; ++e) {
                double* to = e == 1 ? dy : dz;
                const double* const* s = shifted[e - 1];
                for (int i = 0; i < nxRow; ++i)
                    to[i] = n[e] == 1 ? 0.0
                                      : (-s[4][x0 + i] + 8.0 * s[3][x0 + i] - 8.0 * s[1][x0 + i] +
                                         s[0][x0 + i]) *
                                            inv[e];
            }
        }
    });
}

void covectorStep(CovectorState& s, Spectral& spectral, const Settings& settings, double nu,
                  double dt) {
    const Grid& g = s.U.grid();
    const Box cells = g.local(); // the whole grid, or this rank's slab
    const std::size_t np = std::size_t(cells.count());
    const NodeNumbering number(g);
    const parallel::SlabDecomposition& slabs = spectral.slabs();
    const parallel::Communicator& comm = spectral.communicator();
    // The fields sampled at the back-traced points (on a slab, copies with the ghost planes the
    // kernel needs): ū at the stages (one node buffer for all of them), then uⁿ at Φ.
    const int ghosts = slabGhostPlanes(settings.interpolation);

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
    const SampledField ubarSampled(ubar, ghosts, slabs, comm);
    const VectorSampler ubarSampler(ubarSampled);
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
        ubarSampler.sample(settings.interpolation, X, kv[std::size_t(st)]);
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
    centralGradient4(parallel::GhostedField<double>(displacement, 2, slabs, comm).field(), gradD);
    PointArrays uAtPhi;
    sampleVector(SampledField(s.U, ghosts, slabs, comm), settings.interpolation, X, uAtPhi);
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
