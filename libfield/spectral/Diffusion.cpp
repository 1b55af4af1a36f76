// The exact viscous step of a periodic field: every mode times exp(−ν |k|² Δt).
#include <cmath>

#include "spectral/SpectralState.hpp"

namespace fieldkit {

namespace {
using detail::Complex;
using detail::SpectralState;

// exp(−ν Δt |k|²) = Π_a exp(−ν Δt k_a²): per-axis tables, so the mode loop has no exp.
// The Nyquist mode is damped, not zeroed: this is a filter, not a derivative.
void diffuseComponent(SpectralState& s, Field<double>& f, int c, double nu, double dt) {
    for (int a = 0; a < 3; ++a) {
        const auto& k = s.axes[a].exact;
        for (std::size_t i = 0; i < k.size(); ++i) s.decay[a][i] = std::exp(-nu * dt * k[i] * k[i]);
    }
    const double scale = s.scale;
    const double *ex = s.decay[0].data(), *ey = s.decay[1].data(), *ez = s.decay[2].data();
    Complex* spec = s.spec[0].get();
    s.forward(f, c, spec);
    s.forEachMode(
        [&](std::int64_t m, int i, int j, int k) { spec[m] *= scale * ex[i] * ey[j] * ez[k]; });
    s.inverse(spec, f, c);
}
} // namespace

void Spectral::diffuse(Field<double>& f, double nu, double dt) {
    state_->check(f, f.components() == 1 ? 1 : 3, "the diffused field");
    for (int c = 0; c < f.components(); ++c) diffuseComponent(*state_, f, c, nu, dt);
}

} // namespace fieldkit
