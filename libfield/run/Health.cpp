#include "run/Health.hpp"

#include <cmath>

#include "core/Error.hpp"

namespace fieldkit {

void checkHealthy(const Diagnostics& d, const HealthRules& rules, const std::string& where,
                  const std::string& hint, bool finite) {
    if (!finite || !std::isfinite(d.kineticEnergy) || !std::isfinite(d.mass) ||
        !std::isfinite(d.momentum.squaredNorm()) || !std::isfinite(d.enstrophy))
        throw RunError(where + ": non-finite " + rules.nonFinite + hint);
    if (rules.positiveMass && !(d.mass > 0))
        throw RunError(where + ": total mass " + std::to_string(d.mass) + " is not positive" +
                       hint);
    if (rules.maxKineticEnergy && d.kineticEnergy > *rules.maxKineticEnergy)
        throw RunError(where + ": kinetic energy " + std::to_string(d.kineticEnergy) + " above " +
                       rules.energyLimit + hint);
}

} // namespace fieldkit
