#include "particles/Obstacles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/Error.hpp"

namespace fieldkit {

namespace {

// The point of cell c's box nearest to x, held a millionth of a cell inside it.
Vec3 nearestPointOfCell(const Grid& g, const Index3& c, const Vec3& x) {
    Vec3 q;
    for (int a = 0; a < 3; ++a) {
        const double h = g.spacing(a);
        const double lo = g.origin()[a] + c[a] * h;
        const double inset = 1e-6 * h;
        q[a] = std::clamp(x[a], lo + inset, lo + h - inset);
    }
    return q;
}

// The mask's value at cell c, or `unknown` outside the box along non-periodic axes and beyond
// the mask's allocated cells: periodic axes the mask covers whole are wrapped, others read its
// ghosts.
constexpr std::uint8_t unknown = 2;
std::uint8_t solidAt(const Grid& g, const Box& interior, const FieldView<const std::uint8_t>& mask,
                     Index3 c) {
    for (int a = 0; a < 3; ++a) {
        const int n = g.cells(a);
        if (!g.periodic(a)) {
            if (c[a] < 0 || c[a] >= n) return unknown;
        } else if (interior.lo[a] == 0 && interior.hi[a] == n - 1) {
            c[a] = ((c[a] % n) + n) % n;
        }
    }
    return mask.box.contains(c[0], c[1], c[2]) ? mask(c[0], c[1], c[2]) : unknown;
}

} // namespace

std::size_t keepOutOfSolids(ParticleSet& particles, const Field<std::uint8_t>& solid) {
    const Grid& g = solid.grid();
    const Box interior = solid.interior();
    const auto mask = solid.view();
    const std::size_t n = particles.size();
    std::size_t moved = 0;
    bool stuck = false;
    Vec3 stuckAt = Vec3::Zero();
#pragma omp parallel for schedule(static) reduction(+ : moved)
    for (std::size_t p = 0; p < n; ++p) {
        const Vec3 x = particles.position(p);
        Index3 c;
        for (int a = 0; a < 3; ++a) c[a] = int(std::floor((x[a] - g.origin()[a]) / g.spacing(a)));
        if (solidAt(g, interior, mask, c) != 1) continue;
        double best = std::numeric_limits<double>::infinity();
        Vec3 to = x;
        const int r = obstacleSearchCells;
        for (int dk = -r; dk <= r; ++dk)
            for (int dj = -r; dj <= r; ++dj)
                for (int di = -r; di <= r; ++di) {
                    const Index3 nb{c[0] + di, c[1] + dj, c[2] + dk};
                    if (solidAt(g, interior, mask, nb) != 0) continue;
                    const Vec3 q = nearestPointOfCell(g, nb, x);
                    const double d = (q - x).squaredNorm();
                    if (d < best) {
                        best = d;
                        to = q;
                    }
                }
        if (best == std::numeric_limits<double>::infinity()) {
#pragma omp critical(keepOutOfSolidsStuck)
            {
                stuck = true;
                stuckAt = x;
            }
            continue;
        }
        particles.setPosition(p, to);
        ++moved;
    }
    if (stuck) {
        std::ostringstream o;
        o << "a particle at (" << stuckAt[0] << ", " << stuckAt[1] << ", " << stuckAt[2]
          << ") lies more than " << obstacleSearchCells
          << " cells inside an obstacle: the step moved it too far (reduce deltaT or maxCo)";
        throw RunError(o.str());
    }
    particles.wrapPeriodic(g);
    return moved;
}

} // namespace fieldkit
