#include "spectral/SpectralState.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/Error.hpp"
#include "core/Loop.hpp"
#include "spectral/Wisdom.hpp"

namespace fieldkit::detail {

SpectralState::SpectralState(const Grid& grid, FftPlanner planner,
                             const std::filesystem::path& wisdomFile)
    : n(grid.cells()), nxc(grid.cells(0) / 2 + 1), length(grid.length()) {
    if (!grid.fullyPeriodic())
        throw std::invalid_argument("Spectral: the grid must be periodic on every axis");
    if (!(grid.local() == grid.global()))
        throw std::invalid_argument("Spectral: the grid's local box must be the whole grid");
    realCount = grid.cellCount();
    modeCount = std::int64_t(nxc) * n[1] * n[2];
    scale = 1.0 / double(realCount);
    threads = omp_get_max_threads();
    axes[0] = axisWavenumbers(n[0], length[0], nxc);
    axes[1] = axisWavenumbers(n[1], length[1], n[1]);
    axes[2] = axisWavenumbers(n[2], length[2], n[2]);
    for (int a = 0; a < 3; ++a) decay[a].resize(axes[a].exact.size());

    real = fftw::allocateReal(std::size_t(realCount));
    for (auto& s : spec) s = fftw::allocateComplex(std::size_t(modeCount));

    fftw::initThreads();
    const int dims[3] = {n[2], n[1], n[0]}; // C order, x fastest: the Field layout
    const unsigned rigour = planner == FftPlanner::measure ? FFTW_MEASURE : FFTW_ESTIMATE;
    auto lock = fftw::plannerLock();
    std::optional<std::string> wisdom;
    if (!wisdomFile.empty()) wisdom = fftw::importWisdomFile(wisdomFile);
    fftw_plan_with_nthreads(threads);
    r2c.reset(fftw_plan_dft_r2c(3, dims, real.get(), fftw::raw(spec[0].get()),
                                rigour | FFTW_PRESERVE_INPUT));
    c2r.reset(fftw_plan_dft_c2r(3, dims, fftw::raw(spec[0].get()), real.get(),
                                rigour | FFTW_DESTROY_INPUT));
    if (!r2c || !c2r) throw RunError("Spectral: FFTW could not plan the transforms");
    if (!wisdomFile.empty()) fftw::exportWisdomFile(wisdomFile, wisdom);
}

void SpectralState::check(const Field<double>& f, int components, const char* what) const {
    bool sameLength = true;
    for (int a = 0; a < 3; ++a)
        sameLength = sameLength && std::abs(f.grid().length()[a] - length[a]) <= 1e-12 * length[a];
    const Box whole{{0, 0, 0}, {n[0] - 1, n[1] - 1, n[2] - 1}};
    if (f.components() != components || !(f.interior() == whole) || !sameLength)
        throw std::invalid_argument(std::string("Spectral: ") + what + " must have " +
                                    std::to_string(components) +
                                    " component(s) on the whole grid of this Spectral");
}

namespace {
// FFTW's new-array execute needs the alignment the plan was made with.
bool direct(const Field<double>& f, const double* p, double* planned) {
    return f.ghosts() == 0 &&
           fftw_alignment_of(const_cast<double*>(p)) == fftw_alignment_of(planned);
}
} // namespace

// Copies between the interior of component c and the dense staging array, a row of x at a
// time (no per-element index arithmetic or debug bound checks).
void SpectralState::stage(const Field<double>& f, int c, double* dense) const {
    const auto v = f.view();
    const int nx = n[0], ny = n[1];
    parallelFor(Box{{0, 0, 0}, {0, n[1] - 1, n[2] - 1}}, [&](int, int j, int k) {
        const double* row = &v(0, j, k, c);
        std::copy(row, row + nx, dense + (std::int64_t(k) * ny + j) * nx);
    });
}

void SpectralState::unstage(const double* dense, Field<double>& f, int c) const {
    const auto v = f.view();
    const int nx = n[0], ny = n[1];
    parallelFor(Box{{0, 0, 0}, {0, n[1] - 1, n[2] - 1}}, [&](int, int j, int k) {
        const double* row = dense + (std::int64_t(k) * ny + j) * nx;
        std::copy(row, row + nx, &v(0, j, k, c));
    });
}

void SpectralState::forward(const Field<double>& f, int c, Complex* out) {
    const double* src = f.component(c);
    if (!direct(f, src, real.get())) {
        stage(f, c, real.get());
        src = real.get();
    }
    // FFTW_PRESERVE_INPUT: the r2c plan only reads src.
    fftw_execute_dft_r2c(r2c.get(), const_cast<double*>(src), fftw::raw(out));
}

void SpectralState::inverse(Complex* in, Field<double>& f, int c) {
    double* dst = f.component(c);
    if (direct(f, dst, real.get())) {
        fftw_execute_dft_c2r(c2r.get(), fftw::raw(in), dst);
        return;
    }
    fftw_execute_dft_c2r(c2r.get(), fftw::raw(in), real.get());
    unstage(real.get(), f, c);
}

Complex* SpectralState::pressureSpectrum() {
    if (!pressureSpec) pressureSpec = fftw::allocateComplex(std::size_t(modeCount));
    return pressureSpec.get();
}

} // namespace fieldkit::detail
