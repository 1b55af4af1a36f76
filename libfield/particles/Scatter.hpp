#pragma once
// The race-free particle-to-grid scatter shared by the cell-centred transfers
// (ParticleToGrid.cpp: m and mv in one 4-lane node) and the face transfers of the staggered
// grid (FaceTransfer.cpp: one component's m and m u per 2-lane node): slabs of particles
// (particles/SlabPlan.hpp) added in their stored order, the even slabs concurrently, then the
// odd ones.
#include <cstdint>

#include "core/ParticleSet.hpp"
#include "particles/NodeBuffer.hpp"
#include "particles/SlabPlan.hpp"
#include "particles/Stencil.hpp"

namespace fieldkit {

// Adds the particles of one slab to the interleaved node buffer: valueOf(i) is particle i's
// node value (its lane 0 the mass m), affineOf(i, m, mc) sets mc[e], column e of m C_p in the
// value's lanes (lane 0 zero). Node (a, b, c) receives wz wy wx (value + Σ_e mc[e] offset_e),
// so the z and y parts are formed once per plane and row and the x part once per particle: the
// innermost loop is two multiply-adds per footprint node.
template <class K, bool Affine, bool Window, class V, class Value, class AffineOf>
void scatterParticles(const ParticleSet& p, const SlabPlan& plan, int slab, const StencilGrid& g,
                      const NodeNumbering& number, V* acc, const Value& valueOf,
                      const AffineOf& affineOf) {
    constexpr int W = K::width;
    const double* x0 = p.x[0].data();
    const double* x1 = p.x[1].data();
    const double* x2 = p.x[2].data();
    for (std::size_t q = plan.begin[std::size_t(slab)]; q < plan.begin[std::size_t(slab) + 1];
         ++q) {
        const std::size_t i = plan.particle(q);
        Stencil<W> st;
        computeStencil<K, false, Window>(g, {x0[i], x1[i], x2[i]}, st);
        const V mv = valueOf(i);
        V mc[3] = {};
        if constexpr (Affine) affineOf(i, mv[0], mc);
        V xPart[W]; // wx (m C[:, 0] offset_x), or wx m v without the affine term
        for (int a = 0; a < W; ++a)
            xPart[a] = Affine ? (st.w[0][a] * st.offset[0][a]) * mc[0] : st.w[0][a] * mv;
        for (int c = 0; c < W; ++c) {
            const std::int64_t oz = st.node[2][c] * number.nxy;
            const V qz = mv + mc[2] * st.offset[2][c];
            for (int b = 0; b < W; ++b) {
                V* row = acc + oz + st.node[1][b] * number.nx;
                const double wyz = st.w[2][c] * st.w[1][b];
                const V qyz = qz + mc[1] * st.offset[1][b];
                for (int a = 0; a < W; ++a)
                    row[st.node[0][a]] += wyz * (Affine ? st.w[0][a] * qyz + xPart[a] : xPart[a]);
            }
        }
    }
}

template <class K, bool Affine, bool Window, class V, class Value, class AffineOf>
void scatterAll(const ParticleSet& p, const StencilGrid& g, const NodeNumbering& number, V* acc,
                const Value& valueOf, const AffineOf& affineOf) {
    const SlabPlan plan = planSlabs(p, g);
    for (int colour = 0; colour < 2; ++colour) {
#pragma omp parallel for schedule(dynamic, 1)
        for (int s = colour; s < plan.slabs; s += 2)
            scatterParticles<K, Affine, Window>(p, plan, s, g, number, acc, valueOf, affineOf);
    }
}

} // namespace fieldkit
