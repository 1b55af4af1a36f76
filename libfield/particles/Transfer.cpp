#include "particles/Transfer.hpp"

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <omp.h>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/Loop.hpp"
#include "particles/FieldChecks.hpp"
#include "particles/Gather.hpp"
#include "particles/NodeBuffer.hpp"
#include "particles/SlabPlan.hpp"
#include "particles/Stencil.hpp"

namespace fieldkit {

std::string_view toString(TransferScheme scheme) {
    switch (scheme) {
    case TransferScheme::pic: return "pic";
    case TransferScheme::flip: return "flip";
    case TransferScheme::blend: return "blend";
    case TransferScheme::apic: return "apic";
    }
    return "unknown";
}

std::optional<TransferScheme> transferSchemeFromName(std::string_view name) {
    for (TransferScheme s :
         {TransferScheme::pic, TransferScheme::flip, TransferScheme::blend, TransferScheme::apic})
        if (name == toString(s)) return s;
    return std::nullopt;
}

namespace {

using Node4 = NodeValues<4>;

// Adds the particles order[begin, end) to the interleaved (m, mv) node buffer. Node (a, b, c)
// receives wz wy wx m (v + C (x_i - x_p)) with C (x_i - x_p) = Σ_e C[:, e] offset_e, so the
// z and y parts are formed once per plane and row and the x part once per particle: the
// innermost loop is two 4-wide multiply-adds per footprint node.
template <class K, bool Affine>
void scatterParticles(const ParticleSet& p, const SlabPlan& plan, int slab, const StencilGrid& g,
                      const NodeNumbering& number, Node4* acc, const int* planeOf = nullptr) {
    constexpr int W = K::width;
    const double* x0 = p.x[0].data();
    const double* x1 = p.x[1].data();
    const double* x2 = p.x[2].data();
    const double* v0 = p.v[0].data();
    const double* v1 = p.v[1].data();
    const double* v2 = p.v[2].data();
    const double* mass = p.mass.data();
    for (std::size_t q = plan.begin[std::size_t(slab)]; q < plan.begin[std::size_t(slab) + 1];
         ++q) {
        const std::size_t i = plan.particle(q);
        Stencil<W> st;
        computeStencil<K>(g, {x0[i], x1[i], x2[i]}, st);
        const double m = mass[i];
        const Node4 mv = {m, m * v0[i], m * v1[i], m * v2[i]};
        Node4 mc[3] = {}; // column e of m C_p, lane 0 (mass) zero
        if constexpr (Affine)
            for (int e = 0; e < 3; ++e)
                mc[e] = Node4{0.0, p.C[std::size_t(e)][i], p.C[std::size_t(3 + e)][i],
                              p.C[std::size_t(6 + e)][i]} *
                        m;
        Node4 xPart[W]; // wx (m C[:, 0] offset_x), or wx m v without the affine term
        for (int a = 0; a < W; ++a)
            xPart[a] = Affine ? (st.w[0][a] * st.offset[0][a]) * mc[0] : st.w[0][a] * mv;
        for (int c = 0; c < W; ++c) {
            const std::int64_t oz = (planeOf ? planeOf[st.node[2][c]] : st.node[2][c]) * number.nxy;
            const Node4 qz = mv + mc[2] * st.offset[2][c];
            for (int b = 0; b < W; ++b) {
                Node4* row = acc + oz + st.node[1][b] * number.nx;
                const double wyz = st.w[2][c] * st.w[1][b];
                const Node4 qyz = qz + mc[1] * st.offset[1][b];
                for (int a = 0; a < W; ++a)
                    row[st.node[0][a]] += wyz * (Affine ? st.w[0][a] * qyz + xPart[a] : xPart[a]);
            }
        }
    }
}

// EXPERIMENT: per-thread z-slab buffers instead of colouring.
template <class K, bool Affine>
void scatterBuffered(const ParticleSet& p, const StencilGrid& g, const NodeNumbering& number,
                     Node4* acc) {
    const SlabPlan plan = planSlabs(p, g);
    const int n = g.axis[2].n, ns = plan.slabs;
    const int threads = omp_get_max_threads();
    std::vector<std::unique_ptr<Node4[]>> local{std::size_t(threads)};
    std::vector<int> z0(threads), planes(threads);
#pragma omp parallel num_threads(threads)
    {
        const int t = omp_get_thread_num();
        const int s0 = t * ns / threads, s1 = (t + 1) * ns / threads;
        const int lo = int(std::int64_t(s0) * n / ns) - 2, hi = int(std::int64_t(s1) * n / ns) + 2;
        z0[t] = lo;
        planes[t] = hi - lo;
        std::vector<int> planeOf(std::size_t(n), 0);
        for (int z = lo; z < hi; ++z) planeOf[std::size_t(((z % n) + n) % n)] = z - lo;
        const std::size_t size = std::size_t(planes[t]) * std::size_t(number.nxy);
        local[t].reset(new Node4[size]);
        for (std::size_t q = 0; q < size; ++q) local[t][q] = Node4{};
        for (int s = s0; s < s1; ++s)
            scatterParticles<K, Affine>(p, plan, s, g, number, local[t].get(), planeOf.data());
#pragma omp barrier
#pragma omp for schedule(static)
        for (int z = 0; z < n; ++z) {
            Node4* out = acc + std::int64_t(z) * number.nxy;
            for (int u = 0; u < threads; ++u)
                for (int zz = z0[u]; zz < z0[u] + planes[u]; ++zz) {
                    if (((zz % n) + n) % n != z) continue;
                    const Node4* in = local[u].get() + std::int64_t(zz - z0[u]) * number.nxy;
                    for (std::int64_t c = 0; c < number.nxy; ++c) out[c] += in[c];
                }
        }
    }
}

template <class K, bool Affine>
void scatterAll(const ParticleSet& p, const StencilGrid& g, const NodeNumbering& number,
                Node4* acc) {
    if (std::getenv("P2G_BUFFERS")) return scatterBuffered<K, Affine>(p, g, number, acc);
    const SlabPlan plan = planSlabs(p, g);
    for (int colour = 0; colour < 2; ++colour) {
#pragma omp parallel for schedule(dynamic, 1)
        for (int s = colour; s < plan.slabs; s += 2)
            scatterParticles<K, Affine>(p, plan, s, g, number, acc);
    }
}

constexpr int lanesFor(TransferScheme s) { return s == TransferScheme::blend ? 8 : 4; }

// The gathers of every scheme in one loop body; the scheme is a template argument so each
// instantiation keeps only its own arithmetic. Node lanes: pic and apic (vNew, 0), flip
// (vNew - vOld, 0), blend (vNew, 0, vNew - vOld, 0).
template <class K, TransferScheme S>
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
        computeStencil<K, gradient>(g, {x0[i], x1[i], x2[i]}, st);
        NodeValues<L> sum;
        Node4 bc[3]; // apic: column e of B_p (of C_p for the linear kernel)
        if constexpr (apic) {
            double m[3][W]; // moment weights: w (x_i - x_p) per axis, or dw for the linear kernel
            for (int d = 0; d < 3; ++d)
                for (int a = 0; a < W; ++a)
                    m[d][a] = gradient ? st.dw[d][a] : st.w[d][a] * st.offset[d][a];
            sum = gatherSumAndMoments(nodes, number, st, m, bc);
        } else {
            sum = gatherSum(nodes, number, st);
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
                  const NodeValues<lanesFor(S)>* nodes, double flipRatio) {
    const NodeNumbering number(grid);
    withBSpline(kernel, [&](auto k) { gatherAll<decltype(k), S>(p, g, number, nodes, flipRatio); });
}

// m_i and (mv)_i of every node, interleaved.
NodeBuffer4 accumulate(const ParticleSet& p, KernelType kernel, bool withAffine, const Grid& grid) {
    if (withAffine && !p.hasAffine())
        throw std::invalid_argument("particleToGrid: withAffine needs particles carrying C_p");
    const StencilGrid g(grid);
    const NodeNumbering number(grid);
    NodeBuffer4 acc = makeNodeBuffer<4>(grid, [](int, int, int, Node4&) {});
    withBSpline(kernel, [&](auto k) {
        using K = decltype(k);
        if (withAffine)
            scatterAll<K, true>(p, g, number, acc.data());
        else
            scatterAll<K, false>(p, g, number, acc.data());
    });
    return acc;
}

// Writes m_i, and (mv)_i or v_i = (mv)_i / m_i (0 where m_i = 0), into the fields.
void writeNodes(const NodeBuffer4& acc, bool asVelocity, ScalarField& gridMass,
                VectorField& gridVector) {
    const Grid& grid = gridVector.grid();
    const NodeNumbering number(grid);
    if (gridMass.ghosts() > 0) gridMass.fill(0.0);
    if (gridVector.ghosts() > 0) gridVector.fill(0.0);
    const auto m = gridMass.view();
    const auto u = gridVector.view();
    parallelFor(grid.global(), [&](int i, int j, int k) {
        const Node4& n = acc[std::size_t(number(i, j, k))];
        m(i, j, k) = n[0];
        for (int c = 0; c < 3; ++c)
            u(i, j, k, c) = !asVelocity ? n[c + 1] : n[0] > 0.0 ? n[c + 1] / n[0] : 0.0;
    });
}

void requireTransferFields(const ScalarField& gridMass, const VectorField& gridVector) {
    requireWholeGrid(gridVector, 3, gridVector.grid(), "particleToGrid: momentum or velocity");
    requireWholeGrid(gridMass, 1, gridVector.grid(), "particleToGrid: mass");
}

} // namespace

void particleToGridMomentum(const ParticleSet& p, KernelType kernel, bool withAffine,
                            ScalarField& gridMass, VectorField& gridMomentum) {
    requireTransferFields(gridMass, gridMomentum);
    writeNodes(accumulate(p, kernel, withAffine, gridMomentum.grid()), false, gridMass,
               gridMomentum);
}

void particleToGrid(const ParticleSet& p, KernelType kernel, bool withAffine, ScalarField& gridMass,
                    VectorField& gridVelocity) {
    requireTransferFields(gridMass, gridVelocity);
    writeNodes(accumulate(p, kernel, withAffine, gridVelocity.grid()), true, gridMass,
               gridVelocity);
}

void velocityFromMomentum(const ScalarField& gridMass, const VectorField& gridMomentum,
                          VectorField& gridVelocity) {
    const Grid& grid = gridMomentum.grid();
    requireWholeGrid(gridMomentum, 3, grid, "velocityFromMomentum: momentum");
    requireWholeGrid(gridMass, 1, grid, "velocityFromMomentum: mass");
    requireWholeGrid(gridVelocity, 3, grid, "velocityFromMomentum: velocity");
    const auto m = gridMass.view();
    const auto mv = gridMomentum.view();
    const auto u = gridVelocity.view();
    parallelFor(grid.global(), [&](int i, int j, int k) {
        const double mi = m(i, j, k);
        for (int c = 0; c < 3; ++c) u(i, j, k, c) = mi > 0.0 ? mv(i, j, k, c) / mi : 0.0;
    });
}

void gridToParticle(ParticleSet& p, KernelType kernel, TransferScheme scheme, double flipRatio,
                    const VectorField& vNew, const VectorField& vOld) {
    const Grid& grid = vNew.grid();
    requireWholeGrid(vNew, 3, grid, "gridToParticle: vNew");
    if (scheme == TransferScheme::flip || scheme == TransferScheme::blend)
        requireWholeGrid(vOld, 3, grid, "gridToParticle: vOld");
    if (scheme == TransferScheme::blend && !(flipRatio >= 0.0 && flipRatio <= 1.0))
        throw std::invalid_argument("gridToParticle: flipRatio must lie in [0, 1], got " +
                                    std::to_string(flipRatio));
    if (scheme == TransferScheme::apic && !p.hasAffine())
        throw std::invalid_argument("gridToParticle: apic needs particles carrying C_p");
    const StencilGrid g(grid);
    const auto un = vNew.view();
    const auto uo = vOld.view();
    switch (scheme) {
    case TransferScheme::pic:
    case TransferScheme::apic: {
        const auto nodes = makeNodeBuffer<4>(grid, [&](int i, int j, int k, Node4& n) {
            for (int c = 0; c < 3; ++c) n[c] = un(i, j, k, c);
        });
        if (scheme == TransferScheme::pic)
            gatherScheme<TransferScheme::pic>(p, kernel, g, grid, nodes.data(), flipRatio);
        else
            gatherScheme<TransferScheme::apic>(p, kernel, g, grid, nodes.data(), flipRatio);
        break;
    }
    case TransferScheme::flip: {
        const auto nodes = makeNodeBuffer<4>(grid, [&](int i, int j, int k, Node4& n) {
            for (int c = 0; c < 3; ++c) n[c] = un(i, j, k, c) - uo(i, j, k, c);
        });
        gatherScheme<TransferScheme::flip>(p, kernel, g, grid, nodes.data(), flipRatio);
        break;
    }
    case TransferScheme::blend: {
        const auto nodes = makeNodeBuffer<8>(grid, [&](int i, int j, int k, Simd8& n) {
            for (int c = 0; c < 3; ++c) {
                n[c] = un(i, j, k, c);
                n[4 + c] = un(i, j, k, c) - uo(i, j, k, c);
            }
        });
        gatherScheme<TransferScheme::blend>(p, kernel, g, grid, nodes.data(), flipRatio);
        break;
    }
    }
}

} // namespace fieldkit
