// The vortex3d velocity solves on libfield's FFTW state (plans, wisdom file, wavenumbers).
#include "vortex/VortexSpectral.hpp"

#include <cmath>

#include "core/Loop.hpp"
#include "spectral/SpectralState.hpp"
#include "vortex/VortexSpectralSlabs.hpp"

namespace fieldkit::vortex {

using detail::Complex;
using detail::timesI;

struct VortexSpectral::State {
    detail::SpectralState fft;
    std::array<fftw::Buffer<Complex>, 3> uhat; // û, kept while its inverses are taken
    fftw::Buffer<Complex> scratch;             // one inverse's input (c2r destroys it)
    std::array<std::vector<double>, 3> weight; // per-axis filter factors

    State(const Grid& g, FftPlanner planner, const std::filesystem::path& wisdom)
        : fft(g, planner, wisdom) {
        for (auto& b : uhat) b = fftw::allocateComplex(std::size_t(fft.modeCount));
        scratch = fftw::allocateComplex(std::size_t(fft.modeCount));
        for (int a = 0; a < 3; ++a) weight[a].resize(fft.axes[a].exact.size());
    }

    // weight[a][i] = keep (Nyquist) × 2/3 rule × exp(−ν τ k_a²); the product over axes is the
    // mode's factor since exp(−ν τ |k|²) = Π_a exp(−ν τ k_a²).
    void setFilter(const SpectralFilter& f) {
        for (int a = 0; a < 3; ++a) {
            const int n = fft.n[a];
            const auto& k = fft.axes[a].exact;
            for (std::size_t i = 0; i < k.size(); ++i) {
                const int m = signedMode(int(i), n);
                const bool kept = !f.dealias || 3 * std::abs(m) < n;
                weight[a][i] = fft.axes[a].keep[i] * (kept ? 1.0 : 0.0) *
                               std::exp(-f.nu * f.tau * k[i] * k[i]);
            }
        }
    }
};

VortexSpectral::VortexSpectral(const Grid& grid, FftPlanner planner,
                               const std::filesystem::path& wisdomFile)
    : grid_(grid), state_(std::make_unique<State>(grid, planner, wisdomFile)) {}

VortexSpectral::VortexSpectral(const parallel::SlabDecomposition& slabs,
                               const parallel::Communicator& comm, FftPlanner planner,
                               const std::filesystem::path& wisdomFile)
    : grid_(slabs.localGrid()) {
    if (comm.isParallel())
        slabs_ = std::make_unique<Slabs>(slabs, comm, planner, wisdomFile);
    else
        state_ = std::make_unique<State>(grid_, planner, wisdomFile);
}

VortexSpectral::~VortexSpectral() = default;

const parallel::SlabDecomposition* VortexSpectral::slabs() const {
    return slabs_ ? &slabs_->slabs : nullptr;
}
const parallel::Communicator* VortexSpectral::communicator() const {
    return slabs_ ? &slabs_->comm : nullptr;
}

void VortexSpectral::velocityFromVorticity(const VectorField& omega, const SpectralFilter& filter,
                                           const Vec3& mean, VectorField& u, GradientField& gradU) {
    if (slabs_) return velocityFromVorticityOnSlabs(omega, filter, mean, u, gradU);
    State& s = *state_;
    auto& fft = s.fft;
    fft.check(omega, 3, "omega");
    fft.check(u, 3, "u");
    s.setFilter(filter);
    for (int c = 0; c < 3; ++c) fft.forward(omega, c, fft.spec[c].get());
    Complex *wx = fft.spec[0].get(), *wy = fft.spec[1].get(), *wz = fft.spec[2].get();
    Complex *ux = s.uhat[0].get(), *uy = s.uhat[1].get(), *uz = s.uhat[2].get();
    const Derivative d = Derivative::spectral;
    const double *kx = fft.k(0, d), *ky = fft.k(1, d), *kz = fft.k(2, d);
    const double *fx = s.weight[0].data(), *fy = s.weight[1].data(), *fz = s.weight[2].data();
    const double scale = fft.scale;
    fft.forEachMode([&](std::int64_t m, int i, int j, int k) {
        const double a = kx[i], b = ky[j], c = kz[k];
        const double k2 = a * a + b * b + c * c;
        // ψ̂ = filter(ω̂)/|k|², û = i k × ψ̂ (the curl removes ω̂'s gradient part by itself)
        const double w = k2 > 0.0 ? scale * fx[i] * fy[j] * fz[k] / k2 : 0.0;
        const Complex x = wx[m], y = wy[m], z = wz[m];
        ux[m] = timesI(w, b * z - c * y);
        uy[m] = timesI(w, c * x - a * z);
        uz[m] = timesI(w, a * y - b * x);
    });
    for (int c = 0; c < 3; ++c) s.uhat[c][0] = Complex(mean[c], 0.0); // k = 0: the mean flow
    Complex* out = s.scratch.get();
    for (int c = 0; c < 3; ++c) {
        const Complex* in = s.uhat[c].get();
        fft.forEachMode([&](std::int64_t m, int, int, int) { out[m] = in[m]; });
        fft.inverse(out, u, c);
    }
    inverseGradient(gradU);
}

void VortexSpectral::project(VectorField& f, const SpectralFilter& filter, const Vec3& mean) {
    if (slabs_) return projectOnSlabs(f, filter, mean);
    State& s = *state_;
    auto& fft = s.fft;
    fft.check(f, 3, "the projected field");
    s.setFilter(filter);
    for (int c = 0; c < 3; ++c) fft.forward(f, c, fft.spec[c].get());
    Complex *ux = fft.spec[0].get(), *uy = fft.spec[1].get(), *uz = fft.spec[2].get();
    const Derivative d = Derivative::spectral;
    const double *kx = fft.k(0, d), *ky = fft.k(1, d), *kz = fft.k(2, d);
    const double *fx = s.weight[0].data(), *fy = s.weight[1].data(), *fz = s.weight[2].data();
    const double scale = fft.scale;
    fft.forEachMode([&](std::int64_t m, int i, int j, int k) {
        const double a = kx[i], b = ky[j], c = kz[k];
        const double k2 = a * a + b * b + c * c;
        const double inv = k2 > 0.0 ? 1.0 / k2 : 0.0;
        const double w = scale * fx[i] * fy[j] * fz[k];
        const Complex g = (a * ux[m] + b * uy[m] + c * uz[m]) * inv;
        ux[m] = w * (ux[m] - a * g);
        uy[m] = w * (uy[m] - b * g);
        uz[m] = w * (uz[m] - c * g);
    });
    for (int c = 0; c < 3; ++c) {
        fft.spec[c][0] = Complex(mean[c], 0.0);
        fft.inverse(fft.spec[c].get(), f, c);
    }
}

void VortexSpectral::gradient(const VectorField& u, GradientField& gradU) {
    if (slabs_) return gradientOnSlabs(u, gradU);
    State& s = *state_;
    auto& fft = s.fft;
    fft.check(u, 3, "u");
    const double scale = fft.scale;
    for (int c = 0; c < 3; ++c) {
        Complex* h = s.uhat[c].get();
        fft.forward(u, c, h);
        const double* keep[3] = {fft.keep(0), fft.keep(1), fft.keep(2)};
        fft.forEachMode([&](std::int64_t m, int i, int j, int k) {
            h[m] *= scale * keep[0][i] * keep[1][j] * keep[2][k];
        });
    }
    inverseGradient(gradU);
}

void VortexSpectral::inverseGradient(GradientField& gradU) {
    State& s = *state_;
    auto& fft = s.fft;
    if (gradU.components() != 9 || !(gradU.interior() == gradU.grid().global()))
        throw std::invalid_argument("VortexSpectral: gradU must have 9 components on the grid");
    const Derivative d = Derivative::spectral;
    const double* k[3] = {fft.k(0, d), fft.k(1, d), fft.k(2, d)};
    Complex* out = s.scratch.get();
    for (int c = 0; c < 3; ++c)
        for (int e = 0; e < 3; ++e) {
            if (c == 2 && e == 2) break; // ∂w/∂z from the zero divergence below
            const Complex* in = s.uhat[c].get();
            const double* ke = k[e];
            fft.forEachMode([&](std::int64_t m, int i, int j, int kk) {
                const int idx[3] = {i, j, kk};
                out[m] = timesI(ke[idx[e]], in[m]);
            });
            fft.inverse(out, gradU, 3 * c + e);
        }
    const double* dudx = gradU.component(0);
    const double* dvdy = gradU.component(4);
    double* dwdz = gradU.component(8);
    const std::int64_t n = gradU.componentSize();
#pragma omp parallel for schedule(static)
    for (std::int64_t q = 0; q < n; ++q) dwdz[q] = -(dudx[q] + dvdy[q]);
}

void vorticityFromGradient(const GradientField& gradU, VectorField& omega) {
    const auto g = gradU.view();
    const auto w = omega.view();
    parallelFor(omega.interior(), [&](int i, int j, int k) {
        w(i, j, k, 0) = g(i, j, k, 7) - g(i, j, k, 5); // ∂w/∂y − ∂v/∂z
        w(i, j, k, 1) = g(i, j, k, 2) - g(i, j, k, 6); // ∂u/∂z − ∂w/∂x
        w(i, j, k, 2) = g(i, j, k, 3) - g(i, j, k, 1); // ∂v/∂x − ∂u/∂y
    });
}

} // namespace fieldkit::vortex
