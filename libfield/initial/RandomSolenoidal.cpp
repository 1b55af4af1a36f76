#include "initial/RandomSolenoidal.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include "core/Error.hpp"
#include "core/Loop.hpp"
#include "diagnostics/Diagnostics.hpp"
#include "spectral/Spectral.hpp"

namespace fieldkit {

double randomSolenoidalPeak(const InitialCondition& ic, const Grid& grid) {
    return 2 * std::numbers::pi * ic.k0 / grid.length().maxCoeff();
}

VectorField randomSolenoidalVelocity(const InitialCondition& ic, Spectral& spectral) {
    const Grid& g = spectral.grid();
    const bool planar = g.cells(2) == 1;
    // White noise in a fixed serial order, so the field depends on the seed alone.
    VectorField potential(g, 3, 0, "A");
    std::mt19937_64 rng(ic.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (int c = planar ? 2 : 0; c < 3; ++c)
        loopSerial(g.global(), [&](int i, int j, int k) { potential(i, j, k, c) = normal(rng); });
    // |Â|² ∝ exp(−2a k²); the curl adds k², the shell k^(d−1): E ∝ k^(d+1) exp(−2a k²), whose
    // maximum is at k² = (d + 1)/(4a).
    const double k0 = randomSolenoidalPeak(ic, g);
    const double a = (planar ? 3.0 : 4.0) / (4 * k0 * k0);
    spectral.diffuse(potential, a, 1.0);
    VectorField U(g, 3, 0, "U");
    spectral.curl(potential, U);
    const double energy = gridKineticEnergy(U, nullptr, 1.0);
    if (!(energy > 0))
        throw InputError("randomSolenoidal: the grid holds no mode of the spectrum (k0 = " +
                         std::to_string(ic.k0) + "); expected a finer grid or a larger k0");
    const double scale = std::sqrt(ic.energy / energy);
    for (std::int64_t n = 0; n < U.size(); ++n) U.data()[n] *= scale;
    return U;
}

} // namespace fieldkit
