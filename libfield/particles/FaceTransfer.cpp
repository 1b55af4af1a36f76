// Particle-grid transfers on the staggered grid (particles/FaceTransfer.hpp): each component in
// its own pass over the particles, on its face lattice, with the cell transfers' scatter
// (particles/Scatter.hpp) and gathers (particles/Gather.hpp) on 2-lane nodes.
#include "particles/FaceTransfer.hpp"

#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "core/Loop.hpp"
#include "particles/FieldChecks.hpp"
#include "particles/Gather.hpp"
#include "particles/NodeBuffer.hpp"
#include "particles/Scatter.hpp"
#include "particles/Stencil.hpp"

namespace fieldkit {

namespace {

using Node2 = NodeValues<2>;

// Component a's lattice: the cells' stencil grid shifted by −dx_a/2 along a, and the nodes it
// holds: the cells', one more along a wall axis a (its upper wall face); a slab window's along z,
// its ghost planes included, beyond a z wall too. A gather's lattice
// (withMirrors) also holds wallMirrors nodes beyond each wall of every wall axis, so that no
// footprint entry near a wall is dropped; its node index is then the field's index + shift.
constexpr int wallMirrors = 2;

struct FaceLattice {
    StencilGrid grid;
    Box nodes; // from 0 on every axis but a slab window's
    NodeNumbering number;
    Index3 shift{0, 0, 0}; // node index − field index
    Index3 span{0, 0, 0};  // field indices on each wall axis: n (cells) or n + 1 (a's faces)
    std::array<bool, 3> wall{false, false, false};
};

FaceLattice faceLattice(const TransferNodes& held, const Grid& cells, int a,
                        std::atomic<bool>& outside, bool withMirrors = false) {
    StencilGrid g = held.stencilGrid(cells, outside);
    g.axis[a].origin -= 0.5 * g.axis[a].spacing;
    Box nodes = held.nodes;
    FaceLattice f{g, nodes, NodeNumbering(nodes)};
    for (int d = 0; d < 3; ++d) {
        StencilAxis& ax = f.grid.axis[d];
        if (ax.periodic) continue;
        if (ax.window) {
            // A slab of -parallel: its ghost planes hold the nodes beyond a z wall, which the
            // mirrors map onto the planes inside, the slab's or its filled ghosts (node index
            // = global index on a window), in the serial order of the axes.
            if (!cells.periodic(d)) {
                f.wall[std::size_t(d)] = true;
                f.span[d] = cells.cells(d) + (d == a ? 1 : 0);
            }
            continue;
        }
        f.wall[std::size_t(d)] = true;
        f.span[d] = cells.cells(d) + (d == a ? 1 : 0);
        const int extra = (d == a ? 1 : 0) + (withMirrors ? 2 * wallMirrors : 0);
        if (extra == 0) continue;
        if (withMirrors) {
            f.shift[d] = wallMirrors;
            ax.origin -= wallMirrors * ax.spacing;
        }
        ax.n += extra;
        ax.sMax = std::nextafter(double(ax.n), 0.0);
        f.nodes.hi[d] += extra;
    }
    f.number = NodeNumbering(f.nodes);
    return f;
}

// Where node `at` of a lattice lies in the field: a stored face (sign 1, offset 0), the unstored
// upper wall face of a's own axis (wallFace), or beyond a wall the mirror image of a face inside
// (WallSlip in the header): u_image = sign u_face + offset, odd for the normal component, even
// (free slip) or odd about the wall's velocity (no slip) for the others, composed at corners.
struct Mirror {
    Index3 face;
    double sign = 1, offset = 0;
    bool wallFace = false;
    bool image = false; // beyond a wall
};

Mirror mirrorOf(const FaceLattice& f, const Grid& cells, int a, Index3 at, WallSlip slip) {
    Mirror m;
    for (int d = 0; d < 3; ++d) at[d] -= f.shift[d];
    for (int d = 0; d < 3; ++d) {
        if (!f.wall[std::size_t(d)]) continue;
        const int n = cells.cells(d);
        int t = at[d];
        if (d == a) { // faces 0..n: 0 and n on the walls, odd about them
            if (t == n) m.wallFace = true;
            if (t < 0 || t > n) {
                t = t < 0 ? -t : 2 * n - t;
                m.sign = -m.sign;
                m.offset = -m.offset;
                m.image = true;
            }
        } else if (t < 0 || t >= n) { // cells 0..n-1, mirrored about the wall face
            const int side = t < 0 ? 0 : 1;
            t = t < 0 ? -1 - t : 2 * n - 1 - t;
            m.image = true;
            if (slip == WallSlip::noSlip) {
                const double wall = cells.face(Face(2 * d + side)).velocity[a];
                m.offset = 2 * wall - m.offset; // u_image = 2 u_wall − u_face
                m.sign = -m.sign;
            }
        }
        at[d] = t;
    }
    m.face = at;
    return m;
}

// Node `at` of a gather's lattice: the value of the face it is (value(i, j, k) of the field's
// index), zero on the unstored upper wall face, the mirror image beyond a wall (the offset on
// lane 0 only when it is a velocity).
template <class F>
Node2 latticeValue(const FaceLattice& f, const Grid& cells, int a, const Index3& at, WallSlip slip,
                   bool lane0IsVelocity, const F& value) {
    const Mirror m = mirrorOf(f, cells, a, at, slip);
    if (m.wallFace) return Node2{0.0, 0.0};
    Node2 v = m.sign * value(m.face[0], m.face[1], m.face[2]);
    if (lane0IsVelocity) v[0] += m.offset;
    return v;
}

// P2G on a lattice with mirror nodes: each image node's deposit (m, m u) is added to the face
// it mirrors as an image particle's would be, (m, sign m u + offset m), so that next to a wall
// u = (m u)/m averages the particles and their images alike (as a periodic neighbour would).
void foldImages(const FaceLattice& f, const Grid& cells, int a, WallSlip slip, NodeBuffer2& acc) {
    loopSerial(f.nodes, [&](int i, int j, int k) {
        const Index3 at{i, j, k};
        bool beyond = false;
        for (int d = 0; d < 3; ++d)
            beyond = beyond || (f.wall[std::size_t(d)] &&
                                (at[d] < f.shift[d] || at[d] >= f.shift[d] + f.span[d]));
        if (!beyond) return;
        const Mirror m = mirrorOf(f, cells, a, at, slip);
        if (!m.image || m.wallFace) return;
        const Node2 g = acc[std::size_t(f.number(i, j, k))];
        Node2& t = acc[std::size_t(
            f.number(m.face[0] + f.shift[0], m.face[1] + f.shift[1], m.face[2] + f.shift[2]))];
        t += Node2{g[0], m.sign * g[1] + m.offset * g[0]};
    });
}

// Column e of m c_{p,a} in lane 1 of a node value (lane 0, the mass, zero).
struct FaceAffine {
    const ParticleSet& p;
    int a;
    void operator()(std::size_t i, double m, Node2 (&mc)[3]) const {
        for (int e = 0; e < 3; ++e) mc[e] = Node2{0.0, m * p.C[std::size_t(3 * a + e)][i]};
    }
};

void accumulateComponent(const ParticleSet& p, KernelType kernel, bool withAffine,
                         const FaceLattice& f, int a, NodeBuffer2& acc) {
    const double* v = p.v[std::size_t(a)].data();
    const double* mass = p.mass.data();
    const auto momentum = [=](std::size_t i) { return Node2{mass[i], mass[i] * v[i]}; };
    const FaceAffine affine{p, a};
    const bool window = f.grid.axis[2].window;
    withBSpline(kernel, [&](auto k) {
        using K = decltype(k);
        if (window) {
            if (withAffine)
                scatterAll<K, true, true>(p, f.grid, f.number, acc.data(), momentum, affine);
            else
                scatterAll<K, false, true>(p, f.grid, f.number, acc.data(), momentum, affine);
        } else if (withAffine) {
            scatterAll<K, true, false>(p, f.grid, f.number, acc.data(), momentum, affine);
        } else {
            scatterAll<K, false, false>(p, f.grid, f.number, acc.data(), momentum, affine);
        }
    });
}

void transferToFaces(const ParticleSet& p, KernelType kernel, bool withAffine, bool asVelocity,
                     VectorField& faceMass, VectorField& faceVector, WallSlip slip) {
    if (withAffine && !p.hasAffine())
        throw std::invalid_argument("particleToFaces: withAffine needs particles carrying C_p");
    const TransferNodes held = transferNodes(faceVector, 3, "particleToFaces: momentum");
    if (!(transferNodes(faceMass, 3, "particleToFaces: mass") == held))
        throw std::invalid_argument("particleToFaces: mass and momentum fields hold different "
                                    "faces");
    if (faceMass.ghosts() > 0) faceMass.fill(0.0);
    if (faceVector.ghosts() > 0) faceVector.fill(0.0);
    const Grid& cells = faceVector.grid();
    std::atomic<bool> outside{false};
    auto m = faceMass.view();
    auto u = faceVector.view();
    for (int a = 0; a < 3; ++a) {
        const FaceLattice f = faceLattice(held, cells, a, outside, true);
        NodeBuffer2 acc = makeNodeBuffer<2>(cells, f.nodes, [](int, int, int, Node2&) {});
        accumulateComponent(p, kernel, withAffine, f, a, acc);
        if (f.wall[0] || f.wall[1] || f.wall[2]) foldImages(f, cells, a, slip, acc);
        parallelFor(held.nodes, [&](int i, int j, int k) {
            const Node2& n =
                acc[std::size_t(f.number(i + f.shift[0], j + f.shift[1], k + f.shift[2]))];
            m(i, j, k, a) = n[0];
            u(i, j, k, a) = !asVelocity ? n[1] : n[0] > 0.0 ? n[1] / n[0] : 0.0;
        });
    }
    requireInsideWindow(outside, "particleToFaces");
}

// Lanes: pic and apic (uNew, 0), flip (uNew − uOld, 0), blend (uNew, uNew − uOld).
template <class K, TransferScheme S, bool Window>
void gatherComponent(ParticleSet& p, const FaceLattice& f, int a, const Node2* nodes,
                     double flipRatio) {
    constexpr int W = K::width;
    constexpr bool apic = S == TransferScheme::apic;
    constexpr bool gradient = apic && std::is_same_v<K, LinearBSpline>;
    const double inertia = std::is_same_v<K, QuadraticBSpline> ? 0.25 : 1.0 / 3.0;
    double dinv[3];
    for (int e = 0; e < 3; ++e)
        dinv[e] = 1.0 / (inertia * f.grid.axis[e].spacing * f.grid.axis[e].spacing);
    const bool clearAffine = !apic && p.hasAffine();
    const std::size_t np = p.size();
    const double* x0 = p.x[0].data();
    const double* x1 = p.x[1].data();
    const double* x2 = p.x[2].data();
    double* v = p.v[std::size_t(a)].data();
    double* C[3] = {};
    if (p.hasAffine())
        for (int e = 0; e < 3; ++e) C[e] = p.C[std::size_t(3 * a + e)].data();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < np; ++i) {
        Stencil<W> st;
        computeStencil<K, gradient, Window>(f.grid, {x0[i], x1[i], x2[i]}, st);
        Node2 sum;
        Node2 b[3];
        if constexpr (apic) {
            double m[3][W];
            for (int d = 0; d < 3; ++d)
                for (int n = 0; n < W; ++n)
                    m[d][n] = gradient ? st.dw[d][n] : st.w[d][n] * st.offset[d][n];
            gatherSumAndMoments(nodes, f.number, st, m, sum, b);
        } else {
            gatherSum(nodes, f.number, st, sum);
        }
        if constexpr (S == TransferScheme::flip)
            v[i] += sum[0];
        else if constexpr (S == TransferScheme::blend)
            v[i] = flipRatio * (v[i] + sum[1]) + (1.0 - flipRatio) * sum[0];
        else
            v[i] = sum[0];
        if constexpr (apic) {
            for (int e = 0; e < 3; ++e) C[e][i] = gradient ? b[e][0] : b[e][0] * dinv[e];
        } else if (clearAffine) {
            for (int e = 0; e < 3; ++e) C[e][i] = 0.0;
        }
    }
}

template <TransferScheme S>
void gatherScheme(ParticleSet& p, KernelType kernel, const FaceLattice& f, int a,
                  const Node2* nodes, double flipRatio) {
    withBSpline(kernel, [&](auto k) {
        if (f.grid.axis[2].window)
            gatherComponent<decltype(k), S, true>(p, f, a, nodes, flipRatio);
        else
            gatherComponent<decltype(k), S, false>(p, f, a, nodes, flipRatio);
    });
}

// A gather's nodes of component a (faceLattice withMirrors).
template <class F>
NodeBuffer2 faceNodes(const Grid& cells, const FaceLattice& f, int a, WallSlip slip,
                      bool lane0IsVelocity, F&& value) {
    return makeNodeBuffer<2>(cells, f.nodes, [&](int i, int j, int k, Node2& n) {
        n = latticeValue(f, cells, a, {i, j, k}, slip, lane0IsVelocity, value);
    });
}

} // namespace

Vec3 facePosition(const Grid& g, int axis, int i, int j, int k) {
    Vec3 x = g.cellCentre(i, j, k);
    x[axis] -= 0.5 * g.spacing(axis);
    return x;
}

Grid faceGrid(const Grid& cells, int axis) {
    Vec3 origin = cells.origin();
    origin[axis] -= 0.5 * cells.spacing(axis);
    Grid g(cells.cells(), origin, cells.length(), cells.faces());
    g.setLocal(cells.local());
    return g;
}

void particleToFacesMomentum(const ParticleSet& p, KernelType kernel, bool withAffine,
                             VectorField& faceMass, VectorField& faceMomentum, WallSlip slip) {
    transferToFaces(p, kernel, withAffine, false, faceMass, faceMomentum, slip);
}

void particleToFaces(const ParticleSet& p, KernelType kernel, bool withAffine,
                     VectorField& faceMass, VectorField& faceVelocity, WallSlip slip) {
    if (transferNodes(faceVelocity, 3, "particleToFaces: velocity").window)
        throw std::invalid_argument("particleToFaces on a slab: use particleToFacesMomentum, "
                                    "parallel::addGhostsToOwners, then velocityFromMomentum");
    transferToFaces(p, kernel, withAffine, true, faceMass, faceVelocity, slip);
}

void faceVelocityFromMomentum(const VectorField& faceMass, const VectorField& faceMomentum,
                              VectorField& faceVelocity) {
    if (!(faceMass.interior() == faceMomentum.interior()) ||
        !(faceVelocity.interior() == faceMomentum.interior()) || faceMass.components() != 3 ||
        faceMomentum.components() != 3 || faceVelocity.components() != 3)
        throw std::invalid_argument("faceVelocityFromMomentum: fields of different faces");
    const auto m = faceMass.view();
    const auto mu = faceMomentum.view();
    auto u = faceVelocity.view();
    parallelFor(faceMomentum.interior(), [&](int i, int j, int k) {
        for (int a = 0; a < 3; ++a) {
            const double ma = m(i, j, k, a);
            u(i, j, k, a) = ma > 0.0 ? mu(i, j, k, a) / ma : 0.0;
        }
    });
}

void facesToParticles(ParticleSet& p, KernelType kernel, TransferScheme scheme, double flipRatio,
                      const VectorField& uNew, const VectorField& uOld, WallSlip slip) {
    const Grid& cells = uNew.grid();
    const TransferNodes held = transferNodes(uNew, 3, "facesToParticles: uNew");
    if (scheme == TransferScheme::flip || scheme == TransferScheme::blend)
        if (!(transferNodes(uOld, 3, "facesToParticles: uOld") == held))
            throw std::invalid_argument("facesToParticles: uNew and uOld hold different faces");
    if (scheme == TransferScheme::blend && !(flipRatio >= 0.0 && flipRatio <= 1.0))
        throw std::invalid_argument("facesToParticles: flipRatio must lie in [0, 1], got " +
                                    std::to_string(flipRatio));
    if (scheme == TransferScheme::apic && !p.hasAffine())
        throw std::invalid_argument("facesToParticles: apic needs particles carrying C_p");
    std::atomic<bool> outside{false};
    const auto un = uNew.view();
    const auto uo = uOld.view();
    for (int a = 0; a < 3; ++a) {
        const FaceLattice f = faceLattice(held, cells, a, outside, true);
        switch (scheme) {
        case TransferScheme::pic:
        case TransferScheme::apic: {
            const auto nodes = faceNodes(cells, f, a, slip, true, [&](int i, int j, int k) {
                return Node2{un(i, j, k, a), 0.0};
            });
            if (scheme == TransferScheme::pic)
                gatherScheme<TransferScheme::pic>(p, kernel, f, a, nodes.data(), flipRatio);
            else
                gatherScheme<TransferScheme::apic>(p, kernel, f, a, nodes.data(), flipRatio);
            break;
        }
        case TransferScheme::flip: {
            const auto nodes = faceNodes(cells, f, a, slip, false, [&](int i, int j, int k) {
                return Node2{un(i, j, k, a) - uo(i, j, k, a), 0.0};
            });
            gatherScheme<TransferScheme::flip>(p, kernel, f, a, nodes.data(), flipRatio);
            break;
        }
        case TransferScheme::blend: {
            const auto nodes = faceNodes(cells, f, a, slip, true, [&](int i, int j, int k) {
                return Node2{un(i, j, k, a), un(i, j, k, a) - uo(i, j, k, a)};
            });
            gatherScheme<TransferScheme::blend>(p, kernel, f, a, nodes.data(), flipRatio);
            break;
        }
        }
    }
    requireInsideWindow(outside, "facesToParticles");
}

void interpolateFaces(const VectorField& u, KernelType kernel,
                      const std::array<std::vector<double>, 3>& x,
                      std::array<std::vector<double>, 3>& values, WallSlip slip) {
    const Grid& cells = u.grid();
    const TransferNodes held = transferNodes(u, 3, "interpolateFaces: u");
    std::atomic<bool> outside{false};
    const std::size_t n = x[0].size();
    for (auto& c : values) c.resize(n);
    const auto view = u.view();
    for (int a = 0; a < 3; ++a) {
        const FaceLattice f = faceLattice(held, cells, a, outside, true);
        const auto nodes = faceNodes(cells, f, a, slip, true, [&](int i, int j, int k) {
            return Node2{view(i, j, k, a), 0.0};
        });
        double* out = values[std::size_t(a)].data();
        withBSpline(kernel, [&](auto k) {
            using K = decltype(k);
#pragma omp parallel for schedule(static)
            for (std::size_t q = 0; q < n; ++q) {
                Stencil<K::width> st;
                if (held.window)
                    computeStencil<K, false, true>(f.grid, {x[0][q], x[1][q], x[2][q]}, st);
                else
                    computeStencil<K, false, false>(f.grid, {x[0][q], x[1][q], x[2][q]}, st);
                Node2 sum;
                gatherSum(nodes.data(), f.number, st, sum);
                out[q] = sum[0];
            }
        });
    }
    requireInsideWindow(outside, "interpolateFaces");
}

void advectThroughFaces(ParticleSet& p, AdvectionScheme scheme, double dt, const VectorField& u,
                        KernelType kernel, WallSlip slip) {
    const std::size_t np = p.size();
    if (scheme == AdvectionScheme::forwardEuler) {
        for (int c = 0; c < 3; ++c) {
            double* x = p.x[std::size_t(c)].data();
            const double* v = p.v[std::size_t(c)].data();
#pragma omp parallel for schedule(static)
            for (std::size_t q = 0; q < np; ++q) x[q] += dt * v[q];
        }
        p.wrapPeriodic(u.grid());
        return;
    }
    // Each stage's velocity at every particle, then the next stage's positions (not wrapped:
    // the gathers take any position modulo the box).
    using Points = std::array<std::vector<double>, 3>;
    Points k1, k2, k3, stage = p.x;
    interpolateFaces(u, kernel, p.x, k1, slip);
    for (int c = 0; c < 3; ++c) {
#pragma omp parallel for schedule(static)
        for (std::size_t q = 0; q < np; ++q) stage[c][q] = p.x[c][q] + dt * k1[c][q];
    }
    interpolateFaces(u, kernel, stage, k2, slip);
    if (scheme == AdvectionScheme::rk3) {
        for (int c = 0; c < 3; ++c) {
#pragma omp parallel for schedule(static)
            for (std::size_t q = 0; q < np; ++q)
                stage[c][q] = p.x[c][q] + 0.25 * dt * (k1[c][q] + k2[c][q]);
        }
        interpolateFaces(u, kernel, stage, k3, slip);
    }
    for (int c = 0; c < 3; ++c) {
        double* x = p.x[std::size_t(c)].data();
#pragma omp parallel for schedule(static)
        for (std::size_t q = 0; q < np; ++q) {
            const double step = scheme == AdvectionScheme::rk2
                                    ? 0.5 * (k1[c][q] + k2[c][q])
                                    : (k1[c][q] + k2[c][q] + 4.0 * k3[c][q]) / 6.0;
            x[q] += dt * step;
        }
    }
    p.wrapPeriodic(u.grid());
}

} // namespace fieldkit
