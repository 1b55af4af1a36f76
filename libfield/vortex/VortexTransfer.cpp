// Spreading, sampling and remeshing of the vortex methods, on the stencil and node-buffer
// machinery of libfield/particles.
#include "vortex/VortexTransfer.hpp"

#include <stdexcept>
#include <string>

#include "core/Error.hpp"

#include "core/Loop.hpp"
#include "particles/Gather.hpp"
#include "particles/NodeBuffer.hpp"
#include "particles/SlabPlan.hpp"
#include "particles/Stencil.hpp"

namespace fieldkit::vortex {

namespace {

using Node4 = NodeValues<4>;
// u (3) and ∇u (9) of a node in one vector, four lanes spare (GCC splits it into native ones).
using Node16 = double __attribute__((vector_size(16 * sizeof(double))));

void requireWholeGrid(const Field<double>& f, int components, const char* what) {
    if (f.components() != components || !(f.interior() == f.grid().global()))
        throw std::invalid_argument(std::string("vortex: ") + what + " must have " +
                                    std::to_string(components) + " components on the whole grid");
}

void requireSameSize(const PointArrays& x) {
    if (x[1].size() != x[0].size() || x[2].size() != x[0].size())
        throw std::invalid_argument("vortex: point arrays of different lengths");
}

// values[c][q] = f_c at node q, for sampled fields the points of which are the cell centres.
// On a slab (a parallel run) node q counts the slab's cells, its first plane q = 0.
template <std::size_t N>
void copyNodeValues(const Field<double>& f, std::array<std::vector<double>, N>& values) {
    const Grid& grid = f.grid();
    const NodeNumbering number(grid);
    const auto v = f.view();
    const Box cells = grid.local();
    for (auto& a : values) a.resize(std::size_t(cells.count()));
    parallelFor(cells, [&](int i, int j, int k) {
        const std::size_t q = std::size_t(number(i, j, k - cells.lo[2]));
        for (std::size_t c = 0; c < N; ++c) values[c][q] = v(i, j, k, int(c));
    });
}

} // namespace

bool onCellCentres(const Grid& grid, const PointArrays& x) {
    const Box cells = grid.local();
    if (x[0].size() != std::size_t(cells.count())) return false;
    const NodeNumbering number(grid);
    for (int k = cells.lo[2]; k <= cells.hi[2]; ++k) // serial, early exit: moved points fail
        for (int j = cells.lo[1]; j <= cells.hi[1]; ++j)
            for (int i = cells.lo[0]; i <= cells.hi[0]; ++i) {
                const std::size_t q = std::size_t(number(i, j, k - cells.lo[2]));
                const Vec3 c = grid.cellCentre(i, j, k);
                if (x[0][q] != c[0] || x[1][q] != c[1] || x[2][q] != c[2]) return false;
            }
    return true;
}

void spreadVorticity(const ParticleSet& p, VectorField& omega) {
    requireWholeGrid(omega, 3, "omega");
    if (!p.hasCirculation()) throw std::invalid_argument("spreadVorticity: particles lack alpha");
    const Grid& grid = omega.grid();
    const NodeNumbering number(grid);
    const double invVolume = 1.0 / grid.cellVolume();
    if (onCellCentres(grid, p.x)) {
        auto w = omega.view();
        parallelFor(grid.global(), [&](int i, int j, int k) {
            const std::size_t q = std::size_t(number(i, j, k));
            for (int c = 0; c < 3; ++c) w(i, j, k, c) = p.alpha[std::size_t(c)][q] * invVolume;
        });
        return;
    }
    const StencilGrid g(grid);
    NodeBuffer4 acc = makeNodeBuffer<4>(grid, [](int, int, int, Node4&) {});
    const SlabPlan plan = planSlabs(p, g);
    const double* x0 = p.x[0].data();
    const double* x1 = p.x[1].data();
    const double* x2 = p.x[2].data();
    const double* a0 = p.alpha[0].data();
    const double* a1 = p.alpha[1].data();
    const double* a2 = p.alpha[2].data();
    constexpr int W = M4PrimeKernel::width;
    for (int colour = 0; colour < 2; ++colour) {
#pragma omp parallel for schedule(dynamic, 1)
        for (int s = colour; s < plan.slabs; s += 2)
            for (std::size_t q = plan.begin[std::size_t(s)]; q < plan.begin[std::size_t(s) + 1];
                 ++q) {
                const std::size_t i = plan.particle(q);
                Stencil<W> st;
                computeStencil<M4PrimeKernel>(g, {x0[i], x1[i], x2[i]}, st);
                const Node4 a = Node4{a0[i], a1[i], a2[i], 0.0} * invVolume;
                for (int c = 0; c < W; ++c) {
                    const std::int64_t oz = st.node[2][c] * number.nxy;
                    for (int b = 0; b < W; ++b) {
                        Node4* row = acc.data() + oz + st.node[1][b] * number.nx;
                        const Node4 ayz = (st.w[2][c] * st.w[1][b]) * a;
                        for (int e = 0; e < W; ++e) row[st.node[0][e]] += st.w[0][e] * ayz;
                    }
                }
            }
    }
    const auto w = omega.view();
    parallelFor(grid.global(), [&](int i, int j, int k) {
        const Node4& n = acc[std::size_t(number(i, j, k))];
        for (int c = 0; c < 3; ++c) w(i, j, k, c) = n[c];
    });
}

void sampleVector(const VectorField& f, InterpolationKernel kernel, const PointArrays& x,
                  PointArrays& values) {
    requireWholeGrid(f, 3, "the sampled field");
    requireSameSize(x);
    const Grid& grid = f.grid();
    if (onCellCentres(grid, x)) {
        copyNodeValues(f, values);
        return;
    }
    const auto v = f.view();
    const NodeBuffer4 nodes = makeNodeBuffer<4>(grid, [&](int i, int j, int k, Node4& n) {
        n = Node4{v(i, j, k, 0), v(i, j, k, 1), v(i, j, k, 2), 0.0};
    });
    const StencilGrid g(grid);
    const NodeNumbering number(grid);
    const std::size_t np = x[0].size();
    for (auto& a : values) a.resize(np);
    withInterpolationKernel(kernel, [&](auto k) {
        using K = decltype(k);
#pragma omp parallel for schedule(static)
        for (std::size_t q = 0; q < np; ++q) {
            Stencil<K::width> st;
            computeStencil<K>(g, {x[0][q], x[1][q], x[2][q]}, st);
            Node4 s;
            gatherSum(nodes.data(), number, st, s);
            for (int c = 0; c < 3; ++c) values[std::size_t(c)][q] = s[c];
        }
    });
}

int slabGhostPlanes(InterpolationKernel kernel) {
    return withInterpolationKernel(kernel, [](auto k) { return decltype(k)::width / 2 + 1; });
}

void sampleVectorOnSlab(const VectorField& f, InterpolationKernel kernel, const PointArrays& x,
                        PointArrays& values) {
    const Grid& grid = f.grid();
    if (f.components() != 3 || !(f.interior() == grid.local()))
        throw std::invalid_argument("vortex: the sampled field must have 3 components on the slab");
    requireSameSize(x);
    if (onCellCentres(grid, x)) {
        copyNodeValues(f, values);
        return;
    }
    // The node buffer holds the slab and its ghost planes: plane k at (k − first) nx ny.
    const Box all = f.allocated();
    const int first = all.lo[2], last = all.hi[2];
    const auto v = f.view();
    const NodeNumbering number(grid);
    NodeBuffer4 nodes(std::size_t(number.nxy) * std::size_t(last - first + 1));
    for (int k = first; k <= last; ++k)
        for (int j = 0; j < grid.cells(1); ++j)
            for (int i = 0; i < grid.cells(0); ++i)
                nodes[std::size_t(number(i, j, k - first))] =
                    Node4{v(i, j, k, 0), v(i, j, k, 1), v(i, j, k, 2), 0.0};
    const StencilGrid g(grid);
    const StencilAxis& z = g.axis[2];
    const std::size_t np = x[0].size();
    for (auto& a : values) a.resize(np);
    int outside = 0;
    withInterpolationKernel(kernel, [&](auto kern) {
        using K = decltype(kern);
        // z is not wrapped: the base of s + n (s ≥ −n, so K::base's truncation is a floor).
        const int shift = z.n;
#pragma omp parallel for schedule(static) reduction(+ : outside)
        for (std::size_t q = 0; q < np; ++q) {
            Stencil<K::width> st;
            computeStencil<K>(g, {x[0][q], x[1][q], x[2][q]}, st);
            const double s = (x[2][q] - z.origin) * z.invSpacing;
            const int base = K::base(s + shift) - shift;
            K::weights(s - 0.5 - base, st.w[2]);
            if (base < first || base + K::width - 1 > last) {
                ++outside;
                continue;
            }
            for (int a = 0; a < K::width; ++a) st.node[2][a] = base + a - first;
            Node4 sum;
            gatherSum(nodes.data(), number, st, sum);
            for (int c = 0; c < 3; ++c) values[std::size_t(c)][q] = sum[c];
        }
    });
    if (outside > 0)
        throw RunError("vortex3d -parallel: " + std::to_string(outside) +
                       " back-traced points reach beyond the " + std::to_string(f.ghosts()) +
                       " ghost planes of a slab; reduce maxCo or deltaT (Courant number <= 1)");
}

void sampleVelocityAndGradient(const VectorField& u, const GradientField& gradU,
                               const PointArrays& x, VelocitySamples& out) {
    requireWholeGrid(u, 3, "u");
    requireWholeGrid(gradU, 9, "gradU");
    requireSameSize(x);
    const Grid& grid = u.grid();
    if (onCellCentres(grid, x)) {
        copyNodeValues(u, out.u);
        copyNodeValues(gradU, out.grad);
        return;
    }
    const auto uv = u.view();
    const auto gv = gradU.view();
    NodeBuffer<Node16> nodes(std::size_t(grid.cellCount()));
    const NodeNumbering number(grid);
    parallelFor(grid.global(), [&](int i, int j, int k) {
        Node16& n = nodes[std::size_t(number(i, j, k))];
        n = Node16{};
        for (int c = 0; c < 3; ++c) n[c] = uv(i, j, k, c);
        for (int c = 0; c < 9; ++c) n[3 + c] = gv(i, j, k, c);
    });
    const StencilGrid g(grid);
    const std::size_t np = x[0].size();
    for (auto& a : out.u) a.resize(np);
    for (auto& a : out.grad) a.resize(np);
    constexpr int W = M4PrimeKernel::width;
#pragma omp parallel for schedule(static)
    for (std::size_t q = 0; q < np; ++q) {
        Stencil<W> st;
        computeStencil<M4PrimeKernel>(g, {x[0][q], x[1][q], x[2][q]}, st);
        Node16 s;
        gatherSum(nodes.data(), number, st, s);
        for (int c = 0; c < 3; ++c) out.u[std::size_t(c)][q] = s[c];
        for (int c = 0; c < 9; ++c) out.grad[std::size_t(c)][q] = s[3 + c];
    }
}

void particlesOnGrid(const VectorField& omega, const VectorField& u, double rho, ParticleSet& p) {
    requireWholeGrid(omega, 3, "omega");
    requireWholeGrid(u, 3, "u");
    const Grid& grid = omega.grid();
    const NodeNumbering number(grid);
    const double volume = grid.cellVolume();
    if (!p.hasCirculation()) p.enableCirculation();
    p.resize(std::size_t(grid.cellCount()));
    const auto w = omega.view();
    const auto uv = u.view();
    parallelFor(grid.global(), [&](int i, int j, int k) {
        const std::size_t q = std::size_t(number(i, j, k));
        const Vec3 x = grid.cellCentre(i, j, k);
        for (int c = 0; c < 3; ++c) {
            p.x[std::size_t(c)][q] = x[c];
            p.v[std::size_t(c)][q] = uv(i, j, k, c);
            p.alpha[std::size_t(c)][q] = w(i, j, k, c) * volume;
        }
        p.mass[q] = rho * volume;
    });
}

} // namespace fieldkit::vortex
