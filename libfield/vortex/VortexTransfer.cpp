// Spreading, sampling and remeshing of the vortex methods, on the stencil and node-buffer
// machinery of libfield/particles.
#include "vortex/VortexTransfer.hpp"

#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "core/Error.hpp"

#include "core/Loop.hpp"
#include "parallel/Halo.hpp"
#include "particles/Gather.hpp"
#include "particles/NodeBuffer.hpp"
#include "particles/SlabPlan.hpp"
#include "particles/Stencil.hpp"
#include "particles/Transfer.hpp"

namespace fieldkit::vortex {

namespace {

using Node4 = NodeValues<4>;
// u (3) and ∇u (9) of a node as two 8-lane vectors, four lanes spare. (As one 16-lane vector
// type GCC went through the stack for every operation: 308 ns per point for the M4′ gather at
// 32³ and 64³ alike, docs/performance/vortex3d.md.)
struct Node16 {
    Simd8 lo, hi; // values 0-7, 8-15
    double get(int c) const { return c < 8 ? lo[c] : hi[c - 8]; }
    void set(int c, double v) {
        if (c < 8)
            lo[c] = v;
        else
            hi[c - 8] = v;
    }
    Node16& operator+=(const Node16& o) {
        lo += o.lo;
        hi += o.hi;
        return *this;
    }
    friend Node16 operator*(double w, const Node16& n) { return {w * n.lo, w * n.hi}; }
};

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
        throw RunError("with -parallel, " + std::to_string(outside) +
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

// A 3-component field's node values (u v w and a spare lane per node) in x rows padded on both
// sides by periodic copies: the W entries of a footprint along x are then W consecutive nodes of
// one row, read two nodes at a time as 8-lane vectors (half the loads and multiply-adds of one
// node at a time). Rows are numbered (k − first) ny + j over the planes first .. last (the
// whole grid, or a slab with its ghost planes, z unwrapped).
struct PaddedRows {
    static constexpr int pad = 3; // W/2 of the widest kernel: footprints start at x ≥ −W/2
    int nx = 0, ny = 0;
    std::int64_t rowLength = 0; // nodes per row
    NodeBuffer4 nodes;

    PaddedRows(const Field<double>& f, int first, int last)
        : nx(f.grid().cells(0)), ny(f.grid().cells(1)), rowLength(nx + 2 * pad),
          nodes(std::size_t(rowLength) * std::size_t(ny) * std::size_t(last - first + 1)) {
        const auto v = f.view();
        const Box planes{{0, 0, first}, {nx - 1, ny - 1, last}};
        parallelForRows(planes, [&](int j, int k) {
            Node4* row = nodes.data() + (std::int64_t(k - first) * ny + j) * rowLength + pad;
            for (int i = 0; i < nx; ++i)
                row[i] = Node4{v(i, j, k, 0), v(i, j, k, 1), v(i, j, k, 2), 0.0};
            for (int i = 1; i <= pad; ++i) { // the periodic copies (pad <= nx or not)
                row[-i] = row[((-i % nx) + nx) % nx];
                row[nx - 1 + i] = row[(i - 1) % nx];
            }
        });
    }

    // Σ_i w_ip f_i for a stencil whose z entries are plane numbers from `first`.
    template <int W>
    void gather(const Stencil<W>& st, double& u, double& v, double& w) const {
        static_assert(W % 2 == 0 && W / 2 <= pad);
        using Pair = double __attribute__((vector_size(8 * sizeof(double))));
        Pair wx[W / 2]; // lanes 0-3 weigh entry 2m, lanes 4-7 entry 2m + 1
        for (int m = 0; m < W / 2; ++m) {
            const double a = st.w[0][2 * m], b = st.w[0][2 * m + 1];
            wx[m] = Pair{a, a, a, a, b, b, b, b};
        }
        const double* base = reinterpret_cast<const double*>(nodes.data() + pad + st.base[0]);
        // One accumulator per y entry, summed over the planes: W short chains of dependent
        // multiply-adds instead of one of W² (the latency, not the loads, bounded the gather).
        Pair column[W] = {};
        for (int c = 0; c < W; ++c) {
            const std::int64_t plane = std::int64_t(st.node[2][c]) * ny;
            for (int b = 0; b < W; ++b) {
                const double* row = base + 4 * (plane + st.node[1][b]) * rowLength;
                Pair line = {};
                for (int m = 0; m < W / 2; ++m) {
                    Pair n;
                    std::memcpy(&n, row + 8 * m, sizeof n); // an unaligned vector load
                    line += wx[m] * n;
                }
                column[b] += st.w[2][c] * line;
            }
        }
        Pair sum = {};
        for (int b = 0; b < W; ++b) sum += st.w[1][b] * column[b];
        u = sum[0] + sum[4];
        v = sum[1] + sum[5];
        w = sum[2] + sum[6];
    }
};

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

namespace {

// ω_i = α_i / ΔV on the cell centres just after a remesh, else particles/' scatter.
bool spreadOrCopy(const ParticleSet& p, VectorField& omega) {
    const Grid& grid = omega.grid();
    const double invVolume = 1.0 / grid.cellVolume();
    if (!onCellCentres(grid, p.x)) return spreadToGrid<M4PrimeKernel>(p, p.alpha, invVolume, omega);
    const NodeNumbering number(grid);
    const Box cells = grid.local();
    const auto w = omega.view();
    parallelFor(cells, [&](int i, int j, int k) {
        const std::size_t q = std::size_t(number(i, j, k - cells.lo[2]));
        for (int c = 0; c < 3; ++c) w(i, j, k, c) = p.alpha[std::size_t(c)][q] * invVolume;
    });
    return true;
}

} // namespace

void spreadVorticity(const ParticleSet& p, const parallel::SlabDecomposition& slabs,
                     const parallel::Communicator& comm, VectorField& omega) {
    requireSlab(omega, 3, "omega");
    if (!p.hasCirculation()) throw std::invalid_argument("spreadVorticity: particles lack alpha");
    if (!comm.isParallel()) {
        spreadOrCopy(p, omega);
        return;
    }
    const int ghosts = vicGhostPlanes();
    VectorField spread(omega.grid(), 3, ghosts, "omegaSpread"); // zero, ghosts included
    const bool inside = spreadOrCopy(p, spread);
    // Every rank takes part in the exchange, whichever path it took above.
    if (!comm.allTrue(inside))
        throw RunError("with -parallel, a point's kernel footprint reaches beyond the " +
                       std::to_string(ghosts) +
                       " ghost planes of a slab; reduce maxCo or deltaT (Courant number <= 1)");
    parallel::addGhostsToOwners(spread, slabs, comm);
    const auto from = spread.view();
    const auto to = omega.view();
    parallelFor(omega.interior(), [&](int i, int j, int k) {
        for (int c = 0; c < 3; ++c) to(i, j, k, c) = from(i, j, k, c);
    });
}

void spreadVorticity(const ParticleSet& p, VectorField& omega) {
    const auto serial = parallel::Communicator::serial();
    spreadVorticity(p, parallel::SlabDecomposition(omega.grid(), serial), serial, omega);
}

void sampleVector(const SampledField& f, InterpolationKernel kernel, const PointArrays& x,
                  PointArrays& values) {
    VectorSampler(f).sample(kernel, x, values);
}

void sampleVector(const VectorField& f, InterpolationKernel kernel, const PointArrays& x,
                  PointArrays& values) {
    const auto serial = parallel::Communicator::serial();
    sampleVector(SampledField(f, 0, parallel::SlabDecomposition(f.grid(), serial), serial), kernel,
                 x, values);
}

VectorSampler::VectorSampler(const SampledField& f) : f_(f.field()), onSlab_(f.onSlab()) {
    if (onSlab_)
        requireSlab(f_, 3, "the sampled field");
    else
        requireWholeGrid(f_, 3, "the sampled field");
}

VectorSampler::~VectorSampler() = default;

void VectorSampler::sample(InterpolationKernel kernel, const PointArrays& x,
                           PointArrays& values) const {
    requireSameSize(x);
    if (onCellCentres(f_.grid(), x)) {
        copyNodeValues(f_, values);
        return;
    }
    const int first = onSlab_ ? f_.allocated().lo[2] : 0;
    const int last = onSlab_ ? f_.allocated().hi[2] : f_.grid().cells(2) - 1;
    if (!rows_) rows_ = std::make_unique<PaddedRows>(f_, first, last);
    const PaddedRows& rows = *rows_;
    const StencilGrid g(f_.grid());
    const std::size_t np = x[0].size();
    for (auto& a : values) a.resize(np);
    double* u = values[0].data();
    double* v = values[1].data();
    double* w = values[2].data();
    int outside = 0;
    withInterpolationKernel(kernel, [&](auto kern) {
        using K = decltype(kern);
        if (!onSlab_) {
#pragma omp parallel for schedule(static)
            for (std::size_t q = 0; q < np; ++q) {
                Stencil<K::width> st;
                computeStencil<K>(g, {x[0][q], x[1][q], x[2][q]}, st);
                rows.gather(st, u[q], v[q], w[q]);
            }
            return;
        }
        const SlabPlanes planes(f_);
#pragma omp parallel for schedule(static) reduction(+ : outside)
        for (std::size_t q = 0; q < np; ++q) {
            Stencil<K::width> st;
            if (!planes.stencil<K>(g, {x[0][q], x[1][q], x[2][q]}, st)) {
                ++outside;
                continue;
            }
            rows.gather(st, u[q], v[q], w[q]);
        }
    });
    requireInside(outside, f_.ghosts());
}

int slabGhostPlanes(InterpolationKernel kernel) {
    return withInterpolationKernel(kernel, [](auto k) { return decltype(k)::width / 2 + 1; });
}

int vicGhostPlanes() { return M4PrimeKernel::width / 2 + 2; }

namespace {

// sampleVelocityAndGradient on the slab: u and gradU hold the rank's planes and the same number
// of ghost planes.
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
        for (int c = 0; c < 3; ++c) n.set(c, uv(i, j, k, c));
        for (int c = 0; c < 9; ++c) n.set(3 + c, gv(i, j, k, c));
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
        for (int c = 0; c < 3; ++c) out.u[std::size_t(c)][q] = s.get(c);
        for (int c = 0; c < 9; ++c) out.grad[std::size_t(c)][q] = s.get(3 + c);
    }
    requireInside(outside, u.ghosts());
}

} // namespace

void sampleVelocityAndGradient(const SampledField& u, const SampledField& gradU,
                               const PointArrays& x, VelocitySamples& out) {
    if (u.onSlab() || gradU.onSlab())
        return sampleVelocityAndGradientOnSlab(u.field(), gradU.field(), x, out);
    sampleVelocityAndGradient(u.field(), gradU.field(), x, out);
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
        for (int c = 0; c < 3; ++c) n.set(c, uv(i, j, k, c));
        for (int c = 0; c < 9; ++c) n.set(3 + c, gv(i, j, k, c));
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
        for (int c = 0; c < 3; ++c) out.u[std::size_t(c)][q] = s.get(c);
        for (int c = 0; c < 9; ++c) out.grad[std::size_t(c)][q] = s.get(3 + c);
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
