#pragma once
// The diagnostics of METHODS §6, one definition for every binary: the solvers' in-run rows of
// postProcessing/diagnostics.csv and the fieldDiagnostics utility both call computeDiagnostics.
// Energies and enstrophy are volume averages per unit mass; mass, momentum and angular
// momentum are totals. Angular momentum is taken about the box centre with minimum-image
// separations.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/Field.hpp"
#include "core/Grid.hpp"
#include "core/ParticleSet.hpp"
#include "core/Vec3.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"

namespace fieldkit {

class Spectral;

struct Diagnostics {
    double mass = 0;
    Vec3 momentum = Vec3::Zero();
    Vec3 angularMomentum = Vec3::Zero();
    double kineticEnergy = 0;
    double enstrophy = 0;
    double helicity = 0;
    double dissipation = 0; // 2 nu enstrophy
    double maxDivergence = 0;
    std::optional<double> maxDivergenceOmega;
};

// Column names in CSV order (after "time"); maxDivergenceOmega only when withOmega.
std::vector<std::string> diagnosticsColumns(bool withOmega);
std::vector<double> diagnosticsValues(const Diagnostics& d);
// The comment line stating the definitions, for the head of every diagnostics CSV.
// `divergence` names the operator behind maxDivergence.
inline constexpr const char* centralDivergence = "central differences";
inline constexpr const char* staggeredDivergence = "the two-point divergence of the staggered "
                                                   "faces Uf";
std::string diagnosticsDefinitions(const Grid& grid, const char* divergence = centralDivergence);

// D_p of a particle at x for row `component` of its C_p (METHODS §1), for the affine part of
// APIC's angular momentum: B_p's row a is C_p's row a times it. On a cell-centred grid every
// row has the same D_p; on the staggered grid row a's is that of component a's face lattice
// (they differ for the linear kernel only).
using InertiaOf = std::function<Mat3(const Vec3& x, int component)>;

struct DiagnosticsInput {
    const Grid* grid = nullptr;
    const VectorField* U = nullptr;     // grid velocity (required)
    const VectorField* omega = nullptr; // vorticity when the solver has one
    const ScalarField* rho = nullptr;   // density field, else uniform rho0
    double rho0 = 1;
    double nu = 0;
    const ParticleSet* particles = nullptr; // when set: mass, momenta and energy from particles
    InertiaOf inertia;                      // with particles that carry C (APIC)
    // The curl on a periodic grid when omega is not given (serially made here when null).
    Spectral* spectral = nullptr;
    // The solver's own discrete divergence of its velocity (pic3d: the two-point D of its
    // staggered faces, already combined over ranks), reported as maxDivergence in place of the
    // central differences of U.
    std::optional<double> maxDivergence;
};

Diagnostics computeDiagnostics(const DiagnosticsInput& in);
// The same on the slabs of a parallel run (collective; the grid fields are the rank's slab),
// the one entry point of every solver: serially it is the first. Each rank's partial sums and
// maxima over its slab (parallelSum, deterministic within the rank), the averages weighted by
// the slab's share of the cells, combined by one Communicator::sum (MPI_Allreduce: reproducible
// for a given rank count; across rank counts the summation order differs, so the values agree
// to round-off). The central divergences read ghost planes across the slab faces. By input:
//  - uniform density (vortex3d; omega given): the grid's values;
//  - a density field rho (lbm3d): mass Σ ρ ΔV, energy Σ ½ρ|u|² / Σ ρ; the vorticity from omega,
//    else the spectral curl, else central differences;
//  - particles (each rank's own; omega given, or the spectral curl of U): mass, momenta
//    and energy are the particles' as serially, from the ranks' partial sums (the energy as
//    Σ ½ m|v|² / Σ m of the totals); maxDivergenceOmega only when omega is given, as serially.
Diagnostics computeDiagnostics(const DiagnosticsInput& in, const parallel::SlabDecomposition& slabs,
                               const parallel::Communicator& comm);

// The pieces, for tests and solvers that need one of them.
double gridMass(const Grid& g, const ScalarField* rho, double rho0);
Vec3 gridMomentum(const VectorField& U, const ScalarField* rho, double rho0);
Vec3 gridAngularMomentum(const VectorField& U, const ScalarField* rho, double rho0);
double gridKineticEnergy(const VectorField& U, const ScalarField* rho, double rho0);
double enstrophyOf(const VectorField& omega);                      // ½⟨|ω|²⟩
double helicityOf(const VectorField& U, const VectorField& omega); // ⟨u·ω⟩
// max |∇·v| by second-order central differences, one-sided (second order) at walls.
double maxCentralDivergence(const VectorField& v);
// ∇×u by the same central differences (for grids with walls, where no FFT applies).
void centralCurl(const VectorField& u, VectorField& omega);
// ∇u by the same central differences: component 3 i + j = ∂u_i/∂x_j (GradientField's layout).
void centralGradient(const VectorField& u, Field<double>& gradU);
// The vorticity METHODS §6 uses: spectral curl on a fully periodic grid, central elsewhere.
void vorticityOf(const VectorField& U, VectorField& omega, Spectral* spectral);

double particleMass(const ParticleSet& p);
Vec3 particleMomentum(const ParticleSet& p);
Vec3 particleAngularMomentum(const ParticleSet& p, const Grid& g, const InertiaOf& inertia);
double particleKineticEnergy(const ParticleSet& p);

} // namespace fieldkit
