#include "particles/ParticleSort.hpp"

#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "particles/Stencil.hpp"

namespace fieldkit {

namespace {

// Per-chunk cell histograms cost one counter per cell and chunk; above this many counters the
// histogram is built by one chunk.
constexpr std::size_t maxCounters = std::size_t(1) << 25;

void permute(std::vector<double>& a, const std::vector<std::uint32_t>& from,
             std::vector<double>& scratch) {
    const std::size_t n = from.size();
    scratch.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t q = 0; q < n; ++q) scratch[q] = a[from[q]];
    a.swap(scratch);
}

} // namespace

void sortByCell(ParticleSet& p, const Grid& grid) {
    const std::size_t np = p.size();
    const std::size_t ncells = std::size_t(grid.cellCount());
    if (np >= std::size_t(UINT32_MAX) || ncells >= std::size_t(UINT32_MAX))
        throw std::length_error("sortByCell: too many particles or cells for 32-bit indices");
    const StencilGrid g(grid);
    const std::int64_t nx = grid.cells(0), nxy = nx * grid.cells(1);
    std::vector<std::uint32_t> cell(np);
#pragma omp parallel for schedule(static)
    for (std::size_t q = 0; q < np; ++q) {
        std::int64_t c = 0;
        for (int a = 0; a < 3; ++a) {
            const int i = StencilAxis::cell(g.axis[a].coordinate(p.x[std::size_t(a)][q]));
            c += i * (a == 2 ? nxy : a == 1 ? nx : 1);
        }
        cell[q] = std::uint32_t(c);
    }
    int sorted = 1;
#pragma omp parallel for schedule(static) reduction(min : sorted)
    for (std::size_t q = 1; q < np; ++q)
        if (cell[q - 1] > cell[q]) sorted = 0;
    if (sorted) return;

    // A stable counting sort, its histogram split over particle chunks. The stable order is
    // unique, so the result does not depend on the number of chunks or threads.
    const std::size_t chunks = std::max<std::size_t>(
        1, std::min<std::size_t>(std::size_t(omp_get_max_threads()), maxCounters / ncells));
    std::vector<std::uint32_t> count(chunks * ncells, 0); // [chunk][cell]
    auto chunkBegin = [&](std::size_t ch) { return ch * np / chunks; };
#pragma omp parallel for schedule(static)
    for (std::size_t ch = 0; ch < chunks; ++ch) {
        std::uint32_t* c = &count[ch * ncells];
        for (std::size_t q = chunkBegin(ch); q < chunkBegin(ch + 1); ++q) ++c[cell[q]];
    }
    std::uint32_t running = 0;
    for (std::size_t c = 0; c < ncells; ++c)
        for (std::size_t ch = 0; ch < chunks; ++ch) {
            const std::uint32_t n = count[ch * ncells + c];
            count[ch * ncells + c] = running;
            running += n;
        }
    std::vector<std::uint32_t> from(np); // sorted slot -> old index
#pragma omp parallel for schedule(static)
    for (std::size_t ch = 0; ch < chunks; ++ch) {
        std::uint32_t* c = &count[ch * ncells];
        for (std::size_t q = chunkBegin(ch); q < chunkBegin(ch + 1); ++q)
            from[c[cell[q]]++] = std::uint32_t(q);
    }

    std::vector<double> scratch;
    for (auto& a : p.x) permute(a, from, scratch);
    for (auto& a : p.v) permute(a, from, scratch);
    permute(p.mass, from, scratch);
    if (p.hasAffine())
        for (auto& a : p.C) permute(a, from, scratch);
    if (p.hasCirculation())
        for (auto& a : p.alpha) permute(a, from, scratch);
}

} // namespace fieldkit
