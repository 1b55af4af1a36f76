#pragma once
// The fused stream-collide sweep (push): each fluid node loads its Q populations from its own
// slots, collides them in registers and stores f_q* at x + c_q in the other buffer. A row's
// fluid span is updated simd::lanes nodes at a time, unit-stride in every one of the Q arrays;
// boundaries are the link passes of BoundaryLinks.hpp, run after it, so the bulk has no branches.
#include <cstdint>
#include <vector>

#include "core/Vec3.hpp"
#include "lbm/BoundaryLinks.hpp"
#include "lbm/Collision.hpp"
#include "lbm/Layout.hpp"
#include "lbm/Simd.hpp"

namespace fieldkit::lbm {

// Below this many node updates (or links) a pass runs on one thread: a parallel region costs
// more than the work, and far more when the cores are shared.
inline constexpr std::int64_t parallelThreshold = 16384;
// The link passes are a few loads per link: threads pay off only for long lists.
inline constexpr std::int64_t parallelLinkThreshold = 262144;

// One node at offset i of a row (the scalar path: rows shorter than a pack).
template <class L, class T, CollisionModel M, bool Forced>
[[gnu::always_inline]] inline void streamCollideNode(const T* __restrict in, T* __restrict out,
                                                     std::int64_t i, const Layout& layout,
                                                     const Relaxation& r, const double* g) {
    double f[L::Q];
    forEachDirection<L::Q>([&](auto qc) __attribute__((always_inline)) {
        constexpr int q = decltype(qc)::value;
        f[q] = double(in[q * layout.stride + i]);
    });
    collide<L, M, Forced>(f, r, g);
    forEachDirection<L::Q>([&](auto qc) __attribute__((always_inline)) {
        constexpr int q = decltype(qc)::value;
        out[q * layout.stride + L::c[q][0] + L::c[q][1] * layout.sx + L::c[q][2] * layout.sxy + i] =
            T(f[q]);
    });
}

// simd::lanes consecutive nodes from offset i of a row, one per lane.
template <class L, class T, CollisionModel M, bool Forced>
[[gnu::always_inline]] inline void streamCollidePack(const T* __restrict in, T* __restrict out,
                                                     std::int64_t i, const Layout& layout,
                                                     const Relaxation& r, const double* g) {
    simd::Pack f[L::Q];
    forEachDirection<L::Q>([&](auto qc) __attribute__((always_inline)) {
        constexpr int q = decltype(qc)::value;
        f[q] = simd::load(in + q * layout.stride + i);
    });
    collide<L, M, Forced>(f, r, g);
    forEachDirection<L::Q>([&](auto qc) __attribute__((always_inline)) {
        constexpr int q = decltype(qc)::value;
        simd::store(out + q * layout.stride + L::c[q][0] + L::c[q][1] * layout.sx +
                        L::c[q][2] * layout.sxy + i,
                    f[q]);
    });
}

template <class L, class T, CollisionModel M, bool Forced>
void streamCollide(const T* src, T* dst, const Layout& layout, const std::vector<RowSpan>& spans,
                   const Relaxation& r, const double* g) {
    const double gx[3] = {g[0], g[1], g[2]};
    const std::int64_t count = std::int64_t(spans.size());
    const std::int64_t work = count == 0 ? 0 : count * spans.front().length;
    constexpr int W = simd::lanes;
#pragma omp parallel for schedule(static) if (work > parallelThreshold)
    for (std::int64_t s = 0; s < count; ++s) {
        const std::int64_t start = spans[std::size_t(s)].start;
        const std::int64_t length = spans[std::size_t(s)].length;
        const T* in = src + start;
        T* out = dst + start;
        if (length < W) {
            for (std::int64_t i = 0; i < length; ++i)
                streamCollideNode<L, T, M, Forced>(in, out, i, layout, r, gx);
            continue;
        }
        // Whole packs, the last one flush with the row's end: it recomputes a few nodes of the
        // previous pack from the same inputs, so it writes the same values again.
        for (std::int64_t i = 0;; i += W) {
            const std::int64_t at = i + W <= length ? i : length - W;
            streamCollidePack<L, T, M, Forced>(in, out, at, layout, r, gx);
            if (at + W >= length) break;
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
