// First derivatives (∂ → i k, or i k' for central differences) and the Biot-Savart inversion of
// METHODS §5. Every mode with a Nyquist index is zeroed (weight w = 0).
#include "spectral/SpectralState.hpp"

namespace fieldkit {

using detail::Complex;
using detail::timesI;

void Spectral::gradient(const ScalarField& phi, VectorField& grad, Derivative d) {
    auto& s = *state_;
    s.check(phi, 1, "phi");
    s.check(grad, 3, "grad");
    Complex *gx = s.spec[0].get(), *gy = s.spec[1].get(), *gz = s.spec[2].get();
    s.forward(phi, 0, gx);
    const double *kx = s.k(0, d), *ky = s.k(1, d), *kz = s.k(2, d);
    const double *qx = s.keep(0), *qy = s.keep(1), *qz = s.keep(2);
    const double scale = s.scale;
    s.forEachMode([&](std::int64_t m, int i, int j, int k) {
        const Complex f = (scale * qx[i] * qy[j] * qz[k]) * gx[m];
        gx[m] = timesI(kx[i], f);
        gy[m] = timesI(ky[j], f);
        gz[m] = timesI(kz[k], f);
    });
    for (int c = 0; c < 3; ++c) s.inverse(s.spec[c].get(), grad, c);
}

void Spectral::divergence(const VectorField& u, ScalarField& div, Derivative d) {
    auto& s = *state_;
    s.check(u, 3, "u");
    s.check(div, 1, "div");
    for (int c = 0; c < 3; ++c) s.forward(u, c, s.spec[c].get());
    Complex *ux = s.spec[0].get(), *uy = s.spec[1].get(), *uz = s.spec[2].get();
    const double *kx = s.k(0, d), *ky = s.k(1, d), *kz = s.k(2, d);
    const double *qx = s.keep(0), *qy = s.keep(1), *qz = s.keep(2);
    const double scale = s.scale;
    s.forEachMode([&](std::int64_t m, int i, int j, int k) {
        const double w = scale * qx[i] * qy[j] * qz[k];
        ux[m] = timesI(w, kx[i] * ux[m] + ky[j] * uy[m] + kz[k] * uz[m]);
    });
    s.inverse(ux, div, 0);
}

void Spectral::curl(const VectorField& u, VectorField& omega, Derivative d) {
    auto& s = *state_;
    s.check(u, 3, "u");
    s.check(omega, 3, "omega");
    for (int c = 0; c < 3; ++c) s.forward(u, c, s.spec[c].get());
    Complex *ux = s.spec[0].get(), *uy = s.spec[1].get(), *uz = s.spec[2].get();
    const double *kx = s.k(0, d), *ky = s.k(1, d), *kz = s.k(2, d);
    const double *qx = s.keep(0), *qy = s.keep(1), *qz = s.keep(2);
    const double scale = s.scale;
    s.forEachMode([&](std::int64_t m, int i, int j, int k) {
        const double w = scale * qx[i] * qy[j] * qz[k];
        const double a = kx[i], b = ky[j], c = kz[k];
        const Complex x = ux[m], y = uy[m], z = uz[m];
        ux[m] = timesI(w, b * z - c * y);
        uy[m] = timesI(w, c * x - a * z);
        uz[m] = timesI(w, a * y - b * x);
    });
    for (int c = 0; c < 3; ++c) s.inverse(s.spec[c].get(), omega, c);
}

void Spectral::velocityFromVorticity(const VectorField& omega, VectorField& u) {
    auto& s = *state_;
    s.check(omega, 3, "omega");
    s.check(u, 3, "u");
    for (int c = 0; c < 3; ++c) s.forward(omega, c, s.spec[c].get());
    Complex *wx = s.spec[0].get(), *wy = s.spec[1].get(), *wz = s.spec[2].get();
    const Derivative d = Derivative::spectral;
    const double *kx = s.k(0, d), *ky = s.k(1, d), *kz = s.k(2, d);
    const double *qx = s.keep(0), *qy = s.keep(1), *qz = s.keep(2);
    const double scale = s.scale;
    s.forEachMode([&](std::int64_t m, int i, int j, int k) {
        const double a = kx[i], b = ky[j], c = kz[k];
        const double k2 = a * a + b * b + c * c;
        // ψ̂ = ω̂/|k|² folded into the weight; k = 0 gives the zero mean.
        const double w = k2 > 0.0 ? scale * qx[i] * qy[j] * qz[k] / k2 : 0.0;
        const Complex x = wx[m], y = wy[m], z = wz[m];
        wx[m] = timesI(w, b * z - c * y);
        wy[m] = timesI(w, c * x - a * z);
        wz[m] = timesI(w, a * y - b * x);
    });
    for (int c = 0; c < 3; ++c) s.inverse(s.spec[c].get(), u, c);
}

} // namespace fieldkit
