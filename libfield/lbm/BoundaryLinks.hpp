#pragma once
// Boundaries as lists of links fixed up after the fused stream-collide, so that the bulk loop
// has no branches. The kernel pushes f_q*(x_b) to x_b + c_q for every fluid node x_b; when
// x_b + c_q is not a fluid node the value lands in a ghost or solid slot, and one pass over the
// links puts it where it belongs:
//  - periodic: the ghost slot is copied to the node's periodic image;
//  - wall, movingWall, inlet (velocity bounce-back), solid: half-way bounce-back
//    f_q̄(x_b, t+1) = f_q*(x_b, t) − 2 w_q ρ_w (c_q·u_w)/c_s², ρ_w = 1 (the lattice reference);
//  - solid with the obstacle's signed distance d given: interpolated bounce-back (Bouzidi,
//    Firdaouss & Lallemand 2001, linear), the wall where d crosses zero along the link, at the
//    fraction δ = d(x_b)/(d(x_b) − d(x_b + c_q)) of it from x_b:
//      δ < ½: f_q̄(x_b, t+1) = 2δ f_q*(x_b) + (1 − 2δ) f_q*(x_b − c_q),
//      δ ≥ ½: f_q̄(x_b, t+1) = f_q*(x_b)/(2δ) + (1 − 1/(2δ)) f_q̄*(x_b);
//    δ = ½ is half-way bounce-back. Where x_b − c_q is not a fluid node (a gap one node wide, or
//    beyond a wall face) δ < ½ falls back to half-way bounce-back; where the mask and d disagree
//    (d(x_b) ≤ 0 or d(x_b + c_q) > 0) δ is ½.
//  - outlet (pressure anti-bounce-back): f_q̄(x_b, t+1) = −f_q*(x_b, t)
//    + 2 w_q ρ_w [1 + (c_q·u)²/(2c_s⁴) − u·u/(2c_s²)], ρ_w the outlet density and u the
//    velocity of x_b before the collision.
// Edge and corner links: a link that leaves the box through several faces is a wall link if any
// of them is non-periodic; it takes the velocity of the first moving face (movingWall or inlet,
// in face order xmin..zmax) among them, an outlet only if all the non-periodic faces it crosses
// are outlets. So every link through a moving lid carries the lid's velocity and the tangential
// lid keeps the mass to round-off. A link that crosses only periodic faces and ends on a solid
// node is a solid link. Every fixup reads a slot the kernel wrote and writes one it did not, so
// the passes are order-independent, except that interpolated solid links read f_q*(x_b − c_q)
// where a periodic copy or the halo exchange puts it, so the solid pass runs last. In-place (AA)
// streaming uses these links after its odd (push-like) sweep and the LinkStep::afterLocal variant
// below after its even sweep.
#include <array>
#include <cstdint>
#include <vector>

#include "core/Field.hpp"
#include "core/Grid.hpp"
#include "lbm/Lattice.hpp"
#include "lbm/Layout.hpp"

namespace fieldkit::lbm {

// A face's condition in lattice units: velocity u_w, and for an outlet its density ρ_w.
struct LatticeFace {
    BoundaryKind kind = BoundaryKind::periodic;
    std::array<double, 3> velocity{0, 0, 0};
    double density = 1;
};
using LatticeFaces = std::array<LatticeFace, 6>;

// dst[to] = dst[from] + add, indices into the whole population buffer (q * stride + node).
struct CopyLink {
    std::int64_t from, to;
    double add;
};
// A bounce-back link on an obstacle, dst[to] = a dst[from] + (1 − a) dst[other] (half-way:
// a = 1, other unused); its momentum exchange is c_q (dst[from] + dst[to]).
struct SolidLink {
    std::int64_t from, to;
    int q;
    double a = 1;
    std::int64_t other = 0;
    // Where the link meets the wall, x_b + δ c_q (δ = 1/2 half-way), in global cell-index
    // coordinates (cell centre i at i): the lever arm of its momentum exchange.
    Vec3 point = Vec3::Zero();
};
// Anti-bounce-back: dst[to] = −dst[from] + 2 w_q ρ_w (1 + 4.5 (c_q·u)² − 1.5 u·u), u that of
// node before the collision.
struct PressureLink {
    std::int64_t from, to, node;
    int q;
    double density;
};

struct BoundaryLinks {
    std::vector<CopyLink> copies; // periodic images and box walls
    std::vector<SolidLink> solids;
    std::vector<PressureLink> outlets;
    std::vector<RowSpan> spans; // the fluid nodes, row by row
    // On a slab of a parallel run (PopulationHalo.hpp): the slots whose values stream across
    // the slab's lower [0] and upper [1] z face to the neighbour rank, and the slots where the
    // values from that neighbour go, both in the order (j, i, q) of the sending plane.
    std::array<std::vector<std::int64_t>, 2> haloSend, haloReceive;
};

// Which sweep the links follow: a push (two-lattice step, AA odd step), after which the kernel's
// values for boundary links sit in ghost and solid slots as described above; or a local sweep
// (AA even step), after which f_q*(x_b) sits in x_b's own slot q̄ and the links fill the ghost
// and solid slots (x_b + c_q, q) that the next (odd) sweep reads f_q̄(x_b) from. The same
// conditions, with from and to exchanged (periodic links: copied to the ghost beside the image).
enum class LinkStep { afterPush, afterLocal };

// Where the layout's nodes lie in the lattice: the whole of it (serial), or a rank's slab of
// planes z0 .. z0 + layout.cells[2] − 1 whose z faces marked halo face other ranks' slabs (the
// periodic z face too, with several ranks). A link across a halo face is neither a wall nor a
// periodic copy but a halo slot, classified exactly as the serial link (wall if it also crosses
// a non-periodic x or y face, solid if it ends on an obstacle), so the slabs give the serial
// result bit for bit.
struct SlabFrame {
    Index3 cells{0, 0, 0}; // the whole lattice
    int z0 = 0;
    std::array<bool, 2> halo{false, false}; // below, above
};

// solid: 1 where a node is an obstacle (nullptr: none), indexed with the lattice's (global)
// indices; on a slab with halo faces it must hold the planes across them as ghosts (unwrapped:
// the plane above the last one of a periodic z axis at k = nz). distance: the obstacles'
// signed distance at the nodes (negative in solids), indexed and ghosted as solid, for
// interpolated bounce-back (nullptr: half-way bounce-back).
BoundaryLinks buildBoundaryLinks(const LatticeInfo& lattice, const Layout& layout,
                                 const LatticeFaces& faces, const Field<std::uint8_t>* solid,
                                 LinkStep step = LinkStep::afterPush);
BoundaryLinks buildBoundaryLinks(const LatticeInfo& lattice, const Layout& layout,
                                 const LatticeFaces& faces, const Field<std::uint8_t>* solid,
                                 LinkStep step, const SlabFrame& frame,
                                 const Field<double>* distance = nullptr);

} // namespace fieldkit::lbm
