#pragma once
// The grid split into slabs of whole z-planes, one per rank, exactly as FFTW-MPI distributes
// the first (slowest) axis of an r2c transform of (nz, ny, nx): fftw_mpi_local_size_3d(nz, ny,
// nx/2 + 1) gives each rank local_nz planes from z0 (blocks of ceil(nz/ranks), so slabs may be
// uneven). The spectral operators, the halo exchange and the collective files all use this one
// table, so a rank's Field holds the same planes everywhere.
#include <vector>

#include "core/Box.hpp"
#include "core/Grid.hpp"
#include "parallel/Communicator.hpp"

namespace fieldkit::parallel {

class SlabDecomposition {
public:
    // Serial stand-in: one slab, the whole grid, no FFTW call. Parallel: FFTW-MPI's layout.
    // A rank that would get no plane is an InputError naming meshDict's `cells` (empty ranks
    // are not supported): FFTW's blocks of ceil(nz/ranks) planes leave ranks empty whenever
    // ceil(nz/ranks) · (ranks − 1) ≥ nz, e.g. nz = 4 on 3 ranks.
    SlabDecomposition(const Grid& grid, const Communicator& comm);

    int ranks() const { return int(z0_.size()); }
    int rank() const { return rank_; }
    // First plane and plane count of rank r.
    int z0(int r) const { return z0_[std::size_t(r)]; }
    int planes(int r) const { return planes_[std::size_t(r)]; }
    // The cells rank r owns, and the rank owning plane k (0 ≤ k < nz).
    Box box(int r) const;
    int owner(int k) const;
    // The rank owning the cell that contains position x (inside the box): where a particle
    // lives. Cells are found as floor((z − origin)/dz), clamped into the grid, so a position
    // that rounds onto the top face belongs to the last plane.
    int ownerOf(const Vec3& x) const;

    // The grid with this rank's slab as its local box: a Field made on it holds the slab.
    const Grid& localGrid() const { return local_; }

private:
    Grid local_;
    int rank_ = 0;
    std::vector<int> z0_;
    std::vector<int> planes_;
};

} // namespace fieldkit::parallel
