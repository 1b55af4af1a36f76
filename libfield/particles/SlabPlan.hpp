#pragma once
// The race-free split of particle-to-grid work: fixed slabs of cells along the grid's longest
// axis, each at least minThickness cells thick, an even number of them (or one). A particle in
// cell c has footprint nodes within c ± 2 for every kernel here, so with slabs of >= 4 cells the
// footprints of two slabs of the same parity never share a node, even across a periodic face:
// the even slabs can be scattered concurrently, then the odd ones.
//
// The slabs depend on the grid only, and each lists its particles in their stored order, so the
// summation order, and hence the result, does not depend on the number of threads.
#include <cstdint>
#include <vector>

#include "core/ParticleSet.hpp"
#include "particles/Stencil.hpp"

namespace fieldkit {

struct SlabPlan {
    static constexpr int minThickness = 4;
    static constexpr int maxSlabs = 1024; // plenty of parallel slack; slab ids fit 16 bits
    int axis = 2;
    int slabs = 1;
    std::vector<std::size_t> begin;   // slab s owns particle(q), q in [begin[s], begin[s + 1])
    std::vector<std::uint32_t> order; // particle indices grouped by slab, stored order within;
                                      // empty when the particles are already grouped (sorted)

    std::size_t particle(std::size_t q) const { return order.empty() ? q : order[q]; }
};

SlabPlan planSlabs(const ParticleSet& p, const StencilGrid& grid);

} // namespace fieldkit
