#pragma once
// Particle-grid transfers of METHODS §2 (PIC, FLIP, the PIC/FLIP blend and APIC) over the
// B-spline kernels of §1, with the footprint rules of particles/Stencil.hpp.
//
// Grid fields are cell-centred and cover the whole grid (serial runs: interior == global; their
// ghost layers are neither read nor written beyond being zeroed by particleToGrid, so call
// fillPeriodicGhosts afterwards where a stencil needs them), or are a parallel run's z slab with
// ghost planes (interior differs from the grid along z only): x and y wrap within the rank, z
// reads and writes the ghost planes, and a footprint beyond them is a RunError. On a slab,
// particleToGridMomentum writes the ghost planes (fold them with parallel::addGhostsToOwners, then
// velocityFromMomentum), and gridToParticle reads them (parallel::fillGhosts first).
//
// Results are deterministic and independent of the thread count: particle-to-grid splits the
// grid into fixed slabs along its longest axis, runs the even slabs and then the odd ones in
// parallel (slabs of one colour have disjoint footprints), and adds each slab's particles in
// their stored order. Call sortByCell (particles/ParticleSort.hpp) now and then so that this
// order is also cache friendly.
#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "core/Field.hpp"
#include "core/ParticleSet.hpp"
#include "particles/Kernels.hpp"

namespace fieldkit {

enum class TransferScheme { pic, flip, blend, apic };

std::string_view toString(TransferScheme scheme);
std::optional<TransferScheme> transferSchemeFromName(std::string_view name);

// m_i = Σ_p w_ip m_p and (mv)_i = Σ_p w_ip m_p (v_p + C_p (x_i - x_p)), the affine term only when
// withAffine (which needs p.hasAffine()). Both fields are overwritten.
void particleToGridMomentum(const ParticleSet& p, KernelType kernel, bool withAffine,
                            ScalarField& gridMass, VectorField& gridMomentum);

// As particleToGridMomentum, then v_i = (mv)_i / m_i where m_i > 0 and 0 elsewhere.
void particleToGrid(const ParticleSet& p, KernelType kernel, bool withAffine, ScalarField& gridMass,
                    VectorField& gridVelocity);

// out_i = Σ_p w_ip scale a_p for a 3-vector a_p per particle (values[c][p]) with the kernel K of
// particles/Kernels.hpp: the scatter of particleToGridMomentum without the mass (vortex-in-cell's
// ω_i = Σ_p α_p M4'(x_i − x_p) / ΔV, instantiated for M4PrimeKernel). out is overwritten over
// the nodes it holds; on a slab window its ghost planes then hold what belongs to the
// neighbours' planes (fold them with parallel::addGhostsToOwners). Returns false when a
// footprint left the window (its entries beyond it dropped), so that a parallel caller can fail
// on every rank alike.
template <class K>
bool spreadToGrid(const ParticleSet& p, const std::array<std::vector<double>, 3>& values,
                  double scale, VectorField& out);

// v_i = (mv)_i / m_i where m_i > 0, else 0, on the owned cells. velocity may be the momentum
// field itself.
void velocityFromMomentum(const ScalarField& gridMass, const VectorField& gridMomentum,
                          VectorField& gridVelocity);

// Grid to particle with the projected velocity vNew and the particle-to-grid velocity vOld:
//   pic:   v_p = Σ_i w_ip vNew_i
//   flip:  v_p += Σ_i w_ip (vNew_i - vOld_i)
//   blend: v_p = flipRatio v_p^flip + (1 - flipRatio) v_p^pic, flipRatio in [0, 1]
//   apic:  v_p = Σ_i w_ip vNew_i and C_p = B_p D_p⁻¹, B_p = Σ_i w_ip vNew_i (x_i - x_p)ᵀ
//          (D_p⁻¹ = 4/dx² quadratic, 3/dx² cubic, per axis); linear: C_p = Σ_i vNew_i ∇w_ipᵀ.
// vOld is read by flip and blend only; flipRatio by blend only. apic needs p.hasAffine(); the
// other schemes set C_p to zero when the particles carry it, since they have no affine part.
void gridToParticle(ParticleSet& p, KernelType kernel, TransferScheme scheme, double flipRatio,
                    const VectorField& vNew, const VectorField& vOld);

} // namespace fieldkit
