#pragma once
// The steps of one pic3d time step, in the order of METHODS.md section 2, on the staggered
// grid of section 3a (each velocity component on its faces), on this rank's slab of the grid
// and its particles; with the serial stand-in communicator (the slab is the whole
// grid) they are the serial steps and make no MPI call.
#include <optional>

#include "PicSettings.hpp"
#include "PicState.hpp"
#include "case/Case.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "pressure/FaceProjection.hpp"
#include "spectral/Spectral.hpp"

namespace fieldkit::pic3d {

// Ghost planes of the transfer fields on a slab: the kernels reach 2 cells from a particle's
// cell, and a particle on a slab face may be counted in the cell below it by the stencil's
// rounding (x/dx against SlabDecomposition::ownerOf's division): 3.
constexpr int transferGhostPlanes = 3;
// Ghost planes of the velocity copy rk2 and rk3 sample: the stages move a particle by up to
// 2 cells (a Courant number <= 1 on the particles, with room for the grid velocity's overshoot
// of it) before the 3 planes of a transfer: 5.
constexpr int advectionGhostPlanes = 5;

// 1. x_p += dt v_p (euler) or through the face velocity `through` (rk2, rk3: the last projected
//    field, s.faceVelocity, in METHODS §2's step); wrapped into the box. On slabs each particle
//    then migrates to the rank owning its cell; rk2 and rk3 sample a copy of the velocity with
//    advectionGhostPlanes filled. Particles carried into an obstacle are moved back out
//    (particles/Obstacles.hpp) before they migrate.
void advectParticles(State& s, const Settings& settings, double dt, const VectorField& through,
                     const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm);
// 2. m_{i,a}, u_{i,a} from the particles on each component's faces (with APIC's affine term);
//    u^old kept for FLIP. On slabs m and (mu) go into the slab and its ghost planes, the ghosts
//    are added into the faces they image (parallel::addGhostsToOwners), then u = (mu) / m.
void transferToGrid(State& s, const Settings& settings, const parallel::SlabDecomposition& slabs,
                    const parallel::Communicator& comm);
// 3. u_{i,a} += g_a dt where m_{i,a} > 0, and the viscous step: on a periodic box without
//    obstacles (spectral given) the exact factor exp(-nu k^2 dt) on each component, with walls
//    or obstacles the explicit step of pressure/StaggeredFields.hpp on `walls`' cells (no slip
//    on walls, lids and obstacles).
void applyForces(State& s, const PhysicalProperties& physics, Spectral* spectral,
                 const pressure::PressureDomain* walls, double dt);
// 4. u <- u − (dt/rho) G p with D u = 0 (pressure/FaceProjection.hpp), and the pressure p
//    (projection may be null with projection = none).
pressure::PoissonReport projectVelocity(State& s, const Settings& settings,
                                        const pressure::FaceProjection* projection, double rho,
                                        double dt);
// 5. v_p (and C_p) from the faces; on slabs the ghost planes of u filled from their owners
//    first.
void transferToParticles(State& s, const Settings& settings,
                         const parallel::SlabDecomposition& slabs,
                         const parallel::Communicator& comm);

// Advection-reflection (METHODS §2a), between the stages above:
// before the first half step's advection: keeps u⁰;
void keepStartOfStep(State& s);
// after the first half step's forces: keeps ũ, the velocity the projection starts from;
void keepUnprojectedVelocity(State& s);
// after its projection: the particles take û = 2 u^½ − ũ the way step 5 takes the projected
// field (FLIP and the blend add û − v_i^old: the forces' change once, the projection's twice;
// for euler advection v_p⁰ is kept first);
void reflectToParticles(State& s, const Settings& settings,
                        const parallel::SlabDecomposition& slabs,
                        const parallel::Communicator& comm);
// the second half step's advection, with the extrapolated velocity 2 u^½ − u⁰ (rk2, rk3 through
// that grid field; euler by x_p += dt (2 u^½(x_p) − v_p⁰), so that with the first half
// x_p¹ = x_p⁰ + 2 dt u^½(x_p^½), the midpoint rule).
void advectSecondHalf(State& s, const Settings& settings, double dt,
                      const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm);

// The largest step maxCo allows on the fastest particle of every rank (nothing when all are at
// rest), and the fastest particle's Courant number max |v_p| dt / dx.
std::optional<double>
courantDeltaT(const State& s, const Grid& g, std::optional<double> maxCo,
              const parallel::Communicator& comm = parallel::Communicator::serial());
double courantNumber(const State& s, const Grid& g, double dt,
                     const parallel::Communicator& comm = parallel::Communicator::serial());

} // namespace fieldkit::pic3d
