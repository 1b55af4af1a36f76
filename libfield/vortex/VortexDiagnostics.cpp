#include "vortex/VortexDiagnostics.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "core/Loop.hpp"

namespace fieldkit::vortex {

Vec3 CentroidTracker::update(const VectorField& omega, const parallel::Communicator& comm) {
    const Grid& g = omega.grid();
    const auto w = omega.view();
    auto magnitude = [&](int i, int j, int k) {
        return std::sqrt(w(i, j, k, 0) * w(i, j, k, 0) + w(i, j, k, 1) * w(i, j, k, 1) +
                         w(i, j, k, 2) * w(i, j, k, 2));
    };
    const Box cells = g.local();
    auto total3 = [&](const Vec3& local) {
        double v[3] = {local[0], local[1], local[2]};
        comm.sum(std::span<double>(v));
        return Vec3(v[0], v[1], v[2]);
    };
    const double total = comm.sum(parallelSum(cells, magnitude));
    if (!(total > 0)) {
        last_ = last_ ? *last_ : g.centre();
        return *last_;
    }
    Vec3 c;
    if (last_) {
        c = *last_;
    } else { // circular mean: the angle of Σ|ω| e^{2πi (x − origin)/L} per axis
        const Vec3 cs = total3(parallelSum(cells, [&](int i, int j, int k) -> Vec3 {
            const Vec3 x = g.cellCentre(i, j, k) - g.origin();
            Vec3 r;
            for (int a = 0; a < 3; ++a)
                r[a] = std::cos(2 * std::numbers::pi * x[a] / g.length()[a]);
            return magnitude(i, j, k) * r;
        }));
        const Vec3 sn = total3(parallelSum(cells, [&](int i, int j, int k) -> Vec3 {
            const Vec3 x = g.cellCentre(i, j, k) - g.origin();
            Vec3 r;
            for (int a = 0; a < 3; ++a)
                r[a] = std::sin(2 * std::numbers::pi * x[a] / g.length()[a]);
            return magnitude(i, j, k) * r;
        }));
        for (int a = 0; a < 3; ++a) {
            double angle = std::atan2(sn[a], cs[a]);
            if (angle < 0) angle += 2 * std::numbers::pi;
            c[a] = g.origin()[a] + g.length()[a] * angle / (2 * std::numbers::pi);
        }
    }
    for (int iteration = 0; iteration < 4; ++iteration) {
        const Vec3 shift = total3(parallelSum(cells, [&](int i, int j, int k) -> Vec3 {
            return magnitude(i, j, k) * g.minimumImage(g.cellCentre(i, j, k), c);
        }));
        c += shift / total;
    }
    last_ = c;
    return c;
}

StepLimits stepLimits(const VectorField& U, const GradientField& gradU,
                      const parallel::Communicator& comm) {
    const Grid& g = U.grid();
    const auto u = U.view();
    const auto d = gradU.view();
    StepLimits s;
    const Vec3 inv = g.spacing().cwiseInverse();
    s.maxSpeedOverDx = parallelMax(g.local(), [&](int i, int j, int k) {
        double m = 0;
        for (int a = 0; a < 3; ++a) m = std::max(m, std::abs(u(i, j, k, a)) * inv[a]);
        return m;
    });
    s.maxGradient = parallelMax(g.local(), [&](int i, int j, int k) {
        double m = 0;
        for (int r = 0; r < 3; ++r)
            m = std::max(m, std::abs(d(i, j, k, 3 * r)) + std::abs(d(i, j, k, 3 * r + 1)) +
                                std::abs(d(i, j, k, 3 * r + 2)));
        return m;
    });
    s.maxSpeedOverDx = comm.max(s.maxSpeedOverDx);
    s.maxGradient = comm.max(s.maxGradient);
    return s;
}

} // namespace fieldkit::vortex
