// Lattice Boltzmann throughput (MLUPS, million lattice-cell updates per second) of the
// lid-driven cube, D3Q19 TRT, at 64³, 100³ and 128³ in FP64 and FP32 storage on 1 and 2
// threads, two-lattice and in-place (AA) streaming, beside the measured copy bandwidth and the
// ceiling it implies: a cell update moves 2 Q values (read and write), 304 B in FP64 and 152 B
// in FP32. (The two-lattice kernel also reads each destination line before writing it, the
// write-allocate, so it moves about 3 Q values; the in-place one writes the lines it read.)
//   build-lbm/bin/benchmarks/bench_lbm --benchmark_counters_tabular=true
// Arguments of each case: cells per axis, precision (0 FP64, 1 FP32), threads, streaming
// (0 two lattices, 1 in place).
// On a shared machine the wall-clock rates fall with the load; the *_cpu counters divide by the
// process CPU time instead (times the threads): what the run would give with its cores to
// itself, a lower bound since OpenMP's spinning at barriers counts as CPU time.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cstring>
#include <ctime>
#include <vector>

#include "lbm/LatticeBoltzmann.hpp"

using namespace fieldkit;
using namespace fieldkit::lbm;

namespace {

std::unique_ptr<LatticeBoltzmann> lidDrivenCube(int n, Precision precision, Streaming streaming) {
    LatticeFaces faces{};
    std::array<FaceCondition, 6> fc{};
    for (int f = 0; f < 6; ++f) {
        faces[std::size_t(f)].kind = BoundaryKind::wall;
        fc[std::size_t(f)].kind = BoundaryKind::wall;
    }
    faces[ymax].kind = BoundaryKind::movingWall;
    faces[ymax].velocity = {0.05, 0, 0};
    const Grid g({n, n, n}, Vec3::Zero(), Vec3::Constant(n), fc);
    LbmSettings s;
    s.collision = CollisionModel::trt;
    s.relaxation = Relaxation::fromTau(0.56, 3.0 / 16.0);
    s.precision = precision;
    s.streaming = streaming;
    auto lbm = LatticeBoltzmann::create(g, faces, nullptr, s);
    lbm->initialiseEquilibrium(nullptr, makeVectorField(g));
    return lbm;
}

void lidDrivenCubeThroughput(benchmark::State& state) {
    const int n = int(state.range(0));
    const Precision precision = state.range(1) == 0 ? Precision::float64 : Precision::float32;
    const int threads = int(state.range(2));
    const Streaming streaming = state.range(3) == 0 ? Streaming::twoLattice : Streaming::inPlace;
    omp_set_num_threads(threads);
    auto lbm = lidDrivenCube(n, precision, streaming);
    for (int s = 0; s < 4; ++s) lbm->step(); // first touch and warm caches (even and odd steps)
    const std::clock_t cpu0 = std::clock();
    for (auto _ : state) lbm->step();
    const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    const double cells = double(n) * n * n;
    state.counters["MLUPS"] =
        benchmark::Counter(cells * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["MLUPS_cpu"] = cells * double(state.iterations()) * threads / cpu * 1e-6;
    state.counters["bytesPerUpdate"] = precision == Precision::float64 ? 304 : 152;
    state.counters["populationMiB"] = double(lbm->populationBytes()) / (1 << 20);
}

// The copy bandwidth (read + write bytes per second) of a 256 MiB array on the same threads.
void copyBandwidth(benchmark::State& state) {
    const int threads = int(state.range(0));
    omp_set_num_threads(threads);
    const std::size_t count = (std::size_t(256) << 20) / sizeof(double);
    std::vector<double> a(count, 1.0), b(count, 0.0);
    const std::clock_t cpu0 = std::clock();
    for (auto _ : state) {
#pragma omp parallel for schedule(static)
        for (std::size_t i = 0; i < count; ++i) b[i] = a[i];
        benchmark::DoNotOptimize(b.data());
        benchmark::ClobberMemory();
    }
    const double cpu = double(std::clock() - cpu0) / CLOCKS_PER_SEC;
    const double bytes = 2.0 * double(count) * sizeof(double);
    state.counters["GBps_cpu"] = bytes * double(state.iterations()) * threads / cpu * 1e-9;
    state.counters["GBps"] =
        benchmark::Counter(bytes * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["ceilingMLUPS_FP64"] =
        benchmark::Counter(bytes / 304 * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["ceilingMLUPS_FP32"] =
        benchmark::Counter(bytes / 152 * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
}

} // namespace

BENCHMARK(copyBandwidth)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(lidDrivenCubeThroughput)
    ->ArgsProduct({{64, 100, 128}, {0, 1}, {1, 2}, {0, 1}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
