// Spreading, sampling and remeshing of the vortex methods, on the stencil and node-buffer
// machinery of libfield/particles.
#include "vortex/VortexTransfer.hpp"

#include <stdexcept>
#include <string>

#include "core/Error.hpp"

#include "core/Loop.hpp"
#include "parallel/Halo.hpp"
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

void requireSlab(const Field<double>& f, int components, const char* what) {
    if (f.components() != components || !(f.interior() == f.grid().local()))
        throw std::invalid_argument(std::string("vortex: ") + what + " must have " +
                                    std::to_string(components) + " components on the slab");
}

void requireInside(int outside, int ghosts) {
    if (outside > 0)
        throw RunError("vortex3d -parallel: " + std::to_string(outside) +
                       " points' kernel footprints reach beyond the " + std::to_string(ghosts) +
                       " ghost planes of a slab; reduce maxCo or deltaT (Courant number <= 1)");
}

// A slab field's planes and ghost planes as one node buffer: plane k (global index, ghosts
// included) at (k − first) nx ny, x and y within the grid (wrapped), z unwrapped.
struct SlabPlanes {
    int first = 0, last = 0;
    Index3 n;
    explicit SlabPlanes(const Field<double>& f)
        : first(f.allocated().lo[2]), last(f.allocated().hi[2]), n(f.grid().cells()) {}

    // f(i, j, k, node) over every node of the buffer, k global.
    template <class F>
    void forEachNode(F&& f) const {
        const std::int64_t nxy = std::int64_t(n[0]) * n[1];
#pragma omp parallel for schedule(static)
        for (int k = first; k <= last; ++k)
            for (int j = 0; j < n[1]; ++j)
                for (int i = 0; i < n[0]; ++i)
                    f(i, j, k, std::size_t((k - first) * nxy + std::int64_t(j) * n[0] + i));
    }
    // A buffer with each node zeroed, then set by set(i, j, k, value).
    template <class V, class F>
    NodeBuffer<V> buffer(F&& set) const {
        NodeBuffer<V> b{std::size_t(n[0]) * std::size_t(n[1]) * std::size_t(last - first + 1)};
        forEachNode([&](int i, int j, int k, std::size_t q) {
            b[q] = V{};
            set(i, j, k, b[q]);
        });
        return b;
    }
    // The stencil of a point with its z entries unwrapped into the buffer; false when the
    // footprint reaches beyond the ghost planes (or z is not finite).
    template <class K>
    bool stencil(const StencilGrid& g, const double (&x)[3], Stencil<K::width>& st) const {
        computeStencil<K>(g, x, st);
        const StencilAxis& z = g.axis[2];
        const double s = (x[2] - z.origin) * z.invSpacing;
        // Beyond these a footprint is outside anyway (NaN too); within, s + shift > 0, so
        // K::base's truncation is a floor.
        if (!(s > first - 2 && s < last + 2)) return false;
        const int shift = 2 - first;
        const int base = K::base(s + shift) - shift;
        if (base < first || base + K::width - 1 > last) return false;
        K::weights(s - 0.5 - base, st.w[2]);
        for (int a = 0; a < K::width; ++a) st.node[2][a] = base + a - first;
        return true;
    }
};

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

int vicGhostPlanes() { return M4PrimeKernel::width / 2 + 2; }

void sampleVectorOnSlab(const VectorField& f, InterpolationKernel kernel, const PointArrays& x,
                        PointArrays& values) {
    requireSlab(f, 3, "the sampled field");
    requireSameSize(x);
    if (onCellCentres(f.grid(), x)) {
        copyNodeValues(f, values);
        return;
    }
    const SlabPlanes planes(f);
    const auto v = f.view();
    const NodeBuffer4 nodes = planes.buffer<Node4>([&](int i, int j, int k, Node4& n) {
        n = Node4{v(i, j, k, 0), v(i, j, k, 1), v(i, j, k, 2), 0.0};
    });
    const StencilGrid g(f.grid());
    const NodeNumbering number(f.grid());
    const std::size_t np = x[0].size();
    for (auto& a : values) a.resize(np);
    int outside = 0;
    withInterpolationKernel(kernel, [&](auto kern) {
        using K = decltype(kern);
#pragma omp parallel for schedule(static) reduction(+ : outside)
        for (std::size_t q = 0; q < np; ++q) {
            Stencil<K::width> st;
            if (!planes.stencil<K>(g, {x[0][q], x[1][q], x[2][q]}, st)) {
                ++outside;
                continue;
            }
            Node4 sum;
            gatherSum(nodes.data(), number, st, sum);
            for (int c = 0; c < 3; ++c) values[std::size_t(c)][q] = sum[c];
        }
    });
    requireInside(outside, f.ghosts());
}

void spreadVorticityOnSlab(const ParticleSet& p, int ghosts,
                           const parallel::SlabDecomposition& slabs,
                           const parallel::Communicator& comm, VectorField& omega) {
    requireSlab(omega, 3, "omega");
    if (!p.hasCirculation()) throw std::invalid_argument("spreadVorticity: particles lack alpha");
    const Grid& grid = omega.grid();
    const double invVolume = 1.0 / grid.cellVolume();
    VectorField spread(grid, 3, ghosts, "omegaSpread"); // zero, ghosts included
    const SlabPlanes planes(spread);
    const NodeNumbering number(grid);
    const Box cells = grid.local();
    int outside = 0;
    if (onCellCentres(grid, p.x)) { // just remeshed: the node values, as serially
        const auto w = spread.view();
        parallelFor(cells, [&](int i, int j, int k) {
            const std::size_t q = std::size_t(number(i, j, k - cells.lo[2]));
            for (int c = 0; c < 3; ++c) w(i, j, k, c) = p.alpha[std::size_t(c)][q] * invVolume;
        });
    } else {
        // The serial scatter's race-free colouring (SlabPlan.hpp) holds on the slab's buffer
        // too: its entries image distinct grid nodes for footprints of distinct nodes.
        NodeBuffer4 acc = planes.buffer<Node4>([](int, int, int, Node4&) {});
        const StencilGrid g(grid);
        const SlabPlan plan = planSlabs(p, g);
        constexpr int W = M4PrimeKernel::width;
        for (int colour = 0; colour < 2; ++colour) {
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : outside)
            for (int sl = colour; sl < plan.slabs; sl += 2)
                for (std::size_t q = plan.begin[std::size_t(sl)];
                     q < plan.begin[std::size_t(sl) + 1]; ++q) {
                    const std::size_t i = plan.particle(q);
                    Stencil<W> st;
                    if (!planes.stencil<M4PrimeKernel>(g, {p.x[0][i], p.x[1][i], p.x[2][i]}, st)) {
                        ++outside;
                        continue;
                    }
                    const Node4 a =
                        Node4{p.alpha[0][i], p.alpha[1][i], p.alpha[2][i], 0.0} * invVolume;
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
        const auto w = spread.view();
        planes.forEachNode([&](int i, int j, int k, std::size_t n) {
            for (int c = 0; c < 3; ++c) w(i, j, k, c) = acc[n][c];
        });
    }
    // Every rank takes part in the exchange, whichever path it took above.
    outside = int(comm.sum(std::int64_t(outside)));
    requireInside(outside, ghosts);
    parallel::addGhostsToOwners(spread, slabs, comm);
    const auto from = spread.view();
    const auto to = omega.view();
    parallelFor(cells, [&](int i, int j, int k) {
        for (int c = 0; c < 3; ++c) to(i, j, k, c) = from(i, j, k, c);
    });
}

void sampleVelocityAndGradientOnSlab(const VectorField& u, const GradientField& gradU,
                                     const PointArrays& x, VelocitySamples& out) {
    requireSlab(u, 3, "u");
    requireSlab(gradU, 9, "gradU");
    requireSameSize(x);
    if (u.ghosts() != gradU.ghosts())
        throw std::invalid_argument("vortex: u and gradU with different ghost widths");
    const Grid& grid = u.grid();
    if (onCellCentres(grid, x)) {
        copyNodeValues(u, out.u);
        copyNodeValues(gradU, out.grad);
        return;
    }
    const SlabPlanes planes(u);
    const auto uv = u.view();
    const auto gv = gradU.view();
    const NodeBuffer<Node16> nodes = planes.buffer<Node16>([&](int i, int j, int k, Node16& n) {
        for (int c = 0; c < 3; ++c) n[c] = uv(i, j, k, c);
        for (int c = 0; c < 9; ++c) n[3 + c] = gv(i, j, k, c);
    });
    const StencilGrid g(grid);
    const NodeNumbering number(grid);
    const std::size_t np = x[0].size();
    for (auto& a : out.u) a.resize(np);
    for (auto& a : out.grad) a.resize(np);
    constexpr int W = M4PrimeKernel::width;
    int outside = 0;
#pragma omp parallel for schedule(static) reduction(+ : outside)
    for (std::size_t q = 0; q < np; ++q) {
        Stencil<W> st;
        if (!planes.stencil<M4PrimeKernel>(g, {x[0][q], x[1][q], x[2][q]}, st)) {
            ++outside;
            continue;
        }
        Node16 s;
        gatherSum(nodes.data(), number, st, s);
        for (int c = 0; c < 3; ++c) out.u[std::size_t(c)][q] = s[c];
        for (int c = 0; c < 9; ++c) out.grad[std::size_t(c)][q] = s[3 + c];
    }
    requireInside(outside, u.ghosts());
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
    requireSlab(omega, 3, "omega"); // the slab of the whole grid serially
    requireSlab(u, 3, "u");
    const Grid& grid = omega.grid();
    const NodeNumbering number(grid);
    const double volume = grid.cellVolume();
    const Box cells = grid.local();
    if (!p.hasCirculation()) p.enableCirculation();
    p.resize(std::size_t(cells.count()));
    const auto w = omega.view();
    const auto uv = u.view();
    parallelFor(cells, [&](int i, int j, int k) {
        const std::size_t q = std::size_t(number(i, j, k - cells.lo[2]));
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
