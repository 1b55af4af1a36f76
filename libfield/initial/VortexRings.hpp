#pragma once
// Vortex rings with Gaussian cores (METHODS §7, Saffman's δ, not σ = δ/√2):
// ω = Γ/(π δ²) exp(−r²/δ²) e_θ summed over the rings, projected to be solenoidal, and the
// velocity from it (METHODS §5). Periodic box only.
#include <vector>

#include "core/Field.hpp"
#include "initial/InitialCondition.hpp"

namespace fieldkit {

class Spectral;

// ω of the rings at the cell centres, each ring seen through the minimum image of its centre;
// not projected (its discrete divergence is small but not round-off).
VectorField ringVorticity(const Grid& grid, const std::vector<VortexRingSpec>& rings);

// omega = P ω_rings (Spectral::project) less its mean, U = the mean-free velocity whose curl
// it is.
void ringFlow(const std::vector<VortexRingSpec>& rings, Spectral& spectral, VectorField& U,
              VectorField& omega);

} // namespace fieldkit
