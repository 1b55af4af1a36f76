#pragma once
// Grid values interleaved per node, all of a node's values in one SIMD value, so that a footprint
// entry costs one vector load or update instead of one access per field component (compilers do
// not find this vectorisation across the components on their own). Used inside the transfers;
// nodes are numbered (k ny + j) nx + i over the whole grid, or over a slab window of z planes
// from zFirst (k - zFirst in place of k: particles/Stencil.hpp).
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <type_traits>
#include <utility>

#include "core/Allocation.hpp"
#include "core/Box.hpp"
#include "core/Grid.hpp"
#include "core/Loop.hpp"

namespace fieldkit {

// 2, 4 and 8 doubles as one vector (the GCC and Clang vector extension): arithmetic is
// lane-wise, a scalar operand is broadcast, v[l] reads lane l.
using Simd2 = double __attribute__((vector_size(2 * sizeof(double))));
using Simd4 = double __attribute__((vector_size(4 * sizeof(double))));
using Simd8 = double __attribute__((vector_size(8 * sizeof(double))));

template <int Lanes>
using NodeValues =
    std::conditional_t<Lanes == 2, Simd2, std::conditional_t<Lanes == 4, Simd4, Simd8>>;

// One value per grid node, allocated without initialisation so that the parallel loop filling
// it is the only pass over it (and spreads the first-touch page faults over the threads), on
// huge pages when large (core/Allocation.hpp: a gather's footprint spans six planes).
template <class V>
class NodeBuffer {
    static_assert(std::is_trivially_default_constructible_v<V>);

public:
    explicit NodeBuffer(std::size_t n)
        : data_(static_cast<V*>(allocateAligned(n * sizeof(V), alignof(V) < 64 ? 64 : alignof(V)))),
          size_(n) {}
    std::size_t size() const { return size_; }
    V* data() { return data_.get(); }
    const V* data() const { return data_.get(); }
    V& operator[](std::size_t n) { return data_[n]; }
    const V& operator[](std::size_t n) const { return data_[n]; }

private:
    struct Free {
        void operator()(V* p) const { freeAligned(p); }
    };
    std::unique_ptr<V[], Free> data_;
    std::size_t size_;
};

using NodeBuffer2 = NodeBuffer<Simd2>;
using NodeBuffer4 = NodeBuffer<Simd4>;
using NodeBuffer8 = NodeBuffer<Simd8>;

struct NodeNumbering {
    int nx = 1;
    std::int64_t nxy = 1;
    int zFirst = 0;
    explicit NodeNumbering(const Grid& g, int firstPlane = 0)
        : nx(g.cells(0)), nxy(std::int64_t(g.cells(0)) * g.cells(1)), zFirst(firstPlane) {}
    // The nodes of a box starting at x = y = 0 (a face lattice's may be one node longer than
    // the grid along a wall axis: particles/FaceTransfer.hpp).
    explicit NodeNumbering(const Box& nodes)
        : nx(nodes.size(0)), nxy(std::int64_t(nodes.size(0)) * nodes.size(1)), zFirst(nodes.lo[2]) {
    }
    std::int64_t operator()(int i, int j, int k) const {
        return (k - zFirst) * nxy + std::int64_t(j) * nx + i;
    }
};

// A buffer over `nodes` (the whole grid, or a window of whole z planes) with node (i, j, k)
// zeroed, then set by set(i, j, k, values).
template <int Lanes, class F>
NodeBuffer<NodeValues<Lanes>> makeNodeBuffer([[maybe_unused]] const Grid& grid, const Box& nodes,
                                             F&& set) {
    NodeBuffer<NodeValues<Lanes>> buffer(std::size_t(nodes.count()));
    const NodeNumbering number(nodes);
    parallelFor(nodes, [&](int i, int j, int k) {
        NodeValues<Lanes>& n = buffer[std::size_t(number(i, j, k))];
        n = NodeValues<Lanes>{};
        set(i, j, k, n);
    });
    return buffer;
}

template <int Lanes, class F>
NodeBuffer<NodeValues<Lanes>> makeNodeBuffer(const Grid& grid, F&& set) {
    return makeNodeBuffer<Lanes>(grid, grid.global(), std::forward<F>(set));
}

} // namespace fieldkit
