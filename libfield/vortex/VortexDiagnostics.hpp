#pragma once
// What vortex3d reports besides METHODS §6: −dE/dt from the energy history, the |ω|-weighted
// centroid followed continuously across periodic faces, and the two step limits.
#include <optional>
#include <vector>

#include "core/Field.hpp"
#include "core/Vec3.hpp"
#include "diagnostics/EnergyRate.hpp"
#include "parallel/Communicator.hpp"
#include "spectral/Spectral.hpp"

namespace fieldkit::vortex {

using EnergyRate = fieldkit::EnergyRate; // libfield/diagnostics/EnergyRate.hpp

// The |ω|-weighted centroid c = Σ|ω_i| x_i / Σ|ω_i| with separations x_i − c taken as minimum
// images about c itself (fixed-point iteration from the previous centroid, or at first from
// the circular mean per axis), so c moves continuously out of the box with the vortex.
class CentroidTracker {
public:
    // Collective on the slabs of a parallel run (each sum over the rank's slab, then summed
    // over the ranks).
    Vec3 update(const VectorField& omega,
                const parallel::Communicator& comm = parallel::Communicator::serial());
    std::optional<Vec3> last() const { return last_; }
    void restore(const Vec3& c) { last_ = c; }

private:
    std::optional<Vec3> last_;
};

struct StepLimits {
    double maxSpeedOverDx = 0; // max_i max_a |u_a| / dx_a: Courant number = Δt × this
    double maxGradient = 0; // ‖∇u‖∞ = max_i max_r Σ_c |∂u_r/∂x_c| (the row-sum norm)
};
// Collective on slabs: the maxima over every rank.
StepLimits stepLimits(const VectorField& U, const GradientField& gradU,
                      const parallel::Communicator& comm = parallel::Communicator::serial());

} // namespace fieldkit::vortex
