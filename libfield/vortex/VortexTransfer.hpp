#pragma once
// Particle-grid transfers of the vortex methods over the kernels of METHODS §1 and
// vortex/InterpolationKernels.hpp: spreading circulation onto the grid (M4'), sampling grid
// fields at points (vortex particles, covector back-traces), and remeshing.
//
// Spreading is race-free and independent of the thread count (the slab colouring of
// particles/SlabPlan.hpp, each slab's particles in stored order), as in pic3d's transfers.
#include <array>
#include <memory>
#include <vector>

#include "core/Field.hpp"
#include "core/ParticleSet.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/Halo.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "spectral/Spectral.hpp"
#include "vortex/InterpolationKernels.hpp"

namespace fieldkit::vortex {

using PointArrays = std::array<std::vector<double>, 3>; // x, y, z of each point

// Every kernel here interpolates (weight 1 on a node the point sits on, 0 elsewhere), so when
// the points are exactly the cell centres in node order (particles just remeshed, the first
// stage of a back-trace) spreading and sampling reduce to copies of the node values; the
// functions below take that path, which differs from the general one by round-off only (the
// weights of a point at a centre are 1 and 0 to round-off) and depends on the points alone.
bool onCellCentres(const Grid& grid, const PointArrays& x);

// ω_i = Σ_p α_p M4'((x_i − x_p)/dx) / ΔV over particles that carry alpha: particles/' scatter
// (spreadToGrid), or a copy of α/ΔV on the cell centres. On the slab of a parallel run
// (collective) the particles are spread into a copy of the slab with vicGhostPlanes() ghost
// planes (x and y wrapped, z not), the ghost planes are added to the planes they image on the
// owning ranks (parallel::addGhostsToOwners), and omega (the slab) is the result; a footprint
// beyond the ghost planes is a RunError on every rank.
void spreadVorticity(const ParticleSet& p, const parallel::SlabDecomposition& slabs,
                     const parallel::Communicator& comm, VectorField& omega);
// The same on the whole grid of one rank.
void spreadVorticity(const ParticleSet& p, VectorField& omega);

// The fields sampled at points: on one rank the whole grid (x, y, z wrap periodically), on the
// slab of a parallel run the rank's z-planes and ghost planes (x and y wrap, z does not: the
// ghost planes hold the planes across the slab's faces, periodic ones included), the points
// being the rank's (back-traces, its particles). On a slab, a point whose stencil reaches beyond
// the ghost planes is a RunError (never a wrong read).
using SampledField = parallel::GhostedField<double>;

// values[c][q] = f_c(x_q) = Σ_i w_i(x_q) f_c,i with the kernel, for a 3-component field.
void sampleVector(const SampledField& f, InterpolationKernel kernel, const PointArrays& x,
                  PointArrays& values);
// The same on the whole grid of one rank.
void sampleVector(const VectorField& f, InterpolationKernel kernel, const PointArrays& x,
                  PointArrays& values);
// The ghost width sampleVector on a slab needs for back-traces of at most one cell's move along z
// (Courant number <= 1): a W-node kernel at s = k + 1/2 + δ reads planes floor(k + δ) − (W/2 − 1)
// to floor(k + δ) + W/2, so W/2 + 1 planes serve |δ| < 2, leaving room for the overshoot of the
// interpolated stage velocities over max |u|.
int slabGhostPlanes(InterpolationKernel kernel);

struct PaddedRows;

// A 3-component field sampled more than once (the stages of a back-trace): its node buffer is
// built on the first sample that needs the kernel, then reused. sampleVector is one sample of a
// VectorSampler. The field must outlive it.
class VectorSampler {
public:
    explicit VectorSampler(const SampledField& f);
    ~VectorSampler();
    void sample(InterpolationKernel kernel, const PointArrays& x, PointArrays& values) const;

private:
    const VectorField& f_;
    bool onSlab_;
    mutable std::unique_ptr<PaddedRows> rows_;
};

// u and ∇u at the points with M4' (the vortex-in-cell interpolation).
struct VelocitySamples {
    PointArrays u;
    std::array<std::vector<double>, 9> grad; // 3 i + j: ∂u_i/∂x_j
};
void sampleVelocityAndGradient(const SampledField& u, const SampledField& gradU,
                               const PointArrays& x, VelocitySamples& out);
// The same on the whole grid of one rank.
void sampleVelocityAndGradient(const VectorField& u, const GradientField& gradU,
                               const PointArrays& x, VelocitySamples& out);

// The vortex-in-cell transfers on a slab of a parallel run. The rank's particles lie in its slab
// at the start of a step; a Runge-Kutta stage moves them by less than 2 cells along z (twice the
// Courant limit, room for the overshoot of the stage velocities), so a particle's s = z/dz lies
// in (z0 − 2, z0 + planes + 2) and its M4' footprint floor(s − ½) − 1 ... floor(s − ½) + 2 in
// planes z0 − 4 ... z0 + planes + 3: 4 ghost planes each side.
int vicGhostPlanes();

// One particle per cell at the cell centres, alpha = ω_i ΔV, mass = ρ ΔV, v = u_i: over the
// whole grid, or the rank's slab (fields on the slab), in node order (x fastest, then y, z).
void particlesOnGrid(const VectorField& omega, const VectorField& u, double rho, ParticleSet& p);

} // namespace fieldkit::vortex
