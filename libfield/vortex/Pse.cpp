#include "vortex/Pse.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/Error.hpp"
#include "parallel/ParticleMigration.hpp"
#include "particles/Stencil.hpp"

namespace fieldkit::vortex {

namespace {

// ε: the smallest spacing of the axes with more than one cell (0 when there is none).
double pseEpsilon(const Grid& grid) {
    double eps = 0;
    for (int a = 0; a < 3; ++a)
        if (grid.cells(a) > 1) eps = eps == 0 ? grid.spacing(a) : std::min(eps, grid.spacing(a));
    return eps;
}

// The PSE rate of the first `targets` points, summed over all points.
void pseRate(const PointArrays& x, const PointArrays& alpha, const Grid& grid, double nu,
             std::size_t targets, PointArrays& rate) {
    const StencilGrid g(grid);
    const std::size_t np = x[0].size();
    int dims = 0;
    double volume = 1;
    const double eps = pseEpsilon(grid);
    for (int a = 0; a < 3; ++a)
        if (grid.cells(a) > 1) {
            ++dims;
            volume *= grid.spacing(a);
        }
    if (dims == 0 || np == 0) return;
    const double cutoff2 = 16.0 * eps * eps;
    int reach[3];
    for (int a = 0; a < 3; ++a)
        reach[a] = grid.cells(a) > 1 ? int(std::ceil(4.0 * eps / grid.spacing(a))) : 0;
    const double norm = 4.0 / std::pow(std::numbers::pi, 0.5 * dims) / std::pow(eps, dims);
    const double factor = nu / (eps * eps) * volume * norm;

    // Cell lists: particles sorted by cell (counting sort, stored order within a cell).
    std::vector<double> s[3];
    for (int a = 0; a < 3; ++a) {
        s[a].resize(np);
        for (std::size_t q = 0; q < np; ++q) s[a][q] = g.axis[a].coordinate(x[a][q]);
    }
    const int nx = grid.cells(0), ny = grid.cells(1), nz = grid.cells(2);
    auto cellOf = [&](std::size_t q) {
        return (std::int64_t(int(s[2][q])) * ny + int(s[1][q])) * nx + int(s[0][q]);
    };
    std::vector<std::size_t> start(std::size_t(grid.cellCount()) + 1, 0), order(np);
    for (std::size_t q = 0; q < np; ++q) ++start[std::size_t(cellOf(q)) + 1];
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    {
        std::vector<std::size_t> fill(start.begin(), start.end() - 1);
        for (std::size_t q = 0; q < np; ++q) order[fill[std::size_t(cellOf(q))]++] = q;
    }
    const int n[3] = {nx, ny, nz};
    const double h[3] = {grid.spacing(0), grid.spacing(1), grid.spacing(2)};
#pragma omp parallel for schedule(static)
    for (std::size_t p = 0; p < targets; ++p) {
        const int cp[3] = {int(s[0][p]), int(s[1][p]), int(s[2][p])};
        double sum[3] = {0, 0, 0};
        for (int oz = -reach[2]; oz <= reach[2]; ++oz)
            for (int oy = -reach[1]; oy <= reach[1]; ++oy)
                for (int ox = -reach[0]; ox <= reach[0]; ++ox) {
                    const int o[3] = {ox, oy, oz};
                    int cell[3];
                    double image[3]; // the periodic shift of this footprint entry, in cells
                    for (int a = 0; a < 3; ++a) {
                        const int c = cp[a] + o[a];
                        const int wrapped = ((c % n[a]) + n[a]) % n[a];
                        cell[a] = wrapped;
                        image[a] = double(c - wrapped);
                    }
                    const std::size_t cq =
                        std::size_t((std::int64_t(cell[2]) * ny + cell[1]) * nx + cell[0]);
                    for (std::size_t e = start[cq]; e < start[cq + 1]; ++e) {
                        const std::size_t q = order[e];
                        double r2 = 0;
                        for (int a = 0; a < 3; ++a) {
                            if (n[a] == 1) continue; // an axis of one cell: a 2D case
                            const double d = (s[a][q] + image[a] - s[a][p]) * h[a];
                            r2 += d * d;
                        }
                        if (r2 >= cutoff2 || q == p) continue;
                        const double w = factor * std::exp(-r2 / (eps * eps));
                        for (int c = 0; c < 3; ++c) sum[c] += w * (alpha[c][q] - alpha[c][p]);
                    }
                }
        for (int c = 0; c < 3; ++c) rate[c][p] += sum[c];
    }
}

// Periodic distance along z, in cells, from s to the planes [lo, hi) of a slab.
double distanceToSlab(double s, int lo, int hi, int n) {
    double best = 1e300;
    const double wrapped = s - n * std::floor(s / n);
    for (int image = -1; image <= 1; ++image) {
        const double t = wrapped + image * n;
        best = std::min(best, std::max({lo - t, 0.0, t - hi}));
    }
    return best;
}

} // namespace

void addPseRate(const PointArrays& x, const PointArrays& alpha, const Grid& grid, double nu,
                PointArrays& rate) {
    pseRate(x, alpha, grid, nu, x[0].size(), rate);
}

void addPseRate(const PointArrays& x, const PointArrays& alpha, const Grid& grid, double nu,
                const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm,
                PointArrays& rate) {
    if (!comm.isParallel()) return addPseRate(x, alpha, grid, nu, rate);
    const std::size_t n = x[0].size();
    const int nz = grid.cells(2), me = comm.rank();
    const double dz = grid.spacing(2), z0 = grid.origin()[2];
    const int lo = slabs.z0(me), hi = lo + slabs.planes(me);
    // A neighbour lies within 4ε of a point, so within `reach` cells of this slab along z.
    const double reach = pseMargin + 4.0 * pseEpsilon(grid) / dz;
    int far = 0;
    for (std::size_t q = 0; q < n; ++q) {
        const double s = (x[2][q] - z0) / dz;
        if (!(s >= lo - pseMargin && s < hi + pseMargin)) ++far;
    }
    const std::int64_t farOnAll = comm.sum(std::int64_t(far));
    if (farOnAll > 0)
        throw RunError("with -parallel, " + std::to_string(farOnAll) +
                       " particles moved more than " + std::to_string(int(pseMargin)) +
                       " cells beyond their slab within a step (PSE halo); reduce maxCo or "
                       "deltaT (Courant number <= 1)");

    // The halo: a copy of each point for every other rank within reach, carried by
    // migrateParticles (point to point) addressed to a cell of that rank's slab, the point's
    // own position riding in v.
    ParticleSet carrier;
    carrier.enableCirculation();
    for (std::size_t q = 0; q < n; ++q) {
        const double s = (x[2][q] - z0) / dz;
        if (s >= lo + reach && s <= hi - reach) continue; // deep inside: no other rank's
        for (int r = 0; r < slabs.ranks(); ++r) {
            if (r == me ||
                distanceToSlab(s, slabs.z0(r), slabs.z0(r) + slabs.planes(r), nz) > reach)
                continue;
            const Vec3 address = grid.cellCentre(0, 0, slabs.z0(r));
            carrier.push_back(address, {x[0][q], x[1][q], x[2][q]}, 0.0);
            for (int c = 0; c < 3; ++c) carrier.alpha[std::size_t(c)].back() = alpha[c][q];
        }
    }
    parallel::migrateParticles(carrier, slabs, comm);

    // The rank's points first (the targets), then the halo.
    const std::size_t m = carrier.size();
    PointArrays all, strength, allRate;
    for (int c = 0; c < 3; ++c) {
        const auto u = std::size_t(c);
        all[u] = x[u];
        all[u].insert(all[u].end(), carrier.v[u].begin(), carrier.v[u].end());
        strength[u] = alpha[u];
        strength[u].insert(strength[u].end(), carrier.alpha[u].begin(), carrier.alpha[u].end());
        allRate[u].assign(n + m, 0.0);
    }
    pseRate(all, strength, grid, nu, n, allRate);
    for (int c = 0; c < 3; ++c)
        for (std::size_t q = 0; q < n; ++q) rate[std::size_t(c)][q] += allRate[std::size_t(c)][q];
}

} // namespace fieldkit::vortex
