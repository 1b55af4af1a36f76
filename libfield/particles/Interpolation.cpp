#include "particles/Interpolation.hpp"

#include <atomic>
#include <cstdint>

#include "particles/FieldChecks.hpp"
#include "particles/Gather.hpp"
#include "particles/NodeBuffer.hpp"
#include "particles/Stencil.hpp"

namespace fieldkit {

namespace {

using Node4 = NodeValues<4>;

template <class K, bool Window>
Vec3 sampleNodes(const StencilGrid& g, const NodeNumbering& number, const Node4* nodes,
                 const double (&x)[3]) {
    Stencil<K::width> st;
    computeStencil<K, false, Window>(g, x, st);
    Node4 sum;
    gatherSum(nodes, number, st, sum);
    return {sum[0], sum[1], sum[2]};
}

NodeBuffer4 velocityNodes(const VectorField& u, const TransferNodes& held) {
    const auto view = u.view();
    return makeNodeBuffer<4>(u.grid(), held.nodes, [&](int i, int j, int k, Node4& n) {
        for (int c = 0; c < 3; ++c) n[c] = view(i, j, k, c);
    });
}

template <class K, bool Window>
void advectThroughGrid(ParticleSet& p, AdvectionScheme scheme, double dt, const VectorField& u,
                       const TransferNodes& held, std::atomic<bool>& outside) {
    const StencilGrid g = held.stencilGrid(u.grid(), outside);
    const NodeNumbering number(u.grid(), held.nodes.lo[2]);
    const NodeBuffer4 nodes = velocityNodes(u, held);
    const std::size_t np = p.size();
    auto at = [&](const Vec3& y) {
        return sampleNodes<K, Window>(g, number, nodes.data(), {y[0], y[1], y[2]});
    };
#pragma omp parallel for schedule(static)
    for (std::size_t q = 0; q < np; ++q) {
        const Vec3 x = p.position(q);
        const Vec3 k1 = at(x);
        const Vec3 k2 = at(x + dt * k1);
        Vec3 step;
        if (scheme == AdvectionScheme::rk2) {
            step = 0.5 * (k1 + k2);
        } else {
            const Vec3 k3 = at(x + 0.25 * dt * (k1 + k2));
            step = (k1 + k2 + 4.0 * k3) / 6.0;
        }
        p.setPosition(q, x + dt * step);
    }
}

} // namespace

Vec3 interpolate(const VectorField& u, KernelType kernel, const Vec3& x) {
    requireWholeGrid(u, 3, u.grid(), "interpolate: u");
    const StencilGrid g(u.grid());
    const auto view = u.view();
    return withBSpline(kernel, [&](auto k) {
        using K = decltype(k);
        constexpr int W = K::width;
        Stencil<W> st;
        computeStencil<K>(g, {x[0], x[1], x[2]}, st);
        Vec3 sum = Vec3::Zero();
        for (int c = 0; c < W; ++c)
            for (int b = 0; b < W; ++b)
                for (int a = 0; a < W; ++a) {
                    const double w = st.w[0][a] * st.w[1][b] * st.w[2][c];
                    for (int d = 0; d < 3; ++d)
                        sum[d] += w * view(st.node[0][a], st.node[1][b], st.node[2][c], d);
                }
        return sum;
    });
}

void interpolate(const VectorField& u, KernelType kernel,
                 const std::array<std::vector<double>, 3>& x,
                 std::array<std::vector<double>, 3>& values) {
    const TransferNodes held = transferNodes(u, 3, "interpolate: u");
    std::atomic<bool> outside{false};
    const StencilGrid g = held.stencilGrid(u.grid(), outside);
    const NodeNumbering number(u.grid(), held.nodes.lo[2]);
    const NodeBuffer4 nodes = velocityNodes(u, held);
    const std::size_t n = x[0].size();
    for (auto& c : values) c.resize(n);
    withBSpline(kernel, [&](auto k) {
        using K = decltype(k);
#pragma omp parallel for schedule(static)
        for (std::size_t q = 0; q < n; ++q) {
            const Vec3 s =
                held.window
                    ? sampleNodes<K, true>(g, number, nodes.data(), {x[0][q], x[1][q], x[2][q]})
                    : sampleNodes<K, false>(g, number, nodes.data(), {x[0][q], x[1][q], x[2][q]});
            for (int c = 0; c < 3; ++c) values[std::size_t(c)][q] = s[c];
        }
    });
    requireInsideWindow(outside, "interpolate");
}

void advect(ParticleSet& p, AdvectionScheme scheme, double dt, const VectorField& u,
            KernelType kernel) {
    if (scheme == AdvectionScheme::forwardEuler) {
        const std::size_t np = p.size();
        for (int c = 0; c < 3; ++c) {
            double* x = p.x[std::size_t(c)].data();
            const double* v = p.v[std::size_t(c)].data();
#pragma omp parallel for schedule(static)
            for (std::size_t q = 0; q < np; ++q) x[q] += dt * v[q];
        }
    } else {
        const TransferNodes held = transferNodes(u, 3, "advect: u");
        std::atomic<bool> outside{false};
        withBSpline(kernel, [&](auto k) {
            if (held.window)
                advectThroughGrid<decltype(k), true>(p, scheme, dt, u, held, outside);
            else
                advectThroughGrid<decltype(k), false>(p, scheme, dt, u, held, outside);
        });
        requireInsideWindow(outside, "advect");
    }
    p.wrapPeriodic(u.grid());
}

} // namespace fieldkit
