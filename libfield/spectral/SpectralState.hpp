#pragma once
// What a Spectral object owns: its FFTW plans and buffers, the wavenumber tables, and the two
// primitives every operator is built from (a transform of one field component, and a parallel
// loop over the rank's Fourier modes). One state for one rank and many: serially FFTW's r2c
// and c2r of the whole grid; with -parallel FFTW-MPI's of the z-slabs, the rank holding the
// modes of its own z-planes (not transposed: FFTW_MPI_TRANSPOSED_OUT would save two
// all-to-alls per pair of transforms, kept for when it is measured). Private to
// libfield/spectral.
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/Field.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "spectral/Fftw.hpp"
#include "spectral/Spectral.hpp"
#include "spectral/Wavenumbers.hpp"

namespace fieldkit::detail {

using fftw::Complex;

// i a z, written out: a Complex * Complex product would go through the slow NaN-safe path.
inline Complex timesI(double a, Complex z) { return {-a * z.imag(), a * z.real()}; }

struct SpectralState {
    parallel::SlabDecomposition slabs;
    parallel::Communicator comm;
    Index3 n{1, 1, 1};
    int nxc = 1;                // x extent of the half-complex array, nx/2 + 1
    int planes = 1, z0 = 0;     // the rank's z-planes (serially all of them)
    std::int64_t modeCount = 0; // complex values per spectrum (FFTW-MPI's scratch included)
    double scale = 1.0;         // 1/N, folded into the spectral-space loops
    int threads = 1;
    Vec3 length = Vec3::Ones();
    Box slab; // the rank's cells
    // Bytes one FFTW-MPI transform sends to other ranks: its 3D r2c without TRANSPOSED_OUT
    // transposes twice, from z-slabs to y-slabs (keeping the rows of its own y block) and back.
    std::uint64_t transposeBytes = 0;
    std::array<AxisWavenumbers, 3> axes;
    std::array<std::vector<double>, 3> decay;  // per-axis viscous factors, refilled per call
    std::array<std::vector<double>, 3> filter; // per-axis filter factors, refilled per call

    // Serially the staging array of fields with ghosts or misaligned; with -parallel
    // FFTW-MPI's padded in-place layout (planes, ny, 2 nxc).
    fftw::Buffer<double> real;
    std::array<fftw::Buffer<Complex>, 3> spec; // one spectrum per vector component
    fftw::Buffer<Complex> pressureSpec;        // allocated by the first pressure projection
    std::array<fftw::Buffer<Complex>, 3> uhat; // û kept while its gradient is taken, and ...
    fftw::Buffer<Complex> scratch;             // ... one inverse's input: the first filtered solve
    fftw::Plan r2c, c2r;

    // Collective with -parallel. Plans with FFTW_MEASURE or FFTW_ESTIMATE on
    // omp_get_max_threads() threads, importing and exporting the wisdom file (rank 0 reads and
    // writes it, FFTW-MPI broadcasts it before planning and gathers it after).
    SpectralState(const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm,
                  FftPlanner planner, const std::filesystem::path& wisdomFile);

    bool distributed() const { return comm.isParallel(); }
    // The k = 0 mode is on the first slab.
    bool holdsMeanMode() const { return z0 == 0; }
    // The wavenumber table of an axis for a derivative: exact k or k'.
    const double* k(int axis, Derivative d) const {
        return d == Derivative::spectral ? axes[axis].exact.data() : axes[axis].modified.data();
    }
    const double* keep(int axis) const { return axes[axis].keep.data(); }

    // Throws std::invalid_argument unless f has `components` components on the rank's cells.
    void check(const Field<double>& f, int components, const char* what) const;
    // Unnormalised transforms of component c. forward() leaves f unchanged; inverse()
    // overwrites `in` (FFTW's c2r destroys its input) and writes the interior of f only.
    void forward(const Field<double>& f, int c, Complex* out);
    void inverse(Complex* in, Field<double>& f, int c);
    Complex* pressureSpectrum();
    void allocateVelocitySpectra(); // uhat and scratch, once

    // f(m, i, j, k) for every mode of the rank, m = ((k − z0) ny + j) nxc + i, k global;
    // (k, j) rows shared among threads.
    template <class F>
    void forEachMode(F&& f) const {
        const int ny = n[1];
        const std::int64_t rows = std::int64_t(planes) * ny;
        const int nx = nxc;
        const int first = z0;
#pragma omp parallel for schedule(static) num_threads(threads)
        for (std::int64_t r = 0; r < rows; ++r) {
            const int k = first + int(r / ny);
            const int j = int(r % ny);
            const std::int64_t base = r * nx;
            for (int i = 0; i < nx; ++i) f(base + i, i, j, k);
        }
    }

private:
    void planWholeGrid(unsigned rigour, const std::filesystem::path& wisdomFile);
    void planSlabs(unsigned rigour, const std::filesystem::path& wisdomFile);
    // Interior of component c to and from a dense (nz, ny, nx) array (the whole grid).
    void stage(const Field<double>& f, int c, double* dense) const;
    void unstage(const double* dense, Field<double>& f, int c) const;
};

} // namespace fieldkit::detail
