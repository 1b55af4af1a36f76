#include "vortex/Pse.hpp"

#include <cmath>
#include <numbers>

#include "particles/Stencil.hpp"

namespace fieldkit::vortex {

void addPseRate(const PointArrays& x, const PointArrays& alpha, const Grid& grid, double nu,
                PointArrays& rate) {
    const StencilGrid g(grid);
    const std::size_t np = x[0].size();
    int dims = 0;
    double eps = 0, volume = 1;
    for (int a = 0; a < 3; ++a)
        if (grid.cells(a) > 1) {
            ++dims;
            eps = eps == 0 ? grid.spacing(a) : std::min(eps, grid.spacing(a));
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
    for (std::size_t p = 0; p < np; ++p) {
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

} // namespace fieldkit::vortex
