#include "spectral/SpectralState.hpp"

#include <fftw3-mpi.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/Error.hpp"
#include "core/Loop.hpp"
#include "parallel/OnRoot.hpp"
#include "parallel/Traffic.hpp"
#include "spectral/Wisdom.hpp"

namespace fieldkit::detail {

SpectralState::SpectralState(const parallel::SlabDecomposition& slabs_,
                             const parallel::Communicator& comm_, FftPlanner planner,
                             const std::filesystem::path& wisdomFile)
    : slabs(slabs_), comm(comm_) {
    const Grid& grid = slabs.localGrid();
    if (!grid.fullyPeriodic())
        throw std::invalid_argument("Spectral: the grid must be periodic on every axis");
    if (!comm.isParallel() && !(grid.local() == grid.global()))
        throw std::invalid_argument("Spectral: the grid's local box must be the whole grid");
    n = grid.cells();
    nxc = n[0] / 2 + 1;
    length = grid.length();
    slab = grid.local();
    planes = slab.size(2);
    z0 = slab.lo[2];
    scale = 1.0 / double(grid.cellCount());
    threads = omp_get_max_threads();
    axes[0] = axisWavenumbers(n[0], length[0], nxc);
    axes[1] = axisWavenumbers(n[1], length[1], n[1]);
    axes[2] = axisWavenumbers(n[2], length[2], n[2]);
    for (int a = 0; a < 3; ++a) decay[a].resize(axes[a].exact.size());
    const unsigned rigour = planner == FftPlanner::measure ? FFTW_MEASURE : FFTW_ESTIMATE;
    if (comm.isParallel())
        planSlabs(rigour, wisdomFile);
    else
        planWholeGrid(rigour, wisdomFile);
}

void SpectralState::planWholeGrid(unsigned rigour, const std::filesystem::path& wisdomFile) {
    modeCount = std::int64_t(nxc) * n[1] * n[2];
    real = fftw::allocateReal(std::size_t(n[0]) * std::size_t(n[1]) * std::size_t(n[2]));
    for (auto& s : spec) s = fftw::allocateComplex(std::size_t(modeCount));
    fftw::initThreads();
    const int dims[3] = {n[2], n[1], n[0]}; // C order, x fastest: the Field layout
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

void SpectralState::planSlabs(unsigned rigour, const std::filesystem::path& wisdomFile) {
    ptrdiff_t localPlanes = 0, localZ0 = 0;
    const ptrdiff_t alloc =
        fftw_mpi_local_size_3d(n[2], n[1], nxc, comm.comm(), &localPlanes, &localZ0);
    if (int(localPlanes) != planes || int(localZ0) != z0)
        throw std::logic_error("Spectral: the slabs are not FFTW-MPI's layout");
    ptrdiff_t tPlanes = 0, tZ0 = 0, yRows = 0, y0 = 0;
    fftw_mpi_local_size_3d_transposed(n[2], n[1], nxc, comm.comm(), &tPlanes, &tZ0, &yRows, &y0);
    transposeBytes = sizeof(Complex) * std::uint64_t(nxc) *
                     (std::uint64_t(planes) * std::uint64_t(n[1] - yRows) +
                      std::uint64_t(yRows) * std::uint64_t(n[2] - planes));
    modeCount = std::int64_t(alloc);
    real = fftw::allocateReal(2 * std::size_t(alloc));
    for (auto& s : spec) s = fftw::allocateComplex(std::size_t(alloc));

    auto lock = fftw::plannerLock();
    std::optional<std::string> wisdom;
    parallel::onRootThenShare(comm, [&] {
        if (!wisdomFile.empty()) wisdom = fftw::importWisdomFile(wisdomFile);
    });
    fftw_mpi_broadcast_wisdom(comm.comm()); // every rank plans from rank 0's wisdom
    fftw_plan_with_nthreads(threads);
    r2c.reset(fftw_mpi_plan_dft_r2c_3d(n[2], n[1], n[0], real.get(), fftw::raw(spec[0].get()),
                                       comm.comm(), rigour));
    c2r.reset(fftw_mpi_plan_dft_c2r_3d(n[2], n[1], n[0], fftw::raw(spec[0].get()), real.get(),
                                       comm.comm(), rigour));
    if (!comm.allTrue(r2c && c2r))
        throw RunError("Spectral: FFTW-MPI could not plan the transforms");
    fftw_mpi_gather_wisdom(comm.comm());
    parallel::onRootThenShare(comm, [&] {
        if (!wisdomFile.empty()) fftw::exportWisdomFile(wisdomFile, wisdom);
    });
}

void SpectralState::check(const Field<double>& f, int components, const char* what) const {
    bool sameLength = true;
    for (int a = 0; a < 3; ++a)
        sameLength = sameLength && std::abs(f.grid().length()[a] - length[a]) <= 1e-12 * length[a];
    if (f.components() != components || !(f.interior() == slab) || f.grid().cells() != n ||
        !sameLength)
        throw std::invalid_argument(std::string("Spectral: ") + what + " must have " +
                                    std::to_string(components) + " component(s) on " +
                                    (distributed() ? "this rank's slab" : "the whole grid") +
                                    " of this Spectral");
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
    if (distributed()) {
        const auto v = f.view();
        const std::int64_t row = 2 * std::int64_t(nxc);
        for (int k = 0; k < planes; ++k)
            for (int j = 0; j < n[1]; ++j) {
                double* dst = real.get() + (std::int64_t(k) * n[1] + j) * row;
                for (int i = 0; i < n[0]; ++i) dst[i] = v(i, j, z0 + k, c);
            }
        fftw_mpi_execute_dft_r2c(r2c.get(), real.get(), fftw::raw(out));
        parallel::countSent(parallel::Traffic::transpose, transposeBytes);
        return;
    }
    const double* src = f.component(c);
    if (!direct(f, src, real.get())) {
        stage(f, c, real.get());
        src = real.get();
    }
    // FFTW_PRESERVE_INPUT: the r2c plan only reads src.
    fftw_execute_dft_r2c(r2c.get(), const_cast<double*>(src), fftw::raw(out));
}

void SpectralState::inverse(Complex* in, Field<double>& f, int c) {
    if (distributed()) {
        fftw_mpi_execute_dft_c2r(c2r.get(), fftw::raw(in), real.get());
        parallel::countSent(parallel::Traffic::transpose, transposeBytes);
        auto v = f.view();
        const std::int64_t row = 2 * std::int64_t(nxc);
        for (int k = 0; k < planes; ++k)
            for (int j = 0; j < n[1]; ++j) {
                const double* src = real.get() + (std::int64_t(k) * n[1] + j) * row;
                for (int i = 0; i < n[0]; ++i) v(i, j, z0 + k, c) = src[i];
            }
        return;
    }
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

void SpectralState::allocateVelocitySpectra() {
    if (scratch) return;
    for (auto& b : uhat) b = fftw::allocateComplex(std::size_t(modeCount));
    scratch = fftw::allocateComplex(std::size_t(modeCount));
}

} // namespace fieldkit::detail
