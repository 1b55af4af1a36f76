#pragma once
// The staggered (MAC) velocity of METHODS §3a as fields (particles/FaceTransfer.hpp's layout:
// component a at index i is the face below cell i along a) and the operators on it that do not
// solve anything: the two-point divergence D of PressureDomain's face rules, and the
// conversions between faces and cell centres (a cell's value is the mean of its two faces, a
// face's the mean of its two cells: what is written as U for ParaView and what a start from
// setFields' cell-centred U gives the faces). The upper boundary faces of a wall axis are not
// stored: their value is the box face's normal velocity (boundaryFaceVelocity).
#include "core/Field.hpp"
#include "pressure/PressureDomain.hpp"

namespace fieldkit::pressure {

// The normal velocity a box face of kind wall, movingWall or inlet prescribes along its axis
// (0, 0, the inlet's velocity component); 0 for the other kinds.
double boundaryFaceVelocity(const Grid& g, int axis, int side);

// out = D u on the fluid cells, 0 elsewhere (u: this rank's slab, its ghosts not read; out:
// the slab). Faces next to solid cells count as the solid's velocity, 0. Collective.
void faceDivergence(const PressureDomain& domain, const VectorField& u, ScalarField& out);
// max |D u| over the fluid cells of every rank. Collective.
double maxFaceDivergence(const PressureDomain& domain, const VectorField& u);

// cells_a(i) = (u_a(i) + u_a(i + e_a)) / 2 on this rank's slab. Collective.
void cellsFromFaces(const PressureDomain& domain, const VectorField& faces, VectorField& cells);
// faces_a(i) = (U_a(i − e_a) + U_a(i)) / 2, the box faces of wall axes their prescribed
// value. Collective.
void facesFromCells(const PressureDomain& domain, const VectorField& cells, VectorField& faces);

// u += ν Δt ∇²u on every face inside the box (the wall faces of a component's own axis keep
// their value): the explicit viscous step on the staggered grid, the 7-point Laplacian of each
// component with the walls' mirror images beyond them (no slip: the tangential image is
// 2 u_wall − u, the normal one −u), and likewise beyond an obstacle's faces (no slip on the
// staircase of solid cells; the obstacles' own faces keep their value, the projection sets
// them to 0). Stable for Δt ≤ explicitViscousLimit. Collective.
void diffuseExplicitly(const PressureDomain& domain, VectorField& u, double nu, double dt);
// 1 / (2 ν Σ_a 1/dx_a²) over the axes of more than one cell (dx²/(2 d ν) on a uniform grid).
double explicitViscousLimit(const Grid& g, double nu);

} // namespace fieldkit::pressure
