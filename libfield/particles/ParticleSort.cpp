#include "particles/ParticleSort.hpp"

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "particles/Stencil.hpp"

namespace fieldkit {

namespace {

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
    if (np >= std::size_t(UINT32_MAX) || grid.cellCount() >= std::int64_t(UINT32_MAX))
        throw std::length_error("sortByCell: too many particles or cells for 32-bit indices");
    const StencilGrid g(grid);
    const std::int64_t nx = grid.cells(0), nxy = nx * grid.cells(1);
    std::vector<std::uint32_t> cell(np);
#pragma omp parallel for schedule(static)
    for (std::size_t q = 0; q < np; ++q) {
        std::int64_t c = 0;
        for (int a = 2; a >= 0; --a) {
            const int i = StencilAxis::cell(g.axis[a].coordinate(p.x[std::size_t(a)][q]));
            c += i * (a == 2 ? nxy : a == 1 ? nx : 1);
        }
        cell[q] = std::uint32_t(c);
    }
    std::vector<std::uint32_t> start(std::size_t(grid.cellCount()) + 1, 0);
    for (std::size_t q = 0; q < np; ++q) ++start[cell[q] + 1];
    for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
    std::vector<std::uint32_t> from(np); // sorted slot -> old index
    for (std::size_t q = 0; q < np; ++q) from[start[cell[q]]++] = std::uint32_t(q);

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
