#include "particles/Seeding.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "core/Loop.hpp"

namespace fieldkit {

namespace {
int exactRoot(int n, int power) {
    const int r = int(std::lround(std::pow(double(n), 1.0 / power)));
    for (int c = std::max(1, r - 1); c <= r + 1; ++c)
        if (int(std::lround(std::pow(double(c), power))) == n) return c;
    return 0;
}
} // namespace

std::optional<Index3> seedingLattice(const Grid& grid, int particlesPerCell) {
    if (particlesPerCell < 1) return std::nullopt;
    if (grid.cells(2) == 1)
        if (const int m = exactRoot(particlesPerCell, 2)) return Index3{m, m, 1};
    if (const int m = exactRoot(particlesPerCell, 3)) return Index3{m, m, m};
    return std::nullopt;
}

ParticleSet seedParticles(const Grid& grid, int particlesPerCell, std::uint64_t seed, double rho,
                          const std::function<bool(const Vec3&)>& inside) {
    return seedParticlesOfCells(grid, grid.local(), particlesPerCell, seed, rho, inside);
}

ParticleSet seedParticlesOfCells(const Grid& grid, const Box& cells, int particlesPerCell,
                                 std::uint64_t seed, double rho,
                                 const std::function<bool(const Vec3&)>& inside) {
    const auto lattice = seedingLattice(grid, particlesPerCell);
    if (!lattice)
        throw std::invalid_argument("seedParticles: no sub-cell lattice for this particlesPerCell");
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const Vec3 dx = grid.spacing();
    const Vec3 sub(dx[0] / (*lattice)[0], dx[1] / (*lattice)[1], dx[2] / (*lattice)[2]);
    const double mass = rho * grid.cellVolume() / particlesPerCell;
    const Vec3 upper = grid.origin() + grid.length();
    ParticleSet p;
    // Every cell of the grid's local box up to the last plane of `cells` draws its numbers
    // (cells outside `cells` discard their particles), so the sequence is the one of the box.
    Box drawn = grid.local();
    drawn.hi[2] = std::min(drawn.hi[2], cells.hi[2]);
    loopSerial(drawn, [&](int i, int j, int k) {
        const Vec3 centre = grid.cellCentre(i, j, k);
        if (inside && !inside(centre)) return;
        const bool keep = cells.contains(i, j, k);
        const Vec3 corner = centre - 0.5 * dx;
        loopSerial(Box{{0, 0, 0}, {(*lattice)[0] - 1, (*lattice)[1] - 1, (*lattice)[2] - 1}},
                   [&](int a, int b, int c) {
                       Vec3 x(corner[0] + (a + unit(rng)) * sub[0],
                              corner[1] + (b + unit(rng)) * sub[1],
                              corner[2] + (c + unit(rng)) * sub[2]);
                       for (int ax = 0; ax < 3;
                            ++ax) // round-off must not put a particle on the upper face
                           if (x[ax] >= upper[ax])
                               x[ax] = std::nextafter(upper[ax], grid.origin()[ax]);
                       if (keep) p.push_back(x, Vec3::Zero(), mass);
                   });
    });
    return p;
}

} // namespace fieldkit
