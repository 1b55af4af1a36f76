#pragma once
// What the pressure equation of METHODS §3a sees of a case: the rule of each box face for p and
// the kind of each cell, and the one definition of the operator L every Poisson solver inverts,
// the 7-point Laplacian D G of the staggered grid on the fluid cells:
//   (L p)_i = Σ_a Σ_± c_{i,a±} (p_{i±e_a} − p_i) / dx_a²
// with c = 1 to a fluid neighbour, 0 to a solid cell or across a wall (homogeneous Neumann: the
// face's velocity is prescribed), and p = 0 at an air cell's centre or on an outlet face (the
// ghost p_g = −p_i, so the term is −2 p_i / dx_a²). Axes of one cell carry no coupling (a 2D
// case). Solid and air cells are not unknowns: every solver returns p = 0 there.
#include <array>
#include <cstdint>

#include "core/Field.hpp"
#include "core/Grid.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"

namespace fieldkit::pressure {

enum class FaceRule { periodic, neumann, dirichlet };
// The rule a face kind gives p: walls, lids and inlets prescribe u·n (Neumann), an outlet p = 0.
FaceRule faceRule(BoundaryKind kind);

enum class CellKind : std::uint8_t { fluid = 0, solid = 1, air = 2 };
using CellKinds = Field<std::uint8_t>;

// The coefficients of L at one fluid cell: L p = Σ_n neighbour[n] p_n + diagonal p_i, the
// neighbours ordered −x, +x, −y, +y, −z, +z.
struct CellStencil {
    double diagonal = 0;
    std::array<double, 6> neighbour{};
};

class PressureDomain {
public:
    // Every cell fluid.
    PressureDomain(const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm);
    // kinds: this rank's slab (any ghost width; the ghosts are not read). Collective.
    PressureDomain(const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm,
                   const CellKinds& kinds);

    const Grid& grid() const { return slabs_.localGrid(); }
    const parallel::SlabDecomposition& slabs() const { return slabs_; }
    const parallel::Communicator& communicator() const { return comm_; }
    FaceRule face(Face f) const { return faces_[f]; }
    CellKind kind(int i, int j, int k) const { return CellKind(kinds_(i, j, k)); }
    bool fluid(int i, int j, int k) const {
        return kinds_(i, j, k) == std::uint8_t(CellKind::fluid);
    }
    // The kinds with two ghost layers (filled), for loops that read many cells.
    const CellKinds& kinds() const { return kinds_; }
    // Whether cell c (this rank's slab or up to two cells beyond it) is solid; a cell beyond a
    // wall is not. Whether component a's face f (between cells f − e_a and f) is an obstacle's,
    // a face of a solid cell: it holds the solid's velocity, 0.
    bool solid(const Index3& c) const;
    bool obstacleFace(Index3 f, int a) const;

    // Over all ranks: the fluid cells, and whether any cell is solid or air.
    std::int64_t fluidCells() const { return fluidCells_; }
    bool everyCellFluid() const { return fluidCells_ == grid().cellCount(); }
    // No Dirichlet face and no air cell: L has the constant null space, so a solve ignores the
    // fluid mean of its right-hand side and returns p with fluid mean zero.
    bool singular() const { return singular_; }

    // Call only for a fluid cell of this rank's slab.
    CellStencil stencil(int i, int j, int k) const;

    // out = L p on this rank's fluid cells, 0 elsewhere (p: the slab, any ghosts; collective).
    void apply(const ScalarField& p, ScalarField& out) const;
    // ‖b − L p‖₂ / ‖b‖₂ over the fluid cells (0 when b is 0 there); b taken without its fluid
    // mean when singular(). Collective.
    double relativeResidual(const ScalarField& b, const ScalarField& p) const;
    // The fluid mean of f (collective), and f minus it on the fluid cells.
    double fluidMean(const ScalarField& f) const;
    void removeFluidMean(ScalarField& f) const;

private:
    void classify();

    parallel::SlabDecomposition slabs_;
    parallel::Communicator comm_;
    std::array<FaceRule, 6> faces_{};
    CellKinds kinds_; // the slab with two ghost layers, filled across slab and periodic faces
    std::int64_t fluidCells_ = 0;
    bool singular_ = true;
};

} // namespace fieldkit::pressure
