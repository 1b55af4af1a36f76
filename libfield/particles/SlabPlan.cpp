#include "particles/SlabPlan.hpp"

#include <algorithm>
#include <stdexcept>

namespace fieldkit {

namespace {

// Chunks of particles binned by one task each; fixed so the binning does not depend on threads.
constexpr std::size_t chunkSize = 1 << 16;

int longestAxis(const StencilGrid& g) {
    int best = 2; // z first on ties: slabs along z are contiguous when sorted by cell
    for (int a : {1, 0})
        if (g.axis[a].heldNodes() > g.axis[best].heldNodes()) best = a;
    return best;
}

} // namespace

SlabPlan planSlabs(const ParticleSet& p, const StencilGrid& grid) {
    const std::size_t np = p.size();
    if (np >= std::size_t(UINT32_MAX)) throw std::length_error("planSlabs: too many particles");
    SlabPlan plan;
    plan.axis = longestAxis(grid);
    const StencilAxis& ax = grid.axis[plan.axis];
    const int cells = ax.heldNodes(); // the grid's, or a slab window's (Stencil.hpp)
    int slabs = std::min(cells / SlabPlan::minThickness, SlabPlan::maxSlabs);
    slabs -= slabs % 2;
    plan.slabs = std::max(slabs, 1);
    const int ns = plan.slabs;

    // Slab s covers cells [s n / S, (s + 1) n / S); slabOfCell inverts that.
    std::vector<std::uint16_t> slabOfCell(static_cast<std::size_t>(cells));
    for (int s = 0; s < ns; ++s)
        for (int c = int(std::int64_t(s) * cells / ns); c < int(std::int64_t(s + 1) * cells / ns);
             ++c)
            slabOfCell[std::size_t(c)] = std::uint16_t(s);
    const double* x = p.x[std::size_t(plan.axis)].data();
    auto slabOf = [&](std::size_t q) { return slabOfCell[std::size_t(ax.heldCell(x[q]))]; };

    // Count each chunk's particles per slab, noting whether slabs already come in order.
    const std::size_t chunks = (np + chunkSize - 1) / chunkSize;
    std::vector<std::size_t> count(chunks * std::size_t(ns), 0); // [chunk][slab]
    std::vector<int> firstSlab(chunks, 0), lastSlab(chunks, 0);
    int ordered = 1;
#pragma omp parallel for schedule(static) reduction(min : ordered)
    for (std::size_t ch = 0; ch < chunks; ++ch) {
        std::size_t* c = &count[ch * std::size_t(ns)];
        const std::size_t lo = ch * chunkSize, hi = std::min(np, lo + chunkSize);
        int previous = slabOf(lo);
        firstSlab[ch] = previous;
        for (std::size_t q = lo; q < hi; ++q) {
            const int s = slabOf(q);
            ordered = std::min(ordered, int(s >= previous));
            previous = s;
            ++c[s];
        }
        lastSlab[ch] = previous;
    }
    for (std::size_t ch = 1; ch < chunks; ++ch)
        if (firstSlab[ch] < lastSlab[ch - 1]) ordered = 0;

    // Exclusive prefix over (slab, chunk): each chunk's particles of slab s follow the previous
    // chunk's, which keeps the stored order inside each slab.
    plan.begin.assign(std::size_t(ns) + 1, 0);
    std::size_t running = 0;
    for (int s = 0; s < ns; ++s) {
        plan.begin[std::size_t(s)] = running;
        for (std::size_t ch = 0; ch < chunks; ++ch) {
            std::size_t& c = count[ch * std::size_t(ns) + std::size_t(s)];
            const std::size_t n = c;
            c = running;
            running += n;
        }
    }
    plan.begin[std::size_t(ns)] = running;
    if (ordered) return plan; // slab s is already particles [begin[s], begin[s + 1])

    plan.order.resize(np);
#pragma omp parallel for schedule(static)
    for (std::size_t ch = 0; ch < chunks; ++ch) {
        std::size_t* c = &count[ch * std::size_t(ns)];
        for (std::size_t q = ch * chunkSize; q < std::min(np, (ch + 1) * chunkSize); ++q)
            plan.order[c[slabOf(q)]++] = std::uint32_t(q);
    }
    return plan;
}

} // namespace fieldkit
