#pragma once
// Spectral operators on a fully periodic grid (METHODS §0, §3, §5), on FFTW's real-to-complex
// transforms: Helmholtz projection with its pressure, Poisson solve, gradient, divergence, curl,
// velocity from vorticity and the exact viscous factor. The transforms are planned once in the
// constructor and executed on every call; no call allocates (but the first pressure projection).
//
// Conventions: k = 2π m / L with m in [-n/2, n/2) per axis. A mode with the Nyquist index
// m = -n/2 on any even axis is set to zero by every derivative, projection and Poisson solve
// (diffuse() keeps it: it is a filter, not a derivative). Derivative::centralDifference replaces
// k by the modified wavenumber k'_a = sin(k_a dx_a)/dx_a of the second-order central difference,
// so the results match central-difference stencils to round-off.
//
// Fields are read and written on their interior only (ghost layers untouched); their interior
// must be the whole grid (serial transforms). Results are the same for any number of ghosts.
#include <filesystem>
#include <memory>

#include "core/Field.hpp"
#include "core/Grid.hpp"

namespace fieldkit {

enum class FftPlanner { estimate, measure };
// exact k, or the modified wavenumber k' = sin(k dx)/dx of second-order central differences
enum class Derivative { spectral, centralDifference };

namespace detail {
struct SpectralState; // FFTW plans, buffers and wavenumber tables (keeps fftw3.h out of here)
}

class Spectral {
public:
    // Plans the r2c/c2r transforms of the grid with FFTW_MEASURE or FFTW_ESTIMATE, threaded on
    // omp_get_max_threads() threads (the spectral-space loops use the same count). If wisdomFile
    // is non-empty it is imported before planning when it exists (InputError if it is not FFTW
    // wisdom) and, after planning, written atomically when it did not exist or its content
    // changed, so a restarted run with the same thread count plans the same transforms and
    // continues bit-identically. Throws std::invalid_argument for a grid that is not periodic on
    // every axis or whose local box is not the whole grid.
    explicit Spectral(const Grid& grid, FftPlanner planner = FftPlanner::measure,
                      std::filesystem::path wisdomFile = {});
    ~Spectral();
    // Movable (a moved-from object may only be destroyed or assigned to), not copyable.
    Spectral(Spectral&&) noexcept;
    Spectral& operator=(Spectral&&) noexcept;
    Spectral(const Spectral&) = delete;
    Spectral& operator=(const Spectral&) = delete;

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

    // The three forward and three inverse transforms of project() and nothing else:
    // out = N · in (unnormalised). The floor that project()'s cost is measured against.
    void roundTripUnnormalised(const VectorField& in, VectorField& out);

    const Grid& grid() const { return grid_; }
    int threads() const;

    // Drops FFTW's in-memory wisdom, as a fresh process would start (tests of the wisdom file).
    static void forgetWisdom();

private:
    Grid grid_;
    std::unique_ptr<detail::SpectralState> state_;
};

} // namespace fieldkit
