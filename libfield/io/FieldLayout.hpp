#pragma once
// How a field's interior maps onto its fields.h5 dataset, shared by the serial and the
// collective writer and by the reader: the block of the global dataset this process owns, the
// block of the allocated buffer it comes from, and the packed copy the point-major layout needs.
#include <vector>

#include "core/Field.hpp"
#include "core/Grid.hpp"
#include "io/Hdf5.hpp"

namespace fieldkit::io::detail {

// How a field's interior maps onto its dataset: the block of the global dataset this process
// owns, the block of the allocated buffer it comes from, and whether the components must be
// interleaved through a packed buffer (the point-major (nz, ny, nx, n) layout).
struct Layout {
    h5::Dims fileDims, fileStart, fileCount;
    h5::Dims memDims, memStart, memCount;
    bool packed = false;
};

template <class T>
Layout layoutOf(const Grid& grid, const Field<T>& f, bool componentMajor) {
    const Box in = f.interior();
    const Box all = f.allocated();
    const auto nc = hsize_t(f.components());
    const h5::Dims global{hsize_t(grid.cells(2)), hsize_t(grid.cells(1)), hsize_t(grid.cells(0))};
    const h5::Dims start{hsize_t(in.lo[2]), hsize_t(in.lo[1]), hsize_t(in.lo[0])};
    const h5::Dims count{hsize_t(in.size(2)), hsize_t(in.size(1)), hsize_t(in.size(0))};
    const h5::Dims allocated{hsize_t(all.size(2)), hsize_t(all.size(1)), hsize_t(all.size(0))};
    const h5::Dims offset{hsize_t(in.lo[2] - all.lo[2]), hsize_t(in.lo[1] - all.lo[1]),
                          hsize_t(in.lo[0] - all.lo[0])};
    auto prepend = [](hsize_t first, const h5::Dims& d) {
        h5::Dims r{first};
        r.insert(r.end(), d.begin(), d.end());
        return r;
    };
    auto append = [](const h5::Dims& d, hsize_t last) {
        h5::Dims r = d;
        r.push_back(last);
        return r;
    };
    Layout l;
    if (componentMajor || nc == 1) { // the memory order itself: select, do not copy
        l.fileDims = componentMajor ? prepend(nc, global) : global;
        l.fileStart = componentMajor ? prepend(0, start) : start;
        l.fileCount = componentMajor ? prepend(nc, count) : count;
        l.memDims = prepend(nc, allocated);
        l.memStart = prepend(0, offset);
        l.memCount = prepend(nc, count);
    } else {
        l.fileDims = append(global, nc);
        l.fileStart = append(start, 0);
        l.fileCount = append(count, nc);
        l.memDims = l.fileCount;
        l.memStart = h5::Dims(4, 0);
        l.memCount = l.fileCount;
        l.packed = true;
    }
    return l;
}

// Interior cells, components innermost, as the point-major dataset stores them.
template <class T>
std::vector<T> pack(const Field<T>& f) {
    const Box in = f.interior();
    const int nc = f.components();
    std::vector<T> out(std::size_t(in.count() * nc));
    const auto v = f.view();
    std::size_t n = 0;
    for (int k = in.lo[2]; k <= in.hi[2]; ++k)
        for (int j = in.lo[1]; j <= in.hi[1]; ++j)
            for (int i = in.lo[0]; i <= in.hi[0]; ++i)
                for (int c = 0; c < nc; ++c) out[n++] = v(i, j, k, c);
    return out;
}

} // namespace fieldkit::io::detail
