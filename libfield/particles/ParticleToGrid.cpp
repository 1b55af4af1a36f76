// Particle to grid (METHODS §2 step 2): m_i and (mv)_i accumulated into one interleaved node
// buffer, race-free by slab colouring (particles/SlabPlan.hpp), then written to the fields. The
// same scatter spreads the vortex particles' circulation (spreadToGrid).
#include "particles/Transfer.hpp"

#include <cstdint>
#include <stdexcept>

#include "core/Loop.hpp"
#include "particles/FieldChecks.hpp"
#include "particles/NodeBuffer.hpp"
#include "particles/Scatter.hpp"
#include "particles/Stencil.hpp"

namespace fieldkit {

namespace {

using Node4 = NodeValues<4>;

// Column e of m C_p in lanes 1-3 of a node value (lane 0, the mass, zero).
struct CellAffine {
    const ParticleSet& p;
    void operator()(std::size_t i, double m, Node4 (&mc)[3]) const {
        for (int e = 0; e < 3; ++e)
            mc[e] = Node4{0.0, p.C[std::size_t(e)][i], p.C[std::size_t(3 + e)][i],
                          p.C[std::size_t(6 + e)][i]} *
                    m;
    }
};

// m_i and (mv)_i of every node held (the grid, or a slab window), interleaved.
NodeBuffer4 accumulate(const ParticleSet& p, KernelType kernel, bool withAffine, const Grid& grid,
                       const TransferNodes& held) {
    if (withAffine && !p.hasAffine())
        throw std::invalid_argument("particleToGrid: withAffine needs particles carrying C_p");
    std::atomic<bool> outside{false};
    const StencilGrid g = held.stencilGrid(grid, outside);
    const NodeNumbering number(grid, held.nodes.lo[2]);
    NodeBuffer4 acc = makeNodeBuffer<4>(grid, held.nodes, [](int, int, int, Node4&) {});
    const double *v0 = p.v[0].data(), *v1 = p.v[1].data(), *v2 = p.v[2].data();
    const double* mass = p.mass.data();
    const auto momentum = [=](std::size_t i) {
        const double m = mass[i];
        return Node4{m, m * v0[i], m * v1[i], m * v2[i]};
    };
    const CellAffine affine{p};
    withBSpline(kernel, [&](auto k) {
        using K = decltype(k);
        if (held.window) {
            if (withAffine)
                scatterAll<K, true, true>(p, g, number, acc.data(), momentum, affine);
            else
                scatterAll<K, false, true>(p, g, number, acc.data(), momentum, affine);
        } else if (withAffine) {
            scatterAll<K, true, false>(p, g, number, acc.data(), momentum, affine);
        } else {
            scatterAll<K, false, false>(p, g, number, acc.data(), momentum, affine);
        }
    });
    requireInsideWindow(outside, "particleToGrid");
    return acc;
}

// Writes m_i, and (mv)_i or v_i = (mv)_i / m_i (0 where m_i = 0), into the fields' held nodes
// (a slab window's ghost planes included).
void writeNodes(const NodeBuffer4& acc, const TransferNodes& held, bool asVelocity,
                ScalarField& gridMass, VectorField& gridVector) {
    const Grid& grid = gridVector.grid();
    const NodeNumbering number(grid, held.nodes.lo[2]);
    if (gridMass.ghosts() > 0) gridMass.fill(0.0);
    if (gridVector.ghosts() > 0) gridVector.fill(0.0);
    const auto m = gridMass.view();
    const auto u = gridVector.view();
    parallelFor(held.nodes, [&](int i, int j, int k) {
        const Node4& n = acc[std::size_t(number(i, j, k))];
        m(i, j, k) = n[0];
        for (int c = 0; c < 3; ++c)
            u(i, j, k, c) = !asVelocity ? n[c + 1] : n[0] > 0.0 ? n[c + 1] / n[0] : 0.0;
    });
}

TransferNodes requireTransferFields(const ScalarField& gridMass, const VectorField& gridVector) {
    const TransferNodes held = transferNodes(gridVector, 3, "particleToGrid: momentum or velocity");
    if (!(transferNodes(gridMass, 1, "particleToGrid: mass") == held) ||
        !(gridMass.grid().cells() == gridVector.grid().cells()))
        throw std::invalid_argument(
            "particleToGrid: mass and momentum fields hold different nodes");
    return held;
}

} // namespace

void particleToGridMomentum(const ParticleSet& p, KernelType kernel, bool withAffine,
                            ScalarField& gridMass, VectorField& gridMomentum) {
    const TransferNodes held = requireTransferFields(gridMass, gridMomentum);
    writeNodes(accumulate(p, kernel, withAffine, gridMomentum.grid(), held), held, false, gridMass,
               gridMomentum);
}

void particleToGrid(const ParticleSet& p, KernelType kernel, bool withAffine, ScalarField& gridMass,
                    VectorField& gridVelocity) {
    const TransferNodes held = requireTransferFields(gridMass, gridVelocity);
    if (held.window)
        throw std::invalid_argument("particleToGrid on a slab: use particleToGridMomentum, "
                                    "parallel::addGhostsToOwners, then velocityFromMomentum");
    writeNodes(accumulate(p, kernel, withAffine, gridVelocity.grid(), held), held, true, gridMass,
               gridVelocity);
}

template <class K>
bool spreadToGrid(const ParticleSet& p, const std::array<std::vector<double>, 3>& values,
                  double scale, VectorField& out) {
    const TransferNodes held = transferNodes(out, 3, "spreadToGrid");
    for (int c = 0; c < 3; ++c)
        if (values[std::size_t(c)].size() != p.size())
            throw std::invalid_argument("spreadToGrid: one value per particle expected");
    const Grid& grid = out.grid();
    std::atomic<bool> outside{false};
    const StencilGrid g = held.stencilGrid(grid, outside);
    const NodeNumbering number(grid, held.nodes.lo[2]);
    NodeBuffer4 acc = makeNodeBuffer<4>(grid, held.nodes, [](int, int, int, Node4&) {});
    const double *a0 = values[0].data(), *a1 = values[1].data(), *a2 = values[2].data();
    const auto value = [=](std::size_t i) { return Node4{0.0, a0[i], a1[i], a2[i]} * scale; };
    const CellAffine none{p}; // not called: no affine part
    if (held.window)
        scatterAll<K, false, true>(p, g, number, acc.data(), value, none);
    else
        scatterAll<K, false, false>(p, g, number, acc.data(), value, none);
    if (out.ghosts() > 0) out.fill(0.0);
    const auto u = out.view();
    parallelFor(held.nodes, [&](int i, int j, int k) {
        const Node4& n = acc[std::size_t(number(i, j, k))];
        for (int c = 0; c < 3; ++c) u(i, j, k, c) = n[c + 1];
    });
    return !outside.load();
}

template bool spreadToGrid<M4PrimeKernel>(const ParticleSet&,
                                          const std::array<std::vector<double>, 3>&, double,
                                          VectorField&);

void velocityFromMomentum(const ScalarField& gridMass, const VectorField& gridMomentum,
                          VectorField& gridVelocity) {
    transferNodes(gridMomentum, 3, "velocityFromMomentum: momentum"); // the grid or a slab
    if (!(gridMass.interior() == gridMomentum.interior()) ||
        !(gridVelocity.interior() == gridMomentum.interior()) || gridMass.components() != 1 ||
        gridVelocity.components() != 3)
        throw std::invalid_argument("velocityFromMomentum: fields of different cells");
    const auto m = gridMass.view();
    const auto mv = gridMomentum.view();
    const auto u = gridVelocity.view();
    // The owned cells (a slab's interior; ghosts of a scatter are folded into them first).
    parallelFor(gridMomentum.interior(), [&](int i, int j, int k) {
        const double mi = m(i, j, k);
        for (int c = 0; c < 3; ++c) u(i, j, k, c) = mi > 0.0 ? mv(i, j, k, c) / mi : 0.0;
    });
}

} // namespace fieldkit
