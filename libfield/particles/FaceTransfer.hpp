#pragma once
// The transfers of METHODS §2 on the staggered (MAC) grid of §3a: velocity component a lives on
// the faces normal to axis a, and each component moves between the particles and its own face
// lattice with the B-spline kernels of §1 (Jiang et al. 2015 §5: APIC with one affine vector
// c_{p,a} per component, row a of C_p).
//
// Layout: a face field is a VectorField with the cell grid's layout; component a at cell index
// (i, j, k) is the face below cell (i, j, k) along a, at x_a = origin_a + i_a dx_a, centred on
// the other axes. A face lattice is then the cell lattice shifted by −dx_a/2 along a: the same
// node count on a periodic axis; on a wall axis the last face (i_a = n_a, the upper wall) is not
// stored: the transfers hold it as a node whose value is the wall's normal velocity, zero (its
// deposit is dropped), so that both walls are treated alike: the wall's face a node, the faces
// beyond it mirror images (WallSlip below). Slabs (-parallel, z): as
// for the cell fields (particles/Transfer.hpp), the faces of a slab's cells and its ghost planes.
//
// What holds, as for the cell-centred transfers: P2G conserves mass per component and linear
// momentum exactly; APIC's round trip conserves angular momentum (METHODS §6, ℓ_p from
// B_p = C_p D_p, with D_p the same dx²/4 or dx²/3 per axis on every face lattice); results do
// not depend on the thread count.
#include <array>
#include <vector>

#include "core/Field.hpp"
#include "core/ParticleSet.hpp"
#include "particles/Interpolation.hpp"
#include "particles/Kernels.hpp"
#include "particles/Transfer.hpp"

namespace fieldkit {

// Component a's face position of cell index (i, j, k).
Vec3 facePosition(const Grid& g, int axis, int i, int j, int k);
// The grid whose cell centres are component a's faces (the cells shifted by −dx_a/2 along a),
// e.g. for kernelInertia of a row of C_p.
Grid faceGrid(const Grid& cells, int axis);

// Walls as mirrors: beyond a wall the transfers see the mirror image of the faces inside, so
// that a footprint near a wall is whole. The normal component is odd about the wall (no
// penetration; the wall face itself is 0); the tangential components are even (free slip, an
// inviscid wall) or odd about the wall's velocity (no slip: u_image = 2 u_wall − u_inside, a
// movingWall's velocity, 0 for a wall). Gathers (G2P, interpolation, advection) read the
// images; P2G adds each deposit beyond a wall to the face it mirrors as an image particle's
// (m, m u_image), so next to a wall u = (m u)/m averages particles and images alike.
enum class WallSlip { free, noSlip };

// m_{i,a} = Σ_p w^a_ip m_p and (m u)_{i,a} = Σ_p w^a_ip m_p (v_{p,a} + c_{p,a}·(x^a_i − x_p)),
// the affine term only when withAffine. Both face fields (3 components each) are overwritten.
void particleToFacesMomentum(const ParticleSet& p, KernelType kernel, bool withAffine,
                             VectorField& faceMass, VectorField& faceMomentum,
                             WallSlip slip = WallSlip::free);
// As particleToFacesMomentum, then u_{i,a} = (m u)_{i,a} / m_{i,a} where m_{i,a} > 0, else 0.
void particleToFaces(const ParticleSet& p, KernelType kernel, bool withAffine,
                     VectorField& faceMass, VectorField& faceVelocity,
                     WallSlip slip = WallSlip::free);

// u_{i,a} = (m u)_{i,a} / m_{i,a} where m_{i,a} > 0, else 0, on the owned faces (a slab's,
// after parallel::addGhostsToOwners). velocity may be the momentum field itself.
void faceVelocityFromMomentum(const VectorField& faceMass, const VectorField& faceMomentum,
                              VectorField& faceVelocity);

// Grid to particle per component, the schemes of gridToParticle (particles/Transfer.hpp) with
// the face lattices: v_{p,a} = Σ_i w^a_ip u_{i,a} (pic, apic), the FLIP increment, the blend;
// apic's c_{p,a} = D_p⁻¹ Σ_i w^a_ip u_{i,a} (x^a_i − x_p) (linear kernel: Σ_i u_{i,a} ∇w^a_ip).
void facesToParticles(ParticleSet& p, KernelType kernel, TransferScheme scheme, double flipRatio,
                      const VectorField& uNew, const VectorField& uOld,
                      WallSlip slip = WallSlip::free);

// values[a][q] = Σ_i w^a_i(x_q) u_{i,a}: the face field sampled at points (resized to match x).
// A slab field must have its ghost planes filled, and the points must lie within them.
void interpolateFaces(const VectorField& u, KernelType kernel,
                      const std::array<std::vector<double>, 3>& x,
                      std::array<std::vector<double>, 3>& values, WallSlip slip = WallSlip::free);

// Particle advection (particles/Interpolation.hpp's schemes) through a face field: euler with
// v_p, rk2 and rk3 with each stage's velocity from interpolateFaces; wrapped into the box on
// periodic axes. On a slab u's ghost planes must be filled and every stage stay within them.
void advectThroughFaces(ParticleSet& p, AdvectionScheme scheme, double dt, const VectorField& u,
                        KernelType kernel, WallSlip slip = WallSlip::free);

} // namespace fieldkit
