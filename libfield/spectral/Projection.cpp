// Helmholtz projection with its pressure, and the Poisson solve (METHODS §3).
#include "spectral/SpectralState.hpp"

namespace fieldkit {

namespace {
using detail::Complex;
using detail::SpectralState;

// Projects the three spectra in place. pressure(m, g, w) receives g = (k·û)/|k|² of the
// pre-projection û and the mode's weight w (1/N, or 0 where the mode is zeroed).
template <class PressureSink>
void projectModes(SpectralState& s, Derivative d, PressureSink&& pressure) {
    Complex* ux = s.spec[0].get();
    Complex* uy = s.spec[1].get();
    Complex* uz = s.spec[2].get();
    const double *kx = s.k(0, d), *ky = s.k(1, d), *kz = s.k(2, d);
    const double *qx = s.keep(0), *qy = s.keep(1), *qz = s.keep(2);
    const double scale = s.scale;
    s.forEachMode([&](std::int64_t m, int i, int j, int k) {
        const double a = kx[i], b = ky[j], c = kz[k];
        const double k2 = a * a + b * b + c * c;
        // k = 0 (and for k', the checkerboard modes, all of which have w = 0) keeps û.
        const double inv = k2 > 0.0 ? 1.0 / k2 : 0.0;
        const double w = scale * qx[i] * qy[j] * qz[k];
        const Complex g = (a * ux[m] + b * uy[m] + c * uz[m]) * inv;
        pressure(m, g, w);
        ux[m] = w * (ux[m] - a * g);
        uy[m] = w * (uy[m] - b * g);
        uz[m] = w * (uz[m] - c * g);
    });
}
} // namespace

void Spectral::project(VectorField& u, Derivative d) {
    auto& s = *state_;
    s.check(u, 3, "u");
    for (int c = 0; c < 3; ++c) s.forward(u, c, s.spec[c].get());
    projectModes(s, d, [](std::int64_t, Complex, double) {});
    for (int c = 0; c < 3; ++c) s.inverse(s.spec[c].get(), u, c);
}

void Spectral::project(VectorField& u, ScalarField& pressure, double rho, double dt, Derivative d) {
    auto& s = *state_;
    s.check(u, 3, "u");
    s.check(pressure, 1, "pressure");
    Complex* p = s.pressureSpectrum();
    for (int c = 0; c < 3; ++c) s.forward(u, c, s.spec[c].get());
    // p̂ = −i ρ (k·û)/(Δt |k|²): u − (Δt/ρ) i k p̂ removes exactly k (k·û)/|k|².
    const double factor = -rho / dt;
    projectModes(
        s, d, [&](std::int64_t m, Complex g, double w) { p[m] = detail::timesI(factor * w, g); });
    for (int c = 0; c < 3; ++c) s.inverse(s.spec[c].get(), u, c);
    s.inverse(p, pressure, 0);
}

void Spectral::solvePoisson(const ScalarField& rhs, ScalarField& phi, Derivative d) {
    auto& s = *state_;
    s.check(rhs, 1, "rhs");
    s.check(phi, 1, "phi");
    Complex* f = s.spec[0].get();
    s.forward(rhs, 0, f);
    const double *kx = s.k(0, d), *ky = s.k(1, d), *kz = s.k(2, d);
    const double *qx = s.keep(0), *qy = s.keep(1), *qz = s.keep(2);
    const double scale = s.scale;
    s.forEachMode([&](std::int64_t m, int i, int j, int k) {
        const double k2 = kx[i] * kx[i] + ky[j] * ky[j] + kz[k] * kz[k];
        // −|k|² φ̂ = r̂; the k = 0 mode (mean) and Nyquist modes are set to zero.
        const double w = k2 > 0.0 ? -scale * qx[i] * qy[j] * qz[k] / k2 : 0.0;
        f[m] *= w;
    });
    s.inverse(f, phi, 0);
}

} // namespace fieldkit
