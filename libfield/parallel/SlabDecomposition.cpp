#include "parallel/SlabDecomposition.hpp"

#include <fftw3-mpi.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/Error.hpp"

namespace fieldkit::parallel {

SlabDecomposition::SlabDecomposition(const Grid& grid, const Communicator& comm)
    : local_(grid), rank_(comm.rank()) {
    const Index3 n = grid.cells();
    if (!comm.isParallel()) {
        z0_ = {0};
        planes_ = {n[2]};
        local_.setLocal(grid.global());
        return;
    }
    ptrdiff_t localPlanes = 0, firstPlane = 0;
    fftw_mpi_local_size_3d(n[2], n[1], n[0] / 2 + 1, comm.comm(), &localPlanes, &firstPlane);
    const auto first = comm.allGather(std::int64_t(firstPlane));
    const auto count = comm.allGather(std::int64_t(localPlanes));
    for (int r = 0; r < comm.size(); ++r) {
        z0_.push_back(int(first[std::size_t(r)]));
        planes_.push_back(int(count[std::size_t(r)]));
    }
    for (int r = 0; r < comm.size(); ++r)
        if (planes_[std::size_t(r)] == 0) {
            const int block = (n[2] + comm.size() - 1) / comm.size();
            throw InputError("system/meshDict: cells: nz = " + std::to_string(n[2]) + " on " +
                             std::to_string(comm.size()) + " ranks leaves rank " +
                             std::to_string(r) + " without a z-plane (FFTW-MPI slabs of " +
                             std::to_string(block) +
                             " planes); expected more z cells or fewer ranks");
        }
    local_.setLocal(box(rank_));
}

Box SlabDecomposition::box(int r) const {
    const Index3 n = local_.cells();
    return {{0, 0, z0(r)}, {n[0] - 1, n[1] - 1, z0(r) + planes(r) - 1}};
}

int SlabDecomposition::owner(int k) const {
    for (int r = ranks() - 1; r >= 0; --r)
        if (k >= z0(r) && planes(r) > 0) return r;
    return 0;
}

int SlabDecomposition::ownerOf(const Vec3& x) const {
    const int nz = local_.cells(2);
    const int k = int(std::floor((x[2] - local_.origin()[2]) / local_.spacing(2)));
    return owner(std::clamp(k, 0, nz - 1));
}

} // namespace fieldkit::parallel
