// Grid to particle (METHODS §2 step 5) for PIC, FLIP, the blend and APIC: the grid fields are
// first interleaved per node, then each particle gathers its footprint in one pass.
#include "particles/Transfer.hpp"

#include <atomic>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "particles/FieldChecks.hpp"
#include "particles/Gather.hpp"
#include "particles/NodeBuffer.hpp"
#include "particles/Stencil.hpp"

namespace fieldkit {

namespace {

using Node4 = NodeValues<4>;

constexpr int lanesFor(TransferScheme s) { return s == TransferScheme::blend ? 8 : 4; }

// The gathers of every scheme in one loop body; the scheme is a template argument so each
// instantiation keeps only its own arithmetic. Node lanes: pic and apic (vNew, 0), flip
// (vNew - vOld, 0), blend (vNew, 0, vNew - vOld, 0).
template <class K, TransferScheme S, bool Window>
void gatherAll(ParticleSet& p, const StencilGrid& g, const NodeNumbering& number,
               const NodeValues<lanesFor(S)>* nodes, double flipRatio) {
    constexpr int W = K::width;
    constexpr int L = lanesFor(S);
    constexpr bool apic = S == TransferScheme::apic;
    constexpr bool gradient = apic && std::is_same_v<K, LinearBSpline>;
    // D_p⁻¹ per axis for the quadratic and cubic kernels (4/dx², 3/dx²).
    const double inertia = std::is_same_v<K, QuadraticBSpline> ? 0.25 : 1.0 / 3.0;
    double dinv[3];
    for (int e = 0; e < 3; ++e) dinv[e] = 1.0 / (inertia * g.axis[e].spacing * g.axis[e].spacing);
    const bool clearAffine = !apic && p.hasAffine();

    const std::size_t np = p.size();
    const double* x0 = p.x[0].data();
    const double* x1 = p.x[1].data();
    const double* x2 = p.x[2].data();
    double* v[3] = {p.v[0].data(), p.v[1].data(), p.v[2].data()};
    double* C[9] = {};
    if (p.hasAffine())
        for (int e = 0; e < 9; ++e) C[e] = p.C[std::size_t(e)].data();

#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
        Stencil<W> st;
        computeStencil<K, gradient, Window>(g, {x0[i], x1[i], x2[i]}, st);
        NodeValues<L> sum;
        Node4 bc[3]; // apic: column e of B_p (of C_p for the linear kernel)
        if constexpr (apic) {
            double m[3][W]; // moment weights: w (x_i - x_p) per axis, or dw for the linear kernel
            for (int d = 0; d < 3; ++d)
                for (int a = 0; a < W; ++a)
                    m[d][a] = gradient ? st.dw[d][a] : st.w[d][a] * st.offset[d][a];
            gatherSumAndMoments(nodes, number, st, m, sum, bc);
        } else {
            gatherSum(nodes, number, st, sum);
        }
        for (int r = 0; r < 3; ++r) {
            if constexpr (S == TransferScheme::flip) {
                v[r][i] += sum[r];
            } else if constexpr (S == TransferScheme::blend) {
                v[r][i] = flipRatio * (v[r][i] + sum[4 + r]) + (1.0 - flipRatio) * sum[r];
            } else {
                v[r][i] = sum[r];
            }
        }
        if constexpr (apic) {
            for (int r = 0; r < 3; ++r)
                for (int e = 0; e < 3; ++e)
                    C[3 * r + e][i] = gradient ? bc[e][r] : bc[e][r] * dinv[e];
        } else if (clearAffine) {
            for (int e = 0; e < 9; ++e) C[e][i] = 0.0;
        }
    }
}

template <TransferScheme S>
void gatherScheme(ParticleSet& p, KernelType kernel, const StencilGrid& g, const Grid& grid,
                  const TransferNodes& held, const NodeValues<lanesFor(S)>* nodes,
                  double flipRatio) {
    const NodeNumbering number(grid, held.nodes.lo[2]);
    withBSpline(kernel, [&](auto k) {
        if (held.window)
            gatherAll<decltype(k), S, true>(p, g, number, nodes, flipRatio);
        else
            gatherAll<decltype(k), S, false>(p, g, number, nodes, flipRatio);
    });
}

} // namespace

void gridToParticle(ParticleSet& p, KernelType kernel, TransferScheme scheme, double flipRatio,
                    const VectorField& vNew, const VectorField& vOld) {
    const Grid& grid = vNew.grid();
    const TransferNodes held = transferNodes(vNew, 3, "gridToParticle: vNew");
    if (scheme == TransferScheme::flip || scheme == TransferScheme::blend)
        if (!(transferNodes(vOld, 3, "gridToParticle: vOld") == held) ||
            !(vOld.grid().cells() == grid.cells()))
            throw std::invalid_argument("gridToParticle: vNew and vOld hold different nodes");
    if (scheme == TransferScheme::blend && !(flipRatio >= 0.0 && flipRatio <= 1.0))
        throw std::invalid_argument("gridToParticle: flipRatio must lie in [0, 1], got " +
                                    std::to_string(flipRatio));
    if (scheme == TransferScheme::apic && !p.hasAffine())
        throw std::invalid_argument("gridToParticle: apic needs particles carrying C_p");
    // A slab window reads its ghost planes: fill them first (parallel::fillGhosts).
    std::atomic<bool> outside{false};
    const StencilGrid g = held.stencilGrid(grid, outside);
    const auto un = vNew.view();
    const auto uo = vOld.view();
    switch (scheme) {
    case TransferScheme::pic:
    case TransferScheme::apic: {
        const auto nodes = makeNodeBuffer<4>(grid, held.nodes, [&](int i, int j, int k, Node4& n) {
            for (int c = 0; c < 3; ++c) n[c] = un(i, j, k, c);
        });
        if (scheme == TransferScheme::pic)
            gatherScheme<TransferScheme::pic>(p, kernel, g, grid, held, nodes.data(), flipRatio);
        else
            gatherScheme<TransferScheme::apic>(p, kernel, g, grid, held, nodes.data(), flipRatio);
        break;
    }
    case TransferScheme::flip: {
        const auto nodes = makeNodeBuffer<4>(grid, held.nodes, [&](int i, int j, int k, Node4& n) {
            for (int c = 0; c < 3; ++c) n[c] = un(i, j, k, c) - uo(i, j, k, c);
        });
        gatherScheme<TransferScheme::flip>(p, kernel, g, grid, held, nodes.data(), flipRatio);
        break;
    }
    case TransferScheme::blend: {
        const auto nodes = makeNodeBuffer<8>(grid, held.nodes, [&](int i, int j, int k, Simd8& n) {
            for (int c = 0; c < 3; ++c) {
                n[c] = un(i, j, k, c);
                n[4 + c] = un(i, j, k, c) - uo(i, j, k, c);
            }
        });
        gatherScheme<TransferScheme::blend>(p, kernel, g, grid, held, nodes.data(), flipRatio);
        break;
    }
    }
    requireInsideWindow(outside, "gridToParticle");
}

} // namespace fieldkit
