// VortexSpectral on the slabs of a parallel run: the loops of VortexSpectral.cpp over the
// rank's modes, the transforms FFTW-MPI's (DistributedSpectral::forward and inverse).
#include <cmath>
#include <stdexcept>

#include "spectral/SpectralState.hpp" // timesI
#include "vortex/VortexSpectralSlabs.hpp"

namespace fieldkit::vortex {

using detail::timesI;
using fftw::Complex;

VortexSpectral::Slabs::Slabs(const parallel::SlabDecomposition& s, const parallel::Communicator& c,
                             FftPlanner planner, const std::filesystem::path& wisdom)
    : slabs(s), comm(c), fft(s, c, planner, wisdom) {
    const Grid& g = s.localGrid();
    n = g.cells();
    nxc = n[0] / 2 + 1;
    planes = s.planes(c.rank());
    z0 = s.z0(c.rank());
    scale = 1.0 / double(g.cellCount());
    axes = {axisWavenumbers(n[0], g.length()[0], nxc), axisWavenumbers(n[1], g.length()[1], n[1]),
            axisWavenumbers(n[2], g.length()[2], n[2])};
    const std::size_t size = std::size_t(fft.modeBufferSize());
    for (auto& b : spec) b = fftw::allocateComplex(size);
    for (auto& b : uhat) b = fftw::allocateComplex(size);
    scratch = fftw::allocateComplex(size);
    for (int a = 0; a < 3; ++a) weight[a].resize(axes[a].exact.size());
}

// As State::setFilter: keep (Nyquist) × 2/3 rule × exp(−ν τ k_a²) per axis.
void VortexSpectral::Slabs::setFilter(const SpectralFilter& f) {
    for (int a = 0; a < 3; ++a) {
        const auto& k = axes[a].exact;
        for (std::size_t i = 0; i < k.size(); ++i) {
            const int m = signedMode(int(i), n[a]);
            const bool kept = !f.dealias || 3 * std::abs(m) < n[a];
            weight[a][i] =
                axes[a].keep[i] * (kept ? 1.0 : 0.0) * std::exp(-f.nu * f.tau * k[i] * k[i]);
        }
    }
}

namespace {

void requireSlab(const Field<double>& f, int components, const char* what) {
    if (f.components() != components || !(f.interior() == f.grid().local()))
        throw std::invalid_argument(std::string("VortexSpectral: ") + what + " must have " +
                                    std::to_string(components) + " components on the slab");
}

} // namespace

void VortexSpectral::velocityFromVorticityOnSlabs(const VectorField& omega,
                                                  const SpectralFilter& filter, const Vec3& mean,
                                                  VectorField& u, GradientField& gradU) {
    Slabs& s = *slabs_;
    requireSlab(omega, 3, "omega");
    requireSlab(u, 3, "u");
    s.setFilter(filter);
    for (int c = 0; c < 3; ++c) s.fft.forward(omega, c, s.spec[c].get());
    Complex *wx = s.spec[0].get(), *wy = s.spec[1].get(), *wz = s.spec[2].get();
    Complex *ux = s.uhat[0].get(), *uy = s.uhat[1].get(), *uz = s.uhat[2].get();
    const double *kx = s.axes[0].exact.data(), *ky = s.axes[1].exact.data(),
                 *kz = s.axes[2].exact.data();
    const double *fx = s.weight[0].data(), *fy = s.weight[1].data(), *fz = s.weight[2].data();
    const double scale = s.scale;
    s.forEachMode([&](std::int64_t m, int i, int j, int k) {
        const double a = kx[i], b = ky[j], c = kz[k];
        const double k2 = a * a + b * b + c * c;
        const double w = k2 > 0.0 ? scale * fx[i] * fy[j] * fz[k] / k2 : 0.0;
        const Complex x = wx[m], y = wy[m], z = wz[m];
        ux[m] = timesI(w, b * z - c * y);
        uy[m] = timesI(w, c * x - a * z);
        uz[m] = timesI(w, a * y - b * x);
    });
    if (s.z0 == 0)
        for (int c = 0; c < 3; ++c) s.uhat[c][0] = Complex(mean[c], 0.0);
    Complex* out = s.scratch.get();
    for (int c = 0; c < 3; ++c) {
        const Complex* in = s.uhat[c].get();
        s.forEachMode([&](std::int64_t m, int, int, int) { out[m] = in[m]; });
        s.fft.inverse(out, u, c);
    }
    inverseGradientOnSlabs(gradU);
}

void VortexSpectral::projectOnSlabs(VectorField& f, const SpectralFilter& filter,
                                    const Vec3& mean) {
    Slabs& s = *slabs_;
    requireSlab(f, 3, "the projected field");
    s.setFilter(filter);
    for (int c = 0; c < 3; ++c) s.fft.forward(f, c, s.spec[c].get());
    Complex *ux = s.spec[0].get(), *uy = s.spec[1].get(), *uz = s.spec[2].get();
    const double *kx = s.axes[0].exact.data(), *ky = s.axes[1].exact.data(),
                 *kz = s.axes[2].exact.data();
    const double *fx = s.weight[0].data(), *fy = s.weight[1].data(), *fz = s.weight[2].data();
    const double scale = s.scale;
    s.forEachMode([&](std::int64_t m, int i, int j, int k) {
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
        if (s.z0 == 0) s.spec[c][0] = Complex(mean[c], 0.0);
        s.fft.inverse(s.spec[c].get(), f, c);
    }
}

void VortexSpectral::gradientOnSlabs(const VectorField& u, GradientField& gradU) {
    Slabs& s = *slabs_;
    requireSlab(u, 3, "u");
    const double scale = s.scale;
    const double* keep[3] = {s.axes[0].keep.data(), s.axes[1].keep.data(), s.axes[2].keep.data()};
    for (int c = 0; c < 3; ++c) {
        Complex* h = s.uhat[c].get();
        s.fft.forward(u, c, h);
        s.forEachMode([&](std::int64_t m, int i, int j, int k) {
            h[m] *= scale * keep[0][i] * keep[1][j] * keep[2][k];
        });
    }
    inverseGradientOnSlabs(gradU);
}

void VortexSpectral::inverseGradientOnSlabs(GradientField& gradU) {
    Slabs& s = *slabs_;
    requireSlab(gradU, 9, "gradU");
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
            s.fft.inverse(out, gradU, 3 * c + e);
        }
    const auto g = gradU.view();
    const Box in = gradU.interior();
    for (int kk = in.lo[2]; kk <= in.hi[2]; ++kk)
        for (int j = in.lo[1]; j <= in.hi[1]; ++j)
            for (int i = in.lo[0]; i <= in.hi[0]; ++i)
                g(i, j, kk, 8) = -(g(i, j, kk, 0) + g(i, j, kk, 4));
}

} // namespace fieldkit::vortex
