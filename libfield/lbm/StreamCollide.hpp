#pragma once
// The fused stream-collide sweeps: each fluid node loads its Q populations, collides them in
// registers and stores f_q* where the next step reads them, either in the other buffer (push,
// two lattices) or in place (the AA pattern's even and odd sweeps, one buffer). A row's fluid span
// is updated simd::lanes nodes at a time, unit-stride in every one of the Q arrays; boundaries
// are the link passes of BoundaryLinks.hpp, run after it, so the bulk has no branches.
#include <cstdint>
#include <vector>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif

#include "core/Vec3.hpp"
#include "lbm/BoundaryLinks.hpp"
#include "lbm/Collision.hpp"
#include "lbm/Layout.hpp"
#include "lbm/Simd.hpp"
#include "lbm/Storage.hpp"

namespace fieldkit::lbm {

// Below this many node updates (or links) a pass runs on one thread: a parallel region costs
// more than the work, and far more when the cores are shared.
inline constexpr std::int64_t parallelThreshold = 16384;
// The link passes are a few loads per link: threads pay off only for long lists.
inline constexpr std::int64_t parallelLinkThreshold = 262144;

// Where a sweep reads f_q of node x and writes f_q* (offsets from x in the population buffer):
//  - push (two lattices): reads (x, q) of one buffer, writes (x + c_q, q) of the other;
//  - aaEven (in place, AA pattern of Bailey et al. 2009): reads (x, q), writes (x, q̄), all local;
//  - aaOdd (in place): reads (x − c_q, q̄), where the even step left f_q*(x − c_q), and writes
//    (x + c_q, q), where the next even step reads it.
// Each node of an AA sweep reads exactly the slots it writes and no other node touches them, so
// one buffer suffices and the nodes need no order.
enum class Sweep { push, aaEven, aaOdd };

template <class L, Sweep P, int q>
[[gnu::always_inline]] inline std::int64_t readOffset(const Layout& layout) {
    if constexpr (P == Sweep::aaOdd)
        return opposite(q) * layout.stride -
               (L::c[q][0] + L::c[q][1] * layout.sx + L::c[q][2] * layout.sxy);
    else
        return q * layout.stride;
}

template <class L, Sweep P, int q>
[[gnu::always_inline]] inline std::int64_t writeOffset(const Layout& layout) {
    if constexpr (P == Sweep::aaEven)
        return opposite(q) * layout.stride;
    else
        return q * layout.stride + L::c[q][0] + L::c[q][1] * layout.sx + L::c[q][2] * layout.sxy;
}

// One node at offset i of a row (the scalar path: rows shorter than a pack). in == out for the
// AA sweeps, so the pointers are not restrict here (pushRow adds it); every load comes before
// every store. The arithmetic is in the storage type T.
template <class L, Sweep P, class T, CollisionModel M, bool Forced>
[[gnu::always_inline]] inline void streamCollideNode(const T* in, T* out, std::int64_t i,
                                                     const Layout& layout, const Relaxation& r,
                                                     const double* g) {
    T f[L::Q];
    forEachDirection<L::Q>([&](auto qc) __attribute__((always_inline)) {
        constexpr int q = decltype(qc)::value;
        f[q] = in[readOffset<L, P, q>(layout) + i];
    });
    collide<L, M, Forced, storesDeviation<T>>(f, r, g);
    forEachDirection<L::Q>([&](auto qc) __attribute__((always_inline)) {
        constexpr int q = decltype(qc)::value;
        out[writeOffset<L, P, q>(layout) + i] = f[q];
    });
}

// simd::lanes<T> consecutive nodes from offset i of a row, one per lane; with count < lanes only
// the first count nodes are loaded and stored (the other lanes repeat the first node), so that
// an in-place sweep never reads a slot another node may already have written.
template <class L, Sweep P, class T, CollisionModel M, bool Forced, bool Partial = false>
[[gnu::always_inline]] inline void streamCollidePack(const T* in, T* out, std::int64_t i,
                                                     const Layout& layout, const Relaxation& r,
                                                     const double* g, int count = simd::lanes<T>) {
    simd::PackOf<T> f[L::Q];
    forEachDirection<L::Q>([&](auto qc) __attribute__((always_inline)) {
        constexpr int q = decltype(qc)::value;
        const T* from = in + readOffset<L, P, q>(layout) + i;
        if constexpr (Partial) {
            f[q] = simd::loadPartial(from, count);
        } else {
            f[q] = simd::load(from);
        }
    });
    collide<L, M, Forced, storesDeviation<T>>(f, r, g);
    forEachDirection<L::Q>([&](auto qc) __attribute__((always_inline)) {
        constexpr int q = decltype(qc)::value;
        T* to = out + writeOffset<L, P, q>(layout) + i;
        if constexpr (Partial) {
            simd::storePartial(to, f[q], count);
        } else {
            simd::store(to, f[q]);
        }
    });
}

// One row's fluid span of a push: two buffers, which restrict tells the compiler (without it
// GCC versions the loops against aliasing, 14 times the code). Whole packs, the last one flush
// with the row's end: it recomputes a few nodes of the previous pack from the same inputs, so it
// writes the same values again.
template <class L, class T, CollisionModel M, bool Forced>
[[gnu::always_inline]] inline void pushRow(const T* __restrict in, T* __restrict out,
                                           std::int64_t length, const Layout& layout,
                                           const Relaxation& r, const double* g) {
    constexpr int W = simd::lanes<T>;
    if (length < W) {
        for (std::int64_t i = 0; i < length; ++i)
            streamCollideNode<L, Sweep::push, T, M, Forced>(in, out, i, layout, r, g);
        return;
    }
    for (std::int64_t i = 0;; i += W) {
        const std::int64_t at = i + W <= length ? i : length - W;
        streamCollidePack<L, Sweep::push, T, M, Forced>(in, out, at, layout, r, g);
        if (at + W >= length) break;
    }
}

// One row's fluid span of an AA sweep, in place. The inputs of a node are gone once it is
// written, so whole packs, then one partial pack (the same lane arithmetic as push's flush
// pack, so the two streamings give the same bits).
template <class L, Sweep P, class T, CollisionModel M, bool Forced>
[[gnu::always_inline]] inline void inPlaceRow(T* f, std::int64_t length, const Layout& layout,
                                              const Relaxation& r, const double* g) {
    constexpr int W = simd::lanes<T>;
    if (length < W) {
        for (std::int64_t i = 0; i < length; ++i)
            streamCollideNode<L, P, T, M, Forced>(f, f, i, layout, r, g);
        return;
    }
    std::int64_t i = 0;
    for (; i + W <= length; i += W) streamCollidePack<L, P, T, M, Forced>(f, f, i, layout, r, g);
    if (i < length)
        streamCollidePack<L, P, T, M, Forced, true>(f, f, i, layout, r, g, int(length - i));
}

// Float deviations f − w are exactly 0 where the fluid is at rest and decay through the
// subnormal range as a disturbance arrives, where every float operation takes a microcode
// assist: a 100³ lid-driven cube at rest ran at 91 MLUPS for its first seconds against 150 later.
// The float sweep runs with flush-to-zero and denormals-are-zero (values below 1.2e-38 of
// populations of order 0.01 are 0), set and restored on each thread around it.
class FlushSubnormals {
public:
    explicit FlushSubnormals(bool on) : on_(on) {
#if defined(__SSE__)
        if (on_) {
            saved_ = _mm_getcsr();
            _mm_setcsr(saved_ | 0x8040u); // FTZ (bit 15) | DAZ (bit 6)
        }
#endif
    }
    ~FlushSubnormals() {
#if defined(__SSE__)
        if (on_) _mm_setcsr(saved_);
#endif
    }
    FlushSubnormals(const FlushSubnormals&) = delete;
    FlushSubnormals& operator=(const FlushSubnormals&) = delete;

private:
    bool on_;
    unsigned saved_ = 0;
};

// One sweep over the fluid spans; src == dst for the AA sweeps.
template <class L, Sweep P, class T, CollisionModel M, bool Forced>
void streamCollide(const T* src, T* dst, const Layout& layout, const std::vector<RowSpan>& spans,
                   const Relaxation& r, const double* g) {
    const double gx[3] = {g[0], g[1], g[2]};
    const std::int64_t count = std::int64_t(spans.size());
    const std::int64_t work = count == 0 ? 0 : count * spans.front().length;
#pragma omp parallel if (work > parallelThreshold)
    {
        const FlushSubnormals flush(storesDeviation<T>);
#pragma omp for schedule(static)
        for (std::int64_t s = 0; s < count; ++s) {
            const std::int64_t start = spans[std::size_t(s)].start;
            const std::int64_t length = spans[std::size_t(s)].length;
            if constexpr (P == Sweep::push)
                pushRow<L, T, M, Forced>(src + start, dst + start, length, layout, r, gx);
            else
                inPlaceRow<L, P, T, M, Forced>(dst + start, length, layout, r, gx);
        }
    }
    (void)src;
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

// The momentum a step exchanges with the obstacles: the force F = Σ c_q [f_q*(x_b, t) +
// f_q̄(x_b, t + 1)] (0-2) and its moment Σ x_w × F_link about the cell-index origin (3-5), x_w
// each link's wall point, lattice units.
using ObstacleExchange = Eigen::Matrix<double, 6, 1>;

// Bounce-back on obstacles, half-way or interpolated (after the other passes and the halo
// exchange, whose values interpolated links read); returns the momentum exchanged this step,
// summed in a thread-count independent order.
template <class L, class T>
ObstacleExchange applySolidLinks(T* dst, const std::vector<SolidLink>& links);

// The velocity u (ρu = Σ c f + F/2) of each outlet link's node x_b before the collision, three
// per link; f reads the populations through the accessor (an index q * stride + node → offset).
template <class L, class T, class Offsets>
void outletVelocities(const T* f, const Offsets& offset, const std::vector<PressureLink>& links,
                      const double* g, std::vector<double>& u);

// Anti-bounce-back at outlets, with u from outletVelocities before the sweep.
template <class L, class T>
void applyOutletLinks(T* dst, const std::vector<PressureLink>& links, const std::vector<double>& u);

} // namespace fieldkit::lbm

#include "lbm/StreamCollide.tpp"
