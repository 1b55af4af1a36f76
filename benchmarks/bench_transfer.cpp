// Particle-grid transfer throughput (particles per second) at 64³ cells with 8 jittered
// particles per cell, sorted by cell, for every kernel and scheme on 1 and 2 threads.
//   build-particles/bin/benchmarks/bench_transfer --benchmark_counters_tabular=true
// Arguments of each case: kernel (0 linear, 1 quadratic, 2 cubic), affine or scheme, threads.
// The faces* cases are the staggered grid's transfers (particles/FaceTransfer.hpp), beside the
// cell-centred ones in the same run.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <random>
#include <string>

#include "particles/FaceTransfer.hpp"
#include "particles/ParticleSort.hpp"
#include "particles/Transfer.hpp"

using namespace fieldkit;

namespace {

constexpr int cellsPerAxis = 64;

const Grid& benchGrid() {
    static const Grid g({cellsPerAxis, cellsPerAxis, cellsPerAxis}, Vec3::Zero(),
                        Vec3::Constant(2 * 3.141592653589793));
    return g;
}

// One particle at a random point of each of the 2x2x2 sub-cells of every cell, with a random
// velocity and (for APIC) affine matrix, then sorted by cell as a solver would keep them.
ParticleSet makeParticles(bool affine) {
    const Grid& g = benchGrid();
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(0.0, 1.0), s(-1.0, 1.0);
    ParticleSet p;
    if (affine) p.enableAffine();
    p.reserve(std::size_t(g.cellCount()) * 8);
    const double h = 0.5 * g.spacing(0);
    for (int k = 0; k < 2 * cellsPerAxis; ++k)
        for (int j = 0; j < 2 * cellsPerAxis; ++j)
            for (int i = 0; i < 2 * cellsPerAxis; ++i) {
                const Vec3 x((i + u(rng)) * h, (j + u(rng)) * h, (k + u(rng)) * h);
                p.push_back(x, Vec3(s(rng), s(rng), s(rng)), 1.0);
                if (affine)
                    for (auto& c : p.C) c.back() = s(rng);
            }
    sortByCell(p, g);
    return p;
}

// APIC particles carry C_p; PIC, FLIP and blend particles do not (as in pic3d).
const ParticleSet& benchParticles(bool affine) {
    static const ParticleSet withC = makeParticles(true), withoutC = makeParticles(false);
    return affine ? withC : withoutC;
}

VectorField randomField(unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> s(-1.0, 1.0);
    VectorField f = makeVectorField(benchGrid());
    for (std::int64_t n = 0; n < f.size(); ++n) f.data()[n] = s(rng);
    return f;
}

KernelType kernelOf(std::int64_t a) { return static_cast<KernelType>(a); }

void particleToGridThroughput(benchmark::State& state) {
    const KernelType kernel = kernelOf(state.range(0));
    const bool affine = state.range(1) != 0;
    omp_set_num_threads(int(state.range(2)));
    const ParticleSet& p = benchParticles(affine);
    ScalarField m = makeScalarField(benchGrid());
    VectorField v = makeVectorField(benchGrid());
    for (auto _ : state) {
        particleToGrid(p, kernel, affine, m, v);
        benchmark::DoNotOptimize(v.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(p.size()));
    state.SetLabel(std::string(toString(kernel)) + (affine ? " apic" : " pic/flip") + ", " +
                   std::to_string(state.range(2)) + " threads");
}

void gridToParticleThroughput(benchmark::State& state) {
    const KernelType kernel = kernelOf(state.range(0));
    const auto scheme = static_cast<TransferScheme>(state.range(1));
    omp_set_num_threads(int(state.range(2)));
    ParticleSet p = benchParticles(scheme == TransferScheme::apic);
    const VectorField vNew = randomField(1), vOld = randomField(2);
    for (auto _ : state) {
        gridToParticle(p, kernel, scheme, 0.97, vNew, vOld);
        benchmark::DoNotOptimize(p.v[0].data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(p.size()));
    state.SetLabel(std::string(toString(kernel)) + " " + std::string(toString(scheme)) + ", " +
                   std::to_string(state.range(2)) + " threads");
}

void particleToFacesThroughput(benchmark::State& state) {
    const KernelType kernel = kernelOf(state.range(0));
    const bool affine = state.range(1) != 0;
    omp_set_num_threads(int(state.range(2)));
    const ParticleSet& p = benchParticles(affine);
    VectorField m = makeVectorField(benchGrid()), u = makeVectorField(benchGrid());
    for (auto _ : state) {
        particleToFaces(p, kernel, affine, m, u);
        benchmark::DoNotOptimize(u.data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(p.size()));
    state.SetLabel(std::string(toString(kernel)) + (affine ? " apic" : " pic/flip") +
                   " on faces, " + std::to_string(state.range(2)) + " threads");
}

void facesToParticlesThroughput(benchmark::State& state) {
    const KernelType kernel = kernelOf(state.range(0));
    const auto scheme = static_cast<TransferScheme>(state.range(1));
    omp_set_num_threads(int(state.range(2)));
    ParticleSet p = benchParticles(scheme == TransferScheme::apic);
    const VectorField vNew = randomField(1), vOld = randomField(2);
    for (auto _ : state) {
        facesToParticles(p, kernel, scheme, 0.97, vNew, vOld);
        benchmark::DoNotOptimize(p.v[0].data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(p.size()));
    state.SetLabel(std::string(toString(kernel)) + " " + std::string(toString(scheme)) +
                   " on faces, " + std::to_string(state.range(2)) + " threads");
}

// Re-sorting after one advection step of |v| dt = 0.2 dx: most particles keep their cell.
void sortByCellThroughput(benchmark::State& state) {
    omp_set_num_threads(int(state.range(0)));
    const Grid& g = benchGrid();
    ParticleSet moved = benchParticles(true);
    const double step = 0.2 * g.spacing(0);
    for (std::size_t q = 0; q < moved.size(); ++q)
        for (int c = 0; c < 3; ++c) moved.x[c][q] += step * moved.v[c][q];
    moved.wrapPeriodic(g);
    for (auto _ : state) {
        state.PauseTiming();
        ParticleSet p = moved;
        state.ResumeTiming();
        sortByCell(p, g);
        benchmark::DoNotOptimize(p.x[0].data());
    }
    state.SetItemsProcessed(state.iterations() * std::int64_t(moved.size()));
    state.SetLabel("apic particles, " + std::to_string(state.range(0)) + " threads");
}

} // namespace

BENCHMARK(particleToGridThroughput)
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {1, 2}})
    ->ArgNames({"kernel", "affine", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(gridToParticleThroughput)
    ->ArgsProduct({{0, 1, 2}, {0, 1, 2, 3}, {1, 2}})
    ->ArgNames({"kernel", "scheme", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(particleToFacesThroughput)
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {1, 2}})
    ->ArgNames({"kernel", "affine", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(facesToParticlesThroughput)
    ->ArgsProduct({{0, 1, 2}, {0, 1, 2, 3}, {1, 2}})
    ->ArgNames({"kernel", "scheme", "threads"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK(sortByCellThroughput)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("threads")
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

#include "BenchmarkMain.hpp"
