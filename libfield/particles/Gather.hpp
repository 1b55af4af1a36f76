#pragma once
// Weighted sums over a particle's footprint, evaluated separably: Σ_i w_ip n_i is summed along
// x in each row, rows are combined with the y weights, planes with the z weights. This takes
// about half the multiplies of forming each w_ip = wx wy wz, and gives the first-moment sums
// of APIC almost for free from the same row and plane partial sums.
#include <cstdint>

#include "particles/NodeBuffer.hpp"
#include "particles/Stencil.hpp"

namespace fieldkit {

// The results are out-parameters: returning a vector type by value changes the ABI when the
// build does not enable AVX, and GCC warns about it.

// sum = Σ_i w_ip n_i.
template <int W, class V>
inline void gatherSum(const V* nodes, const NodeNumbering& number, const Stencil<W>& st, V& sum) {
    sum = V{};
    for (int c = 0; c < W; ++c) {
        const std::int64_t oz = st.node[2][c] * number.nxy;
        V plane = {};
        for (int b = 0; b < W; ++b) {
            const V* row = nodes + oz + st.node[1][b] * number.nx;
            V line = {};
            for (int a = 0; a < W; ++a) line += st.w[0][a] * row[st.node[0][a]];
            plane += st.w[1][b] * line;
        }
        sum += st.w[2][c] * plane;
    }
}

// sum = Σ_i w_ip n_i, and for each axis e the sum with that axis's weight w_e replaced by the
// moment weight m_e: moment[e] = Σ_i m_e (Π_{d≠e} w_d) n_i. With m = w · offset this is B_p's
// column e, Σ_i w_ip n_i (x_i - x_p)_e; with m = dw it is Σ_i n_i ∂w_ip/∂x_e.
template <int W, class V>
inline void gatherSumAndMoments(const V* nodes, const NodeNumbering& number, const Stencil<W>& st,
                                const double (&m)[3][W], V& sum, V (&moment)[3]) {
    sum = V{};
    for (V& v : moment) v = V{};
    for (int c = 0; c < W; ++c) {
        const std::int64_t oz = st.node[2][c] * number.nxy;
        V plane = {}, planeX = {}, planeY = {};
        for (int b = 0; b < W; ++b) {
            const V* row = nodes + oz + st.node[1][b] * number.nx;
            V line = {}, lineX = {};
            for (int a = 0; a < W; ++a) {
                const V n = row[st.node[0][a]];
                line += st.w[0][a] * n;
                lineX += m[0][a] * n;
            }
            plane += st.w[1][b] * line;
            planeX += st.w[1][b] * lineX;
            planeY += m[1][b] * line;
        }
        sum += st.w[2][c] * plane;
        moment[0] += st.w[2][c] * planeX;
        moment[1] += st.w[2][c] * planeY;
        moment[2] += m[2][c] * plane;
    }
}

} // namespace fieldkit
