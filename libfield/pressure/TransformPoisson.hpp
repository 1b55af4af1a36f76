#pragma once
// The direct solves of L p = b on a box full of fluid (PoissonSolver.hpp's spectral and cosine):
// L diagonalises in one real-to-real transform per axis, chosen by the axis's faces, so
// p̂ = −b̂ / Σ_a λ_a(m_a) with the 7-point Laplacian's eigenvalues λ = (2 sin(θ/2)/dx)²:
//   periodic            R2HC / HC2R          θ = 2π m/n (m folded to min(m, n − m))
//   wall | wall         REDFT10 / REDFT01    θ = π m/n
//   outlet | outlet     RODFT10 / RODFT01    θ = π (m + 1)/n
//   wall | outlet       REDFT11 (its own inverse), outlet | wall RODFT11: θ = π (m + ½)/n
// On one rank FFTW's serial r2r plan, with -parallel FFTW-MPI's on the same z-slabs (modes in
// FFTW's transposed y-slab layout), planned once with FFTW_ESTIMATE (the same plan every run, so
// restarts continue bit for bit).
#include <memory>

#include "pressure/PoissonSolver.hpp"

namespace fieldkit::pressure {

class TransformPoisson final : public PoissonSolver {
public:
    // std::invalid_argument unless every cell is fluid. Collective.
    explicit TransformPoisson(const PressureDomain& domain);
    ~TransformPoisson() override;
    TransformPoisson(const TransformPoisson&) = delete;
    TransformPoisson& operator=(const TransformPoisson&) = delete;

    PoissonReport solve(const ScalarField& b, ScalarField& p) override;
    PoissonMethod method() const override;

    // The forward and the inverse transform and nothing else, out = N · in (unnormalised): the
    // floor solve()'s cost is measured against.
    void roundTripUnnormalised(const ScalarField& in, ScalarField& out);

private:
    struct Plans;
    PressureDomain domain_;
    std::unique_ptr<Plans> plans_;
};

} // namespace fieldkit::pressure
