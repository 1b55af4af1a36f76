#include "pressure/PoissonSolver.hpp"

#include <stdexcept>

#include "pressure/MultigridPoisson.hpp"
#include "pressure/TransformPoisson.hpp"

namespace fieldkit::pressure {

std::string_view toString(PoissonMethod method) {
    switch (method) {
    case PoissonMethod::spectral: return "spectral";
    case PoissonMethod::cosine: return "cosine";
    case PoissonMethod::multigrid: return "multigrid";
    }
    return "?";
}

std::optional<std::string> cannotApply(PoissonMethod method, const PressureDomain& domain) {
    const bool periodic = domain.grid().fullyPeriodic();
    switch (method) {
    case PoissonMethod::spectral:
        if (!periodic) return "spectral needs every face periodic (use cosine or multigrid)";
        if (!domain.everyCellFluid())
            return "spectral needs every cell fluid (obstacles or air need multigrid)";
        return std::nullopt;
    case PoissonMethod::cosine:
        if (!domain.everyCellFluid())
            return "cosine needs every cell fluid (obstacles or air need multigrid)";
        if (periodic) return "cosine needs a wall or outlet face (a periodic box is spectral)";
        return std::nullopt;
    case PoissonMethod::multigrid: return std::nullopt;
    }
    return "unknown method";
}

PoissonMethod automaticMethod(const PressureDomain& domain) {
    for (const PoissonMethod m : {PoissonMethod::spectral, PoissonMethod::cosine})
        if (!cannotApply(m, domain)) return m;
    return PoissonMethod::multigrid;
}

std::unique_ptr<PoissonSolver> makePoissonSolver(PoissonMethod method, const PressureDomain& domain,
                                                 const SolverControls& controls) {
    if (const auto why = cannotApply(method, domain)) throw std::invalid_argument(*why);
    if (method == PoissonMethod::multigrid)
        return std::make_unique<MultigridPoisson>(domain, controls);
    return std::make_unique<TransformPoisson>(domain);
}

} // namespace fieldkit::pressure
