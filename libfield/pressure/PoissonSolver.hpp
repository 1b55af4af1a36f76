#pragma once
// One interface for the pressure solves of METHODS §3/§3a: L p = b with the L of
// PressureDomain, on this rank's slab, the same code on one rank and on many. Three solvers,
// chosen by the case:
//   spectral   a fully periodic box full of fluid: FFTW's real-to-halfcomplex transforms on
//              every axis, an exact direct solve;
//   cosine     a box full of fluid with walls or outlets: FFTW's cosine/sine transforms on the
//              non-periodic axes (REDFT10/01 between walls, RODFT10/01 between outlets,
//              REDFT11/RODFT11 for one of each), halfcomplex on the periodic ones: exact, direct;
//   multigrid  obstacles or air cells: conjugate gradients preconditioned by hypre's structured
//              multigrid (PFMG), iterated to a relative residual.
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "core/Field.hpp"
#include "pressure/PressureDomain.hpp"

namespace fieldkit::pressure {

enum class PoissonMethod { spectral, cosine, multigrid };
std::string_view toString(PoissonMethod method);

// Why `method` cannot solve on `domain` (e.g. "spectral needs every face periodic"), or nothing.
std::optional<std::string> cannotApply(PoissonMethod method, const PressureDomain& domain);
// The exact direct solve where one applies (spectral, then cosine), multigrid otherwise.
PoissonMethod automaticMethod(const PressureDomain& domain);

// When an iterative solve stops: ‖b − L p‖₂ / ‖b‖₂ ≤ tolerance, or maxIterations.
struct SolverControls {
    double tolerance = 1e-8;
    int maxIterations = 200;
};

struct PoissonReport {
    int iterations = 0; // 0 for the direct solves
    // The iterative solve's ‖b − L p‖₂ / ‖b‖₂ (hypre's, of the residual CG updates; the direct
    // solves leave it empty: they are exact to round-off, which costs a stencil pass to show,
    // PressureDomain::relativeResidual, as much as the transforms themselves).
    std::optional<double> relativeResidual;
    bool converged = true; // reached the tolerance (the direct solves: always)
};

class PoissonSolver {
public:
    virtual ~PoissonSolver() = default;
    // Solves L p = b (b, p: this rank's slab, any ghosts, untouched). p's values on entry are
    // the iterative solver's first guess (the previous step's pressure); p = 0 on solid and air
    // cells on return; with a singular L the fluid mean of b is ignored and p has fluid mean 0.
    // Collective.
    virtual PoissonReport solve(const ScalarField& b, ScalarField& p) = 0;
    virtual PoissonMethod method() const = 0;
};

// std::invalid_argument (with cannotApply's reason) when the method cannot apply. Collective.
std::unique_ptr<PoissonSolver> makePoissonSolver(PoissonMethod method, const PressureDomain& domain,
                                                 const SolverControls& controls = {});

} // namespace fieldkit::pressure
