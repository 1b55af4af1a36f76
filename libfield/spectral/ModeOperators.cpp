// The spectral operators of METHODS §3 and §5 (derivatives, Biot-Savart, projection, Poisson,
// viscous decay, and vortex3d's filtered solves), each a pass over the rank's Fourier modes of
// SpectralState, the same for one rank and many. A mode's weight is the product of per-axis
// tables: `keep` (0 at an even axis's Nyquist index) for the derivatives, vortex3d's filter
// (keep × 2/3 rule × exp(−ν τ k_a²)) for its solves; either way times 1/N.
#include <array>
#include <cmath>
#include <cstdint>

#include "core/Loop.hpp"
#include "spectral/Spectral.hpp"
#include "spectral/SpectralState.hpp"

namespace fieldkit {

using detail::Complex;
using detail::SpectralState;
using detail::timesI;

namespace {

using AxisTables = std::array<const double*, 3>;
using Spectra = std::array<Complex*, 3>;

AxisTables keepTables(const SpectralState& s) { return {s.keep(0), s.keep(1), s.keep(2)}; }
Spectra spectra(std::array<fftw::Buffer<Complex>, 3>& b) {
    return {b[0].get(), b[1].get(), b[2].get()};
}

// filter[a][i] = keep (Nyquist) × 2/3 rule × exp(−ν τ k_a²); the product over axes is the
// mode's factor since exp(−ν τ |k|²) = Π_a exp(−ν τ k_a²).
AxisTables setFilter(SpectralState& s, const SpectralFilter& f) {
    for (int a = 0; a < 3; ++a) {
        const auto& k = s.axes[a].exact;
        s.filter[a].resize(k.size());
        for (std::size_t i = 0; i < k.size(); ++i) {
            const int m = signedMode(int(i), s.n[a]);
            const bool kept = !f.dealias || 3 * std::abs(m) < s.n[a];
            s.filter[a][i] =
                s.axes[a].keep[i] * (kept ? 1.0 : 0.0) * std::exp(-f.nu * f.tau * k[i] * k[i]);
        }
    }
    return {s.filter[0].data(), s.filter[1].data(), s.filter[2].data()};
}

// out = i k × in times the mode's weight; weight(a, b, c, w0) turns the mode's wavenumbers
// (a, b, c) and its normalised table product w0 into the weight. in may be out.
template <class Weight>
void curlModes(SpectralState& s, Derivative d, const AxisTables& q, Spectra in, Spectra out,
               Weight&& weight) {
    const double *kx = s.k(0, d), *ky = s.k(1, d), *kz = s.k(2, d);
    const double *qx = q[0], *qy = q[1], *qz = q[2];
    const Complex *ix = in[0], *iy = in[1], *iz = in[2];
    Complex *ox = out[0], *oy = out[1], *oz = out[2];
    const double scale = s.scale;
    s.forEachMode([&](std::int64_t m, int i, int j, int k) {
        const double a = kx[i], b = ky[j], c = kz[k];
        const double w = weight(a, b, c, scale * qx[i] * qy[j] * qz[k]);
        const Complex x = ix[m], y = iy[m], z = iz[m];
        ox[m] = timesI(w, b * z - c * y);
        oy[m] = timesI(w, c * x - a * z);
        oz[m] = timesI(w, a * y - b * x);
    });
}

// ψ̂ = ω̂/|k|² folded into the weight, û = i k × ψ̂; k = 0 gives the zero mean.
constexpr auto overK2 = [](double a, double b, double c, double w0) {
    const double k2 = a * a + b * b + c * c;
    return k2 > 0.0 ? w0 / k2 : 0.0;
};

// Projects the three spectra in place. pressure(m, g, w) receives g = (k·û)/|k|² of the
// pre-projection û and the mode's weight w (1/N × the tables, or 0 where the mode is zeroed).
template <class PressureSink>
void projectModes(SpectralState& s, Derivative d, const AxisTables& q, PressureSink&& pressure) {
    Complex *ux = s.spec[0].get(), *uy = s.spec[1].get(), *uz = s.spec[2].get();
    const double *kx = s.k(0, d), *ky = s.k(1, d), *kz = s.k(2, d);
    const double *qx = q[0], *qy = q[1], *qz = q[2];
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

// gradU from the spectra û in uhat: 8 inverses, ∂w/∂z = −∂u/∂x − ∂v/∂y (û is solenoidal).
void inverseGradient(SpectralState& s, GradientField& gradU) {
    s.check(gradU, 9, "gradU");
    const double* k[3] = {s.axes[0].exact.data(), s.axes[1].exact.data(), s.axes[2].exact.data()};
    Complex* out = s.scratch.get();
    for (int c = 0; c < 3; ++c)
        for (int e = 0; e < 3; ++e) {
            if (c == 2 && e == 2) break; // ∂w/∂z from the zero divergence below
            const Complex* in = s.uhat[c].get();
            const double* ke = k[e];
            s.forEachMode([&](std::int64_t m, int i, int j, int kk) {
                const int idx[3] = {i, j, kk};
                out[m] = timesI(ke[idx[e]], in[m]);
            });
            s.inverse(out, gradU, 3 * c + e);
        }
    const auto g = gradU.view();
    parallelFor(gradU.interior(),
                [&](int i, int j, int kk) { g(i, j, kk, 8) = -(g(i, j, kk, 0) + g(i, j, kk, 4)); });
}

} // namespace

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
    curlModes(s, d, keepTables(s), spectra(s.spec), spectra(s.spec),
              [](double, double, double, double w0) { return w0; });
    for (int c = 0; c < 3; ++c) s.inverse(s.spec[c].get(), omega, c);
}

void Spectral::velocityFromVorticity(const VectorField& omega, VectorField& u) {
    auto& s = *state_;
    s.check(omega, 3, "omega");
    s.check(u, 3, "u");
    for (int c = 0; c < 3; ++c) s.forward(omega, c, s.spec[c].get());
    curlModes(s, Derivative::spectral, keepTables(s), spectra(s.spec), spectra(s.spec), overK2);
    for (int c = 0; c < 3; ++c) s.inverse(s.spec[c].get(), u, c);
}

void Spectral::project(VectorField& u, Derivative d) {
    auto& s = *state_;
    s.check(u, 3, "u");
    for (int c = 0; c < 3; ++c) s.forward(u, c, s.spec[c].get());
    projectModes(s, d, keepTables(s), [](std::int64_t, Complex, double) {});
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
    projectModes(s, d, keepTables(s),
                 [&](std::int64_t m, Complex g, double w) { p[m] = timesI(factor * w, g); });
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

// Every mode times exp(−ν Δt |k|²) = Π_a exp(−ν Δt k_a²): per-axis tables, so the mode loop
// has no exp. The Nyquist mode is damped, not zeroed: this is a filter, not a derivative.
void Spectral::diffuse(Field<double>& f, double nu, double dt) {
    auto& s = *state_;
    s.check(f, f.components() == 1 ? 1 : 3, "the diffused field");
    for (int a = 0; a < 3; ++a) {
        const auto& k = s.axes[a].exact;
        for (std::size_t i = 0; i < k.size(); ++i) s.decay[a][i] = std::exp(-nu * dt * k[i] * k[i]);
    }
    const double scale = s.scale;
    const double *ex = s.decay[0].data(), *ey = s.decay[1].data(), *ez = s.decay[2].data();
    Complex* spec = s.spec[0].get();
    for (int c = 0; c < f.components(); ++c) {
        s.forward(f, c, spec);
        s.forEachMode(
            [&](std::int64_t m, int i, int j, int k) { spec[m] *= scale * ex[i] * ey[j] * ez[k]; });
        s.inverse(spec, f, c);
    }
}

void Spectral::velocityFromVorticity(const VectorField& omega, const SpectralFilter& filter,
                                     const Vec3& mean, VectorField& u, GradientField& gradU) {
    auto& s = *state_;
    s.check(omega, 3, "omega");
    s.check(u, 3, "u");
    s.allocateVelocitySpectra();
    const AxisTables q = setFilter(s, filter);
    for (int c = 0; c < 3; ++c) s.forward(omega, c, s.spec[c].get());
    // û into uhat, kept for the gradient
    curlModes(s, Derivative::spectral, q, spectra(s.spec), spectra(s.uhat), overK2);
    if (s.holdsMeanMode())
        for (int c = 0; c < 3; ++c) s.uhat[c][0] = Complex(mean[c], 0.0); // k = 0: the mean flow
    Complex* out = s.scratch.get();
    for (int c = 0; c < 3; ++c) { // each inverse gets a copy of û
        const Complex* in = s.uhat[c].get();
        s.forEachMode([&](std::int64_t m, int, int, int) { out[m] = in[m]; });
        s.inverse(out, u, c);
    }
    inverseGradient(s, gradU);
}

void Spectral::project(VectorField& f, const SpectralFilter& filter, const Vec3& mean) {
    auto& s = *state_;
    s.check(f, 3, "the projected field");
    const AxisTables q = setFilter(s, filter);
    for (int c = 0; c < 3; ++c) s.forward(f, c, s.spec[c].get());
    projectModes(s, Derivative::spectral, q, [](std::int64_t, Complex, double) {});
    for (int c = 0; c < 3; ++c) {
        if (s.holdsMeanMode()) s.spec[c][0] = Complex(mean[c], 0.0);
        s.inverse(s.spec[c].get(), f, c);
    }
}

void Spectral::velocityGradient(const VectorField& u, GradientField& gradU) {
    auto& s = *state_;
    s.check(u, 3, "u");
    s.allocateVelocitySpectra();
    const double scale = s.scale;
    const AxisTables keep = keepTables(s);
    for (int c = 0; c < 3; ++c) {
        Complex* h = s.uhat[c].get();
        s.forward(u, c, h);
        s.forEachMode([&](std::int64_t m, int i, int j, int k) {
            h[m] *= scale * keep[0][i] * keep[1][j] * keep[2][k];
        });
    }
    inverseGradient(s, gradU);
}

} // namespace fieldkit
