#pragma once
// Ghost cells of a slab-decomposed Field: the parallel counterpart of fillPeriodicGhosts.
// Ghosts across periodic x and y faces are copied within the rank; ghost z-planes come from the
// rank that owns them (the neighbour slab, or across the periodic z faces), whatever the ghost
// width and slab thickness. Ghosts across non-periodic faces are left to the boundary
// conditions, as in the serial call, so the result is the serial one bit for bit.
#include <cstddef>
#include <cstdint>
#include <optional>

#include "core/Field.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"

namespace fieldkit::parallel {

namespace detail {
// The byte-level exchange behind fillGhosts: `base` is the field's buffer, planes of
// `planeElements` elements per component, components `componentStride` elements apart.
struct GhostLayout {
    std::byte* base;
    std::size_t elementSize;
    Box interior, allocated;
    int components;
    std::int64_t componentStride;
};
void exchangeGhostPlanes(const GhostLayout& layout, const Grid& grid,
                         const SlabDecomposition& slabs, const Communicator& comm);
// The reverse exchange behind addGhostsToOwners: each ghost z-plane goes to the rank owning the
// plane it images, which adds it (`add(target, source, count)`, elements of the field's type)
// into that plane; the ghost planes sent are zeroed.
using AddElements = void (*)(std::byte* target, const std::byte* source, std::size_t count);
void addGhostPlanesToOwners(const GhostLayout& layout, const Grid& grid,
                            const SlabDecomposition& slabs, const Communicator& comm,
                            AddElements add);
template <class T>
void addElements(std::byte* target, const std::byte* source, std::size_t count) {
    T* t = reinterpret_cast<T*>(target);
    const T* s = reinterpret_cast<const T*>(source);
    for (std::size_t n = 0; n < count; ++n) t[n] += s[n];
}
// visit(ghost, image, c) for each ghost cell of f's owned z-planes across the periodic axis
// a (x or y) and each component c, image being the cell it is the periodic copy of.
template <class T, class Visit>
void forEachInPlaneGhost(const Field<T>& f, int a, Visit&& visit) {
    const Box in = f.interior();
    const Box all = f.allocated();
    const int n = f.grid().cells(a);
    for (int c = 0; c < f.components(); ++c)
        for (int k = in.lo[2]; k <= in.hi[2]; ++k)
            for (int j = all.lo[1]; j <= all.hi[1]; ++j)
                for (int i = all.lo[0]; i <= all.hi[0]; ++i) {
                    const Index3 ghost{i, j, k};
                    if (ghost[a] >= in.lo[a] && ghost[a] <= in.hi[a]) continue;
                    Index3 image = ghost;
                    image[a] = ((ghost[a] % n) + n) % n;
                    visit(ghost, image, c);
                }
}
} // namespace detail

template <class T>
void fillGhosts(Field<T>& f, const SlabDecomposition& slabs, const Communicator& comm) {
    if (f.ghosts() == 0) return;
    const Grid& g = f.grid();
    const Box in = f.interior();
    const Box all = f.allocated();
    auto v = f.view();
    // x then y within the owned planes, so the z-planes sent below carry their edges.
    for (int a = 0; a < 2; ++a)
        if (g.periodic(a))
            detail::forEachInPlaneGhost(f, a, [&](const Index3& ghost, const Index3& image, int c) {
                v(ghost[0], ghost[1], ghost[2], c) = v(image[0], image[1], image[2], c);
            });
    detail::exchangeGhostPlanes({reinterpret_cast<std::byte*>(f.data()), sizeof(T), in, all,
                                 f.components(), f.componentSize()},
                                g, slabs, comm);
}

// The adjoint of fillGhosts, for scatters (particle-to-grid) into a slab field with ghosts: each
// ghost cell's value is added into the cell it images and the ghost is zeroed. z ghost planes
// first (sent to the rank owning the plane, across periodic z faces too; planes of the rank's
// own slab are added locally), then the x and y ghosts of the owned planes fold into them, the
// reverse order of fillGhosts. Ghosts across non-periodic faces are left untouched (the
// boundary rule's). Additions happen in a fixed order, so the result depends on the rank count
// only; on one rank it is the serial periodic fold.
template <class T>
void addGhostsToOwners(Field<T>& f, const SlabDecomposition& slabs, const Communicator& comm) {
    if (f.ghosts() == 0) return;
    const Grid& g = f.grid();
    const Box in = f.interior();
    const Box all = f.allocated();
    detail::addGhostPlanesToOwners({reinterpret_cast<std::byte*>(f.data()), sizeof(T), in, all,
                                    f.components(), f.componentSize()},
                                   g, slabs, comm, &detail::addElements<T>);
    auto v = f.view();
    for (int a = 1; a >= 0; --a) // y then x: fillGhosts's x-then-y reversed
        if (g.periodic(a))
            detail::forEachInPlaneGhost(f, a, [&](const Index3& ghost, const Index3& image, int c) {
                v(image[0], image[1], image[2], c) += v(ghost[0], ghost[1], ghost[2], c);
                v(ghost[0], ghost[1], ghost[2], c) = T(0);
            });
}

// A copy of f's interior with `ghosts` ghost cells, filled by fillGhosts: for stencils that read
// across the slab faces (back-traces, central differences) of fields kept without ghosts.
template <class T>
Field<T> withGhosts(const Field<T>& f, int ghosts, const SlabDecomposition& slabs,
                    const Communicator& comm) {
    Field<T> out(f.grid(), f.components(), ghosts, f.name());
    const auto in = f.view();
    auto o = out.view();
    const Box b = f.interior();
    for (int c = 0; c < f.components(); ++c)
        for (int k = b.lo[2]; k <= b.hi[2]; ++k)
            for (int j = b.lo[1]; j <= b.hi[1]; ++j)
                for (int i = b.lo[0]; i <= b.hi[0]; ++i) o(i, j, k, c) = in(i, j, k, c);
    fillGhosts(out, slabs, comm);
    return out;
}

// A field as a stencil that reads across the slab faces sees it: on one rank the field itself
// (the whole grid, whose stencils wrap periodically: no copy, no MPI call), on the slab of a
// parallel run withGhosts(f, ghosts, ...) (collective). One type for both, so that a caller has no
// branch of its own; the field must outlive it.
template <class T>
class GhostedField {
public:
    GhostedField(const Field<T>& f, int ghosts, const SlabDecomposition& slabs,
                 const Communicator& comm)
        : f_(&f) {
        if (comm.isParallel()) copy_.emplace(withGhosts(f, ghosts, slabs, comm));
    }
    const Field<T>& field() const { return copy_ ? *copy_ : *f_; }
    bool onSlab() const { return copy_.has_value(); } // a parallel run's ghosted slab

private:
    const Field<T>* f_;
    std::optional<Field<T>> copy_;
};

} // namespace fieldkit::parallel
