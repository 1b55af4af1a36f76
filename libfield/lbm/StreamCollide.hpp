#pragma once
// The fused stream-collide sweep (push): each fluid node loads its Q populations from its own
// slots, collides them in registers and stores f_q* at x + c_q in the other buffer. The loop over
// a row's fluid span is unit-stride in every one of the Q arrays and vectorises; boundaries are
// the link passes of BoundaryLinks.hpp, run after it.
#include <cstdint>
#include <vector>

#include "core/Vec3.hpp"
#include "lbm/BoundaryLinks.hpp"
#include "lbm/Collision.hpp"
#include "lbm/Layout.hpp"

namespace fieldkit::lbm {

// Below this many node updates (or links) a pass runs on one thread: a parallel region costs
// more than the work, and far more when the cores are shared.
inline constexpr std::int64_t parallelThreshold = 16384;
// The link passes are a few loads per link: threads pay off only for long lists.
inline constexpr std::int64_t parallelLinkThreshold = 262144;

template <class L, class T, CollisionModel M, bool Forced>
void streamCollide(const T* src, T* dst, const Layout& layout, const std::vector<RowSpan>& spans,
                   const Relaxation& r, const double* g) {
    constexpr int Q = L::Q;
    // Offsets as plain arithmetic on three scalars (no tables), so that the vectoriser sees
    // every load and store as base + invariant + i.
    const std::int64_t stride = layout.stride, sx = layout.sx, sxy = layout.sxy;
    const double gx[3] = {g[0], g[1], g[2]};
    const std::int64_t count = std::int64_t(spans.size());
    const std::int64_t work = count == 0 ? 0 : count * spans.front().length;
#pragma omp parallel for schedule(static) if (work > parallelThreshold)
    for (std::int64_t s = 0; s < count; ++s) {
        const std::int64_t start = spans[std::size_t(s)].start;
        const std::int64_t length = spans[std::size_t(s)].length;
        const T* __restrict in = src + start;
        T* __restrict out = dst + start;
        for (std::int64_t i = 0; i < length; ++i) {
            double f[Q];
            forEachDirection<Q>([&](auto qc) __attribute__((always_inline)) {
                constexpr int q = decltype(qc)::value;
                f[q] = double(in[q * stride + i]);
            });
            collide<L, M, Forced>(f, r, gx);
            forEachDirection<Q>([&](auto qc) __attribute__((always_inline)) {
                constexpr int q = decltype(qc)::value;
                out[q * stride + L::c[q][0] + L::c[q][1] * sx + L::c[q][2] * sxy + i] = T(f[q]);
            });
        }
    }
}

// The periodic, wall and moving-wall links: dst[to] = dst[from] + add.
template <class T>
void applyCopyLinks(T* dst, const std::vector<CopyLink>& links) {
    const std::int64_t count = std::int64_t(links.size());
#pragma omp parallel for schedule(static) if (count > parallelLinkThreshold)
    for (std::int64_t n = 0; n < count; ++n) {
        const CopyLink& l = links[std::size_t(n)];
        dst[l.to] = T(double(dst[l.from]) + l.add);
    }
}

// Bounce-back on obstacles; returns the momentum exchanged this step,
// Σ c_q [f_q*(x_b, t) + f_q̄(x_b, t + 1)], summed in a thread-count independent order.
template <class L, class T>
Vec3 applySolidLinks(T* dst, const std::vector<SolidLink>& links);

// Anti-bounce-back at outlets, with u at x_b from the populations before the collision (src).
template <class L, class T>
void applyOutletLinks(const T* src, T* dst, const Layout& layout,
                      const std::vector<PressureLink>& links, const double* g);

} // namespace fieldkit::lbm

#include "lbm/StreamCollide.tpp"
