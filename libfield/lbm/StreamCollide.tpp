#pragma once
#include "core/Loop.hpp"
#include "lbm/Storage.hpp"

namespace fieldkit::lbm {

template <class L, class T>
ObstacleExchange applySolidLinks(T* dst, const std::vector<SolidLink>& links) {
    auto exchange = [&](std::size_t n) -> ObstacleExchange {
        const SolidLink& l = links[n];
        // In storage units: f − w interpolates as f does (a + (1 − a) = 1, w_q = w_q̄).
        dst[l.to] = l.a == 1 ? dst[l.from]
                             : T(l.a * double(dst[l.from]) + (1 - l.a) * double(dst[l.other]));
        const double exchanged =
            double(dst[l.from]) + double(dst[l.to]) + 2.0 * storageShift<L, T>(l.q);
        const auto& c = L::c[std::size_t(l.q)];
        const Vec3 force(c[0] * exchanged, c[1] * exchanged, c[2] * exchanged);
        ObstacleExchange out;
        out << force, l.point.cross(force);
        return out;
    };
    if (std::int64_t(links.size()) > parallelLinkThreshold)
        return parallelSumN(links.size(), exchange);
    // One thread, summed in the same order as parallelSumN's fixed blocks.
    ObstacleExchange total = ObstacleExchange::Zero();
    constexpr std::size_t block = 4096;
    for (std::size_t b = 0; b < links.size(); b += block) {
        ObstacleExchange s = ObstacleExchange::Zero();
        for (std::size_t n = b; n < std::min(links.size(), b + block); ++n) s += exchange(n);
        total += s;
    }
    return total;
}

template <class L, class T, class Offsets>
void outletVelocities(const T* f, const Offsets& offset, const std::vector<PressureLink>& links,
                      const double* g, std::vector<double>& u) {
    const std::int64_t count = std::int64_t(links.size());
    u.resize(3 * links.size());
#pragma omp parallel for schedule(static) if (count > parallelLinkThreshold)
    for (std::int64_t n = 0; n < count; ++n) {
        const PressureLink& l = links[std::size_t(n)];
        double fl[L::Q];
        for (int q = 0; q < L::Q; ++q)
            fl[q] = double(f[offset[std::size_t(q)] + l.node]) + storageShift<L, T>(q);
        const NodeMoments m = nodeMoments<L>(fl, g);
        for (int a = 0; a < 3; ++a) u[3 * std::size_t(n) + std::size_t(a)] = m.u[a];
    }
}

template <class L, class T>
void applyOutletLinks(T* dst, const std::vector<PressureLink>& links,
                      const std::vector<double>& u) {
    const std::int64_t count = std::int64_t(links.size());
#pragma omp parallel for schedule(static) if (count > parallelLinkThreshold)
    for (std::int64_t n = 0; n < count; ++n) {
        const PressureLink& l = links[std::size_t(n)];
        const double* v = u.data() + 3 * n;
        const auto& c = L::c[std::size_t(l.q)];
        const double cu = c[0] * v[0] + c[1] * v[1] + c[2] * v[2];
        const double usq = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
        const double w = L::w[std::size_t(l.q)];
        if constexpr (storesDeviation<T>) // f_to − w = −(f_from − w) + 2w (ρ (…) − 1)
            dst[l.to] = T(-double(dst[l.from]) +
                          2.0 * w * (l.density - 1.0 + l.density * (4.5 * cu * cu - 1.5 * usq)));
        else
            dst[l.to] =
                T(-double(dst[l.from]) + 2.0 * w * l.density * (1.0 + 4.5 * cu * cu - 1.5 * usq));
    }
}

} // namespace fieldkit::lbm
