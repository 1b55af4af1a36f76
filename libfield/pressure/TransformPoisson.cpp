#include "pressure/TransformPoisson.hpp"

#include <fftw3-mpi.h>
#include <omp.h>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/Error.hpp"
#include "core/Loop.hpp"
#include "spectral/Fftw.hpp"

namespace fieldkit::pressure {

namespace {

struct AxisTransform {
    fftw_r2r_kind forward = FFTW_R2HC;
    fftw_r2r_kind inverse = FFTW_HC2R;
    double normalisation = 1;       // inverse(forward(x)) = normalisation · x
    std::vector<double> eigenvalue; // λ(m) ≥ 0: −L's eigenvalue along this axis
};

AxisTransform axisTransform(FaceRule low, FaceRule high, int n, double dx) {
    AxisTransform t;
    t.eigenvalue.assign(std::size_t(n), 0.0);
    if (n == 1) return t; // no coupling along the axis (PressureDomain)
    double shift = 0;     // θ = π (m + shift) / n, or 2π m'/n when periodic
    if (low == FaceRule::periodic) {
        t.normalisation = n;
    } else {
        t.normalisation = 2.0 * n;
        const bool wallLow = low == FaceRule::neumann, wallHigh = high == FaceRule::neumann;
        if (wallLow && wallHigh) {
            t.forward = FFTW_REDFT10, t.inverse = FFTW_REDFT01, shift = 0;
        } else if (!wallLow && !wallHigh) {
            t.forward = FFTW_RODFT10, t.inverse = FFTW_RODFT01, shift = 1;
        } else {
            t.forward = t.inverse = wallLow ? FFTW_REDFT11 : FFTW_RODFT11;
            shift = 0.5;
        }
    }
    for (int m = 0; m < n; ++m) {
        const double theta = low == FaceRule::periodic
                                 ? 2 * std::numbers::pi * std::min(m, n - m) / n
                                 : std::numbers::pi * (m + shift) / n;
        const double s = 2 * std::sin(theta / 2) / dx;
        t.eigenvalue[std::size_t(m)] = s * s;
    }
    return t;
}

} // namespace

struct TransformPoisson::Plans {
    std::array<AxisTransform, 3> axes;
    Index3 n{};
    int planes = 0, z0 = 0;
    // The modes this rank holds: serially (nz, ny, nx); with -parallel FFTW-MPI's transposed
    // layout (its ny rows from y0, then nz, nx).
    bool transposed = false;
    int yRows = 0, y0 = 0;
    std::size_t allocated = 0;
    fftw::Buffer<double> data;
    fftw::Plan forward, inverse;

    void stage(const ScalarField& f) {
        const auto v = f.view();
        const int nx = n[0], ny = n[1];
        double* dense = data.get();
        parallelFor(Box{{0, 0, z0}, {0, ny - 1, z0 + planes - 1}}, [&](int, int j, int k) {
            const double* row = &v(0, j, k);
            std::copy(row, row + nx, dense + (std::int64_t(k - z0) * ny + j) * nx);
        });
    }
    void unstage(ScalarField& f, double scale) {
        auto v = f.view();
        const int nx = n[0], ny = n[1];
        const double* dense = data.get();
        parallelFor(Box{{0, 0, z0}, {0, ny - 1, z0 + planes - 1}}, [&](int, int j, int k) {
            const double* row = dense + (std::int64_t(k - z0) * ny + j) * nx;
            for (int i = 0; i < nx; ++i) v(i, j, k) = scale * row[i];
        });
    }
    // p̂ = −b̂ / Σ λ, the null mode (Σ λ = 0) set to zero, and the transforms' normalisation.
    void divideByEigenvalues() {
        const double norm = axes[0].normalisation * axes[1].normalisation * axes[2].normalisation;
        const int nx = n[0];
        const auto& lx = axes[0].eigenvalue;
        const auto& ly = axes[1].eigenvalue;
        const auto& lz = axes[2].eigenvalue;
        double* d = data.get();
        const int outer0 = transposed ? yRows : planes; // the slowest index held here
        const int outer1 = transposed ? n[2] : n[1];
        parallelFor(Box{{0, 0, 0}, {0, outer1 - 1, outer0 - 1}}, [&](int, int b, int a) {
            const int j = transposed ? y0 + a : b;
            const int k = transposed ? b : z0 + a;
            double* row = d + (std::int64_t(a) * outer1 + b) * nx;
            const double lyz = ly[std::size_t(j)] + lz[std::size_t(k)];
            for (int i = 0; i < nx; ++i) {
                const double lambda = lx[std::size_t(i)] + lyz;
                row[i] = lambda > 0 ? -row[i] / (lambda * norm) : 0.0;
            }
        });
    }
};

TransformPoisson::TransformPoisson(const PressureDomain& domain)
    : domain_(domain), plans_(std::make_unique<Plans>()) {
    if (!domain.everyCellFluid())
        throw std::invalid_argument("TransformPoisson: every cell must be fluid");
    const Grid& g = domain.grid();
    Plans& s = *plans_;
    s.n = g.cells();
    s.planes = g.local().size(2);
    s.z0 = g.local().lo[2];
    for (int a = 0; a < 3; ++a)
        s.axes[a] = axisTransform(domain.face(Face(2 * a)), domain.face(Face(2 * a + 1)), s.n[a],
                                  g.spacing(a));
    const auto& c = domain.communicator();
    const unsigned rigour = FFTW_ESTIMATE;
    if (!c.isParallel()) {
        s.allocated = std::size_t(s.n[0]) * std::size_t(s.n[1]) * std::size_t(s.n[2]);
        s.data = fftw::allocateReal(s.allocated);
        fftw::initThreads();
        auto lock = fftw::plannerLock();
        fftw_plan_with_nthreads(omp_get_max_threads());
        s.forward.reset(fftw_plan_r2r_3d(s.n[2], s.n[1], s.n[0], s.data.get(), s.data.get(),
                                         s.axes[2].forward, s.axes[1].forward, s.axes[0].forward,
                                         rigour));
        s.inverse.reset(fftw_plan_r2r_3d(s.n[2], s.n[1], s.n[0], s.data.get(), s.data.get(),
                                         s.axes[2].inverse, s.axes[1].inverse, s.axes[0].inverse,
                                         rigour));
        if (!s.forward || !s.inverse) throw RunError("Poisson: FFTW could not plan the transforms");
        return;
    }
    ptrdiff_t localPlanes = 0, localZ0 = 0, yRows = 0, y0 = 0;
    const ptrdiff_t alloc = fftw_mpi_local_size_3d_transposed(s.n[2], s.n[1], s.n[0], c.comm(),
                                                              &localPlanes, &localZ0, &yRows, &y0);
    if (int(localPlanes) != s.planes || int(localZ0) != s.z0)
        throw std::logic_error("TransformPoisson: the slabs are not FFTW-MPI's layout");
    s.transposed = true;
    s.yRows = int(yRows);
    s.y0 = int(y0);
    s.allocated = std::size_t(alloc);
    s.data = fftw::allocateReal(s.allocated);
    auto lock = fftw::plannerLock();
    fftw_plan_with_nthreads(omp_get_max_threads());
    s.forward.reset(fftw_mpi_plan_r2r_3d(s.n[2], s.n[1], s.n[0], s.data.get(), s.data.get(),
                                         c.comm(), s.axes[2].forward, s.axes[1].forward,
                                         s.axes[0].forward, rigour | FFTW_MPI_TRANSPOSED_OUT));
    s.inverse.reset(fftw_mpi_plan_r2r_3d(s.n[2], s.n[1], s.n[0], s.data.get(), s.data.get(),
                                         c.comm(), s.axes[2].inverse, s.axes[1].inverse,
                                         s.axes[0].inverse, rigour | FFTW_MPI_TRANSPOSED_IN));
    if (!c.allTrue(s.forward && s.inverse))
        throw RunError("Poisson: FFTW-MPI could not plan the transforms");
}

TransformPoisson::~TransformPoisson() = default;

PoissonMethod TransformPoisson::method() const {
    return domain_.grid().fullyPeriodic() ? PoissonMethod::spectral : PoissonMethod::cosine;
}

PoissonReport TransformPoisson::solve(const ScalarField& b, ScalarField& p) {
    Plans& s = *plans_;
    s.stage(b);
    fftw_execute(s.forward.get());
    s.divideByEigenvalues();
    fftw_execute(s.inverse.get());
    s.unstage(p, 1.0);
    return {}; // direct: no iterations, exact to round-off
}

void TransformPoisson::roundTripUnnormalised(const ScalarField& in, ScalarField& out) {
    Plans& s = *plans_;
    s.stage(in);
    fftw_execute(s.forward.get());
    fftw_execute(s.inverse.get());
    s.unstage(out, 1.0);
}

} // namespace fieldkit::pressure
