#pragma once
// The iterative solve of L p = b (PoissonSolver.hpp's multigrid): conjugate gradients on −L
// (symmetric positive definite on the fluid cells; semi-definite when singular) preconditioned
// by one V-cycle of hypre's structured multigrid PFMG (weighted Jacobi smoothing, so the
// preconditioner is symmetric as CG needs), through hypre's Struct interface: each rank gives
// hypre its z-slab as one box, so the code is the same on one rank (MPI_COMM_SELF, MPI started
// for it: parallel/LibraryMpi.hpp) and on many. The matrix and the multigrid hierarchy are set
// up once in the constructor (warm solves only iterate); p's value on entry is the first guess.
// Solid and air cells are identity rows with a zero right-hand side, so their p is 0.
#include <memory>

#include "pressure/PoissonSolver.hpp"

namespace fieldkit::pressure {

class MultigridPoisson final : public PoissonSolver {
public:
    // RunError if hypre fails to set up. Collective.
    MultigridPoisson(const PressureDomain& domain, const SolverControls& controls);
    ~MultigridPoisson() override;
    MultigridPoisson(const MultigridPoisson&) = delete;
    MultigridPoisson& operator=(const MultigridPoisson&) = delete;

    // converged: hypre's PCG met ‖r‖₂/‖b‖₂ ≤ tolerance within maxIterations;
    // relativeResidual: hypre's final ‖r‖₂/‖b‖₂.
    PoissonReport solve(const ScalarField& b, ScalarField& p) override;
    PoissonMethod method() const override { return PoissonMethod::multigrid; }

private:
    struct Hypre;
    PressureDomain domain_;
    SolverControls controls_;
    std::unique_ptr<Hypre> hypre_;
};

} // namespace fieldkit::pressure
