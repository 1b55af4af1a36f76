#include "functions/PointSampler.hpp"

#include <cmath>
#include <span>

#include "parallel/Halo.hpp"

namespace fieldkit {

PointSampler::PointSampler(const Grid& g, std::vector<Vec3> points) : points_(std::move(points)) {
    for (const Vec3& x : points_) {
        Stencil s;
        for (int a = 0; a < 3; ++a) {
            const int n = g.cells(a);
            // Position in cell-centre units: centre i sits at i.
            double u = (x[a] - g.origin()[a]) / g.spacing(a) - 0.5;
            // A centre given in decimal lands a rounding error off it: it takes the centre's
            // value exactly (the snap moves a point by at most 1e-9 of a cell).
            if (std::abs(u - std::round(u)) < 1e-9) u = std::round(u);
            int lo = int(std::floor(u));
            double w = u - lo;
            if (n == 1) {
                lo = 0;
                w = 0;
            } else if (g.periodic(a)) {
                lo = ((lo % n) + n) % n;
            } else if (u <= 0) {
                lo = 0;
                w = 0;
            } else if (u >= n - 1) {
                lo = n - 1;
                w = 0;
            }
            const int hi = w == 0 ? lo : (g.periodic(a) ? (lo + 1) % n : lo + 1);
            s.lo[a] = lo;
            s.hi[a] = hi;
            s.weight[a] = w;
        }
        stencils_.push_back(s);
    }
}

std::vector<double> PointSampler::sample(const Field<double>& f,
                                         const parallel::SlabDecomposition& slabs,
                                         const parallel::Communicator& comm) const {
    const int nc = f.components();
    std::vector<double> values(points_.size() * std::size_t(nc), 0.0);
    const parallel::GhostedField<double> ghosted(f, 1, slabs, comm);
    const auto v = ghosted.field().view();
    const Box mine = f.interior();
    for (std::size_t n = 0; n < stencils_.size(); ++n) {
        const Stencil& s = stencils_[n];
        if (s.lo[2] < mine.lo[2] || s.lo[2] > mine.hi[2]) continue; // another rank's point
        // On a slab the upper z-plane past the slab's last is its ghost plane (unwrapped).
        int khi = s.hi[2];
        if (ghosted.onSlab() && s.hi[2] != s.lo[2]) khi = s.lo[2] + 1;
        const Vec3& w = s.weight;
        for (int c = 0; c < nc; ++c) {
            auto at = [&](int i, int j, int k) { return v(i, j, k, c); };
            // Along x, then y, then z: the weights of the upper cells are w.
            auto alongX = [&](int j, int k) {
                return (1 - w[0]) * at(s.lo[0], j, k) + w[0] * at(s.hi[0], j, k);
            };
            auto alongY = [&](int k) {
                return (1 - w[1]) * alongX(s.lo[1], k) + w[1] * alongX(s.hi[1], k);
            };
            values[n * std::size_t(nc) + std::size_t(c)] =
                (1 - w[2]) * alongY(s.lo[2]) + w[2] * alongY(khi);
        }
    }
    if (comm.isParallel()) comm.sum(std::span<double>(values));
    return values;
}

} // namespace fieldkit
