#pragma once
// Spectral operators on a fully periodic grid (METHODS §0, §3, §5), on FFTW's real-to-complex
// transforms: Helmholtz projection with its pressure, Poisson solve, gradient, divergence, curl,
// velocity from vorticity and the exact viscous factor, and vortex3d's filtered velocity solves.
// One type for one rank and many: made on the grid's z-slab decomposition and a communicator,
// each rank passes its slab fields (SlabDecomposition::localGrid(), any ghost width, ghosts
// untouched) and holds the Fourier modes of the same z-planes. With Communicator::serial() the
// slab is the whole grid and no MPI call is made; with -parallel (even on one rank) the
// transforms are FFTW-MPI's, whose results equal the serial ones to round-off (a different FFT
// factorisation, not the same bits). The transforms are planned once in the constructor and
// executed on every call; no call allocates (but the first pressure projection and the first
// filtered solve).
//
// Conventions: k = 2π m / L with m in [-n/2, n/2) per axis. A mode with the Nyquist index
// m = -n/2 on any even axis is set to zero by every derivative, projection and Poisson solve
// (diffuse() keeps it: it is a filter, not a derivative). Derivative::centralDifference replaces
// k by the modified wavenumber k'_a = sin(k_a dx_a)/dx_a of the second-order central difference,
// so the results match central-difference stencils to round-off.
#include <complex>
#include <cstdint>
#include <filesystem>
#include <memory>

#include "core/Field.hpp"
#include "core/Grid.hpp"
#include "core/Vec3.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"

namespace fieldkit {

enum class FftPlanner { estimate, measure };
// exact k, or the modified wavenumber k' = sin(k dx)/dx of second-order central differences
enum class Derivative { spectral, centralDifference };

// ∇u as a 9-component field, component 3 i + j = ∂u_i/∂x_j.
using GradientField = Field<double>;
inline GradientField makeGradientField(const Grid& g) { return GradientField(g, 9, 0, "gradU"); }
// ω = ∇ × u from the gradient (ω_x = ∂w/∂y − ∂v/∂z, ...): the curl at no transform's cost.
void vorticityFromGradient(const GradientField& gradU, VectorField& omega);

// The filter folded into vortex3d's solves. Dealiasing (2/3 rule, Orszag): every mode with
// 3|m_a| >= n_a on some axis a is set to zero, so a quadratic product of two filtered fields
// aliases only onto modes the next filter removes.
struct SpectralFilter {
    bool dealias = true; // 2/3 rule
    double nu = 0;       // viscous factor exp(-nu |k|^2 tau) ...
    double tau = 0;      // ... over the time tau
};

namespace detail {
struct SpectralState; // FFTW plans, buffers and wavenumber tables (keeps fftw3.h out of here)
}

class Spectral {
public:
    // Plans the transforms with FFTW_MEASURE or FFTW_ESTIMATE, threaded on
    // omp_get_max_threads() threads (the spectral-space loops use the same count). If
    // wisdomFile is non-empty it is imported before planning when it exists (InputError if it
    // is not FFTW wisdom) and, after planning, written atomically when it did not exist or its
    // content changed, so a restarted run with the same thread count plans the same
    // transforms and continues bit-identically. A -parallel run keeps its wisdom in
    // mpiWisdomFile(wisdomFile) (rank 0 reads and writes it; the InputError is thrown on every
    // rank). Collective with -parallel. Throws std::invalid_argument for a grid that is not
    // periodic on every axis.
    Spectral(const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm,
             FftPlanner planner = FftPlanner::measure, std::filesystem::path wisdomFile = {});
    // The one-rank case on the whole grid (std::invalid_argument if its local box is not).
    explicit Spectral(const Grid& grid, FftPlanner planner = FftPlanner::measure,
                      std::filesystem::path wisdomFile = {});
    ~Spectral();
    // Movable (a moved-from object may only be destroyed or assigned to), not copyable.
    Spectral(Spectral&&) noexcept;
    Spectral& operator=(Spectral&&) noexcept;
    Spectral(const Spectral&) = delete;
    Spectral& operator=(const Spectral&) = delete;

    // All collective with -parallel; fields are the rank's slab.

    // Helmholtz projection in place: û ← û − k (k·û)/|k|² for k ≠ 0, the mean (k = 0) kept,
    // Nyquist modes zeroed; for centralDifference also the modes with |k'| = 0, k ≠ 0.
    void project(VectorField& u, Derivative d = Derivative::spectral);
    // Same, and the pressure p̂ = −i ρ (k·û)/(Δt |k|²), p̂(0) = 0, of the pre-projection û
    // (k' for centralDifference): u_projected = u − (Δt/ρ) ∇p.
    void project(VectorField& u, ScalarField& pressure, double rho, double dt,
                 Derivative d = Derivative::spectral);
    // Solves lap(phi) = rhs with mean(phi) = 0; the mean of rhs is ignored. For
    // centralDifference the Laplacian is −|k'|², the central divergence of the central gradient.
    void solvePoisson(const ScalarField& rhs, ScalarField& phi,
                      Derivative d = Derivative::spectral);
    void gradient(const ScalarField& phi, VectorField& grad, Derivative d = Derivative::spectral);
    void divergence(const VectorField& u, ScalarField& div, Derivative d = Derivative::spectral);
    // omega may be the same field as u.
    void curl(const VectorField& u, VectorField& omega, Derivative d = Derivative::spectral);
    // ψ̂ = ω̂/|k|², û = i k × ψ̂ (exact k); the result is mean-free. curl(u) is the solenoidal
    // part of omega without its mean. u may be the same field as omega.
    void velocityFromVorticity(const VectorField& omega, VectorField& u);
    // Multiplies every Fourier mode of every component by exp(−ν |k|² Δt), the exact viscous
    // factor (exact k). ScalarField and VectorField are one type (Field<double>), so this one
    // function is both diffuse(VectorField&, ...) and diffuse(ScalarField&, ...).
    void diffuse(Field<double>& f, double nu, double dt);

    // vortex3d's solves, with the fewest transforms, the filter folded into the pass over the
    // modes. u = the Biot-Savart velocity of filter(P ω) (its solenoidal, dealiased, diffused
    // part) plus the mean flow, and gradU = ∇u: 3 forward, 3 inverse for u and 8 for ∇u
    // (∂w/∂z = −∂u/∂x − ∂v/∂y, since û is solenoidal).
    void velocityFromVorticity(const VectorField& omega, const SpectralFilter& filter,
                               const Vec3& mean, VectorField& u, GradientField& gradU);
    // f ← filter(P f) with its mean (k = 0 mode) set to `mean`: the projection of METHODS §3
    // (a velocity, or a vorticity with mean zero) with dealiasing and diffusion.
    void project(VectorField& f, const SpectralFilter& filter, const Vec3& mean);
    // gradU = ∇u (u is taken as solenoidal: ∂w/∂z = −∂u/∂x − ∂v/∂y).
    void velocityGradient(const VectorField& u, GradientField& gradU);
    static constexpr int transformsVelocityFromVorticity = 14;
    static constexpr int transformsProject = 6;
    static constexpr int transformsGradient = 11;

    // The size of a mode buffer for forward() and inverse(): the rank's Fourier modes
    // (local nz, ny, nx/2 + 1), x fastest, and with -parallel after them the scratch FFTW-MPI's
    // transposes need.
    std::int64_t modeBufferSize() const;
    // Unnormalised r2c of component c of the slab into `modes`, and c2r back into component c
    // (overwrites `modes`): inverse(forward(f)) = N f.
    void forward(const Field<double>& f, int c, std::complex<double>* modes);
    void inverse(std::complex<double>* modes, Field<double>& f, int c);
    // The three forward and three inverse transforms of project() and nothing else:
    // out = N · in (unnormalised). The floor that project()'s cost is measured against.
    void roundTripUnnormalised(const VectorField& in, VectorField& out);

    // The grid with the rank's slab as its local box (serially the whole grid).
    const Grid& grid() const;
    const parallel::SlabDecomposition& slabs() const;
    const parallel::Communicator& communicator() const;
    int threads() const;

    // Drops FFTW's in-memory wisdom, as a fresh process would start (tests of the wisdom file).
    static void forgetWisdom();

private:
    std::unique_ptr<detail::SpectralState> state_;
};

// The wisdom file of the parallel runs of a case: `<serial file>.mpi` (empty stays empty). FFTW's
// wisdom header signs the set of registered solvers, which fftw_mpi_init extends, so the
// serial and the MPI planners reject each other's wisdom: each kind of run keeps its own file.
std::filesystem::path mpiWisdomFile(const std::filesystem::path& serialWisdomFile);

} // namespace fieldkit
