#pragma once
// The blow-up checks of a diagnostics row, written once for every solver; each gives its own
// thresholds and the words its users need. A failed check is the RunError
// "WHERE: WHAT; HINT", the same on every rank (the row is the ranks' combined one), raised
// before the time is written so that the last written time is the last good one.
#include <optional>
#include <string>

#include "diagnostics/Diagnostics.hpp"

namespace fieldkit {

struct HealthRules {
    std::string nonFinite = "velocity"; // what a non-finite row is called
    // The kinetic energy above which the run has blown up, and how the message names the
    // limit ("100 times its initial 0.125"); none: no energy limit.
    std::optional<double> maxKineticEnergy;
    std::string energyLimit;
    bool positiveMass = false; // the total mass must stay above zero (lbm3d's density)
};

// where: "step 12 (time 0.3)"; hint: "; the time step is likely too large: ...". finite: the
// solver's other values of the row (e.g. lbm3d's obstacle force) are finite.
void checkHealthy(const Diagnostics& d, const HealthRules& rules, const std::string& where,
                  const std::string& hint, bool finite = true);

} // namespace fieldkit
