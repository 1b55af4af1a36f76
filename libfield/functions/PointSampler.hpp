#pragma once
// Values of a cell-centred field at arbitrary points: trilinear interpolation between the eight
// cell centres around a point (a centre's value bit for bit at a centre, or within 1e-9 of a cell
// of one; exact to round-off for a linear field), across periodic
// faces by the wrap, and held constant between a non-periodic face and the centres next to it
// (no extrapolation). On the slabs of a parallel run the rank owning a point's lower z-plane
// interpolates (from a copy with one ghost plane) and one sum gives every rank the values.
#include <array>
#include <vector>

#include "core/Field.hpp"
#include "core/Grid.hpp"
#include "core/Vec3.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"

namespace fieldkit {

class PointSampler {
public:
    // grid: the whole grid; points inside the box.
    PointSampler(const Grid& grid, std::vector<Vec3> points);

    const std::vector<Vec3>& points() const { return points_; }
    // value[n * components + c] at point n of every component c of f (this rank's slab),
    // the same on every rank (collective when comm is parallel).
    std::vector<double> sample(const Field<double>& f, const parallel::SlabDecomposition& slabs,
                               const parallel::Communicator& comm) const;

private:
    struct Stencil {
        std::array<int, 3> lo{}, hi{}; // the lower and upper cell of each axis (global, wrapped)
        Vec3 weight = Vec3::Zero();    // of the upper cell
    };
    std::vector<Vec3> points_;
    std::vector<Stencil> stencils_;
};

} // namespace fieldkit
