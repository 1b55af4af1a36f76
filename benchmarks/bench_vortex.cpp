// vortex3d's step cost against its FFT lower bound: the transforms a step takes (counted from
// Spectral's per-call counts) times one transform's time, measured in the same process
// with Spectral::roundTripUnnormalised (3 forward + 3 inverse). Counters: transformsPerStep,
// fftLowerBound (s per step), ratio = step time / lower bound (target <= 1.5).
//   bench_vortex --benchmark_counters_tabular=true   (OMP_NUM_THREADS sets the threads)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <limits>
#include <numbers>

#include "core/Loop.hpp"
#include "spectral/Spectral.hpp"
#include "vortex/CovectorStep.hpp"
#include "vortex/VicStep.hpp"
#include "vortex/VortexTransfer.hpp"

using namespace fieldkit;
using namespace fieldkit::vortex;

namespace {

Grid box(int n) {
    const double L = 2 * std::numbers::pi;
    return Grid({n, n, n}, Vec3::Zero(), Vec3(L, L, L));
}

void taylorGreen(const Grid& g, VectorField& u) {
    loopSerial(g.global(), [&](int i, int j, int k) {
        const Vec3 x = g.cellCentre(i, j, k);
        u(i, j, k, 0) = std::sin(x[0]) * std::cos(x[1]) * std::cos(x[2]);
        u(i, j, k, 1) = -std::cos(x[0]) * std::sin(x[1]) * std::cos(x[2]);
        u(i, j, k, 2) = 0;
    });
}

// Process CPU seconds, the clock Google Benchmark's CPU time (which `ratio` divides) uses: on
// the shared machine wall time of a loaded run is several times its CPU time.
double cpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

// CPU seconds per single transform (forward or inverse) of one component: the fastest of five
// batches of round trips (a lower bound; on the shared machine one batch's mean varied 2x
// between the benchmarks of one run).
double transformSeconds(const Grid& g) {
    Spectral sp(g, FftPlanner::measure);
    VectorField in(g, 3), out(g, 3);
    taylorGreen(g, in);
    sp.roundTripUnnormalised(in, out);
    const int batches = 5, repeats = 4;
    double best = std::numeric_limits<double>::infinity();
    for (int b = 0; b < batches; ++b) {
        const double t0 = cpuSeconds();
        for (int r = 0; r < repeats; ++r) sp.roundTripUnnormalised(in, out);
        best = std::min(best, (cpuSeconds() - t0) / (6.0 * repeats));
    }
    return best;
}

void report(benchmark::State& state, double transforms, double perTransform) {
    state.counters["transformsPerStep"] = transforms;
    state.counters["fftLowerBound"] = transforms * perTransform;
    // CPU time / (iterations × bound): kIsRate divides by the CPU time, kInvert turns it over
    state.counters["ratio"] =
        benchmark::Counter(double(state.iterations()) * transforms * perTransform,
                           benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_VicStep(benchmark::State& state) {
    const Grid g = box(int(state.range(0)));
    Settings settings;
    settings.timeScheme = TimeScheme(state.range(1));
    Spectral sp(g, FftPlanner::measure, {});
    VectorField u(g, 3), omega(g, 3);
    GradientField grad = makeGradientField(g);
    taylorGreen(g, u);
    sp.velocityGradient(u, grad);
    vorticityFromGradient(grad, omega);
    VicState s(g);
    particlesFromVorticity(s, sp, settings, omega, 1.0, 0.0, 0.0);
    const double perTransform = transformSeconds(g);
    for (auto _ : state) vicStep(s, sp, settings, 1e-3, 1.0, 0.02, true);
    // stages after the first: one solve each; the remesh: a projection and a solve
    const int stages = butcherTableau(settings.timeScheme).stages;
    report(state,
           (stages - 1) * Spectral::transformsVelocityFromVorticity + Spectral::transformsProject +
               Spectral::transformsVelocityFromVorticity,
           perTransform);
}

void BM_CovectorStep(benchmark::State& state) {
    const Grid g = box(int(state.range(0)));
    Settings settings;
    settings.method = Method::covector;
    settings.timeScheme = TimeScheme(state.range(1));
    settings.interpolation = InterpolationKernel(state.range(2));
    Spectral sp(g, FftPlanner::measure, {});
    CovectorState s(g);
    taylorGreen(g, s.U);
    covectorDerived(s, sp);
    const double perTransform = transformSeconds(g);
    for (auto _ : state) covectorStep(s, sp, settings, 1e-3, 0.02);
    report(state, Spectral::transformsProject + Spectral::transformsGradient, perTransform);
}

// The cell-centre shortcut of vortex/VortexTransfer.hpp against the kernel path it replaces:
// the same gathers with the points at the centres (range(1) = 1) or moved by 1e-9 dx (0).
PointArrays centres(const Grid& g, bool exact) {
    PointArrays x;
    for (auto& a : x) a.resize(std::size_t(g.cellCount()));
    std::size_t q = 0;
    loopSerial(g.global(), [&](int i, int j, int k) {
        const Vec3 c = g.cellCentre(i, j, k) + (exact ? 0.0 : 1e-9) * g.spacing();
        for (int a = 0; a < 3; ++a) x[std::size_t(a)][q] = c[a];
        ++q;
    });
    return x;
}

void BM_VelocityAndGradientGather(benchmark::State& state) {
    const Grid g = box(int(state.range(0)));
    Spectral sp(g, FftPlanner::estimate, {});
    VectorField u(g, 3);
    GradientField grad = makeGradientField(g);
    taylorGreen(g, u);
    sp.velocityGradient(u, grad);
    const PointArrays x = centres(g, state.range(1) == 1);
    VelocitySamples out;
    for (auto _ : state) sampleVelocityAndGradient(u, grad, x, out);
}

void BM_TraceGather(benchmark::State& state) {
    const Grid g = box(int(state.range(0)));
    VectorField u(g, 3);
    taylorGreen(g, u);
    const PointArrays x = centres(g, state.range(1) == 1);
    PointArrays out;
    for (auto _ : state) sampleVector(u, InterpolationKernel::lagrange6, x, out);
}

} // namespace

// Args: cells per axis, time scheme (0 rk2, 1 rk3, 2 rk4)[, kernel (0 m4prime, 1 lagrange4,
// 2 lagrange6)].
BENCHMARK(BM_VicStep)->Args({32, 1})->Args({64, 1})->Args({64, 0})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CovectorStep)
    ->Args({32, 1, 2})
    ->Args({64, 1, 2})
    ->Args({64, 1, 1})
    ->Args({64, 0, 0})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VelocityAndGradientGather)
    ->Args({32, 0})
    ->Args({64, 0})
    ->Args({128, 0})
    ->Args({64, 1})
    ->Unit(benchmark::kMillisecond);
// 128³ and 256³: the cost per point against the grid size (the TLB reach, core/Allocation.hpp).
BENCHMARK(BM_TraceGather)
    ->Args({64, 0})
    ->Args({64, 1})
    ->Args({128, 0})
    ->Args({256, 0})
    ->Unit(benchmark::kMillisecond);
#include "BenchmarkMain.hpp"
