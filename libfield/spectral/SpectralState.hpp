#pragma once
// What a Spectral object owns: its FFTW plans and buffers, the wavenumber tables, and the two
// primitives every operator is built from (a transform of one field component, and a parallel
// loop over the Fourier modes). Private to libfield/spectral.
#include <array>
#include <cstdint>
#include <vector>

#include "core/Field.hpp"
#include "spectral/Fftw.hpp"
#include "spectral/Spectral.hpp"
#include "spectral/Wavenumbers.hpp"

namespace fieldkit::detail {

using fftw::Complex;

// i a z, written out: a Complex * Complex product would go through the slow NaN-safe path.
inline Complex timesI(double a, Complex z) { return {-a * z.imag(), a * z.real()}; }

struct SpectralState {
    Index3 n{1, 1, 1};
    int nxc = 1;                // x extent of the half-complex array, nx/2 + 1
    std::int64_t realCount = 0; // nx ny nz
    std::int64_t modeCount = 0; // nxc ny nz
    double scale = 1.0;         // 1/N, folded into the spectral-space loops
    int threads = 1;
    Vec3 length = Vec3::Ones();
    std::array<AxisWavenumbers, 3> axes;
    std::array<std::vector<double>, 3> decay; // per-axis viscous factors, refilled per call

    fftw::Buffer<double> real;                 // staging for fields with ghosts or misaligned
    std::array<fftw::Buffer<Complex>, 3> spec; // one spectrum per vector component
    fftw::Buffer<Complex> pressureSpec;        // allocated by the first pressure projection
    fftw::Plan r2c, c2r;

    SpectralState(const Grid& grid, FftPlanner planner, const std::filesystem::path& wisdomFile);

    // The wavenumber table of an axis for a derivative: exact k or k'.
    const double* k(int axis, Derivative d) const {
        return d == Derivative::spectral ? axes[axis].exact.data() : axes[axis].modified.data();
    }
    const double* keep(int axis) const { return axes[axis].keep.data(); }

    // Throws std::invalid_argument unless f has `components` components over the whole grid.
    void check(const Field<double>& f, int components, const char* what) const;
    // Unnormalised transforms of component c. forward() leaves f unchanged; inverse()
    // overwrites `in` (FFTW's c2r destroys its input) and writes the interior of f only.
    void forward(const Field<double>& f, int c, Complex* out);
    void inverse(Complex* in, Field<double>& f, int c);
    Complex* pressureSpectrum();
    // Interior of component c to and from a dense (nz, ny, nx) array.
    void stage(const Field<double>& f, int c, double* dense) const;
    void unstage(const double* dense, Field<double>& f, int c) const;

    // f(m, i, j, k) for every mode, m = (k ny + j) nxc + i; (k, j) rows shared among threads.
    template <class F>
    void forEachMode(F&& f) const {
        const int ny = n[1];
        const std::int64_t rows = std::int64_t(n[2]) * ny;
        const int nx = nxc;
#pragma omp parallel for schedule(static) num_threads(threads)
        for (std::int64_t r = 0; r < rows; ++r) {
            const int k = int(r / ny);
            const int j = int(r % ny);
            const std::int64_t base = r * nx;
            for (int i = 0; i < nx; ++i) f(base + i, i, j, k);
        }
    }
};

} // namespace fieldkit::detail
