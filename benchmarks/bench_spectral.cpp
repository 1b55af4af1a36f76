// The spectral projection against the six FFTW transforms it performs (3 r2c + 3 c2r), at 64^3
// and 128^3 on 1 and 2 threads. Rows come in groups per size and thread count, so the ratio
// project/transforms (target <= 1.3) reads off directly. FFTW_MEASURE plans, as a run would use.
// On a shared machine compare the `min` rows, with the runs interleaved:
//   bench_spectral --benchmark_repetitions=10 --benchmark_enable_random_interleaving=true
//       --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <omp.h>

#include <algorithm>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "spectral/Spectral.hpp"

using namespace fieldkit;

namespace {

struct Case {
    Spectral spectral;
    VectorField u, out, ghosted;
};

// One planned object per (n, threads), made with that many OpenMP threads current.
Case& get(int n, int threads) {
    static std::map<std::pair<int, int>, std::unique_ptr<Case>> cases;
    auto& c = cases[{n, threads}];
    if (!c) {
        omp_set_num_threads(threads);
        const Grid g({n, n, n}, Vec3::Zero(), Vec3::Constant(1.0));
        c = std::make_unique<Case>(Case{Spectral(g, FftPlanner::measure), makeVectorField(g),
                                        makeVectorField(g), makeVectorField(g, "u", 1)});
        std::mt19937 gen(1);
        std::uniform_real_distribution<double> d(-1.0, 1.0);
        for (std::int64_t i = 0; i < c->u.size(); ++i) c->u.data()[i] = d(gen);
        const Box b = g.global();
        for (int comp = 0; comp < 3; ++comp)
            for (int k = 0; k <= b.hi[2]; ++k)
                for (int j = 0; j <= b.hi[1]; ++j)
                    for (int i = 0; i <= b.hi[0]; ++i)
                        c->ghosted(i, j, k, comp) = c->u(i, j, k, comp);
    }
    return *c;
}

void transforms(benchmark::State& state, int n, int threads) {
    Case& c = get(n, threads);
    omp_set_num_threads(threads);
    for (auto _ : state) {
        c.spectral.roundTripUnnormalised(c.u, c.out);
        benchmark::ClobberMemory();
    }
}

void project(benchmark::State& state, int n, int threads, Derivative d, bool ghosts) {
    Case& c = get(n, threads);
    omp_set_num_threads(threads);
    VectorField& u = ghosts ? c.ghosted : c.u;
    for (auto _ : state) {
        c.spectral.project(u, d);
        benchmark::ClobberMemory();
    }
}

} // namespace

int main(int argc, char** argv) {
    for (int n : {64, 128})
        for (int t : {1, 2}) {
            // Appended piecewise: "literal" + std::string trips GCC 12's false -Wrestrict.
            std::string tag = "/";
            tag += std::to_string(n);
            tag += "^3/threads:";
            tag += std::to_string(t);
            auto reg = [&](const std::string& name, auto fn) {
                benchmark::RegisterBenchmark((name + tag).c_str(), fn)
                    ->Unit(benchmark::kMillisecond)
                    ->UseRealTime()
                    ->ComputeStatistics("min", [](const std::vector<double>& v) {
                        return *std::min_element(v.begin(), v.end());
                    });
            };
            reg("transforms_6", [=](benchmark::State& s) { transforms(s, n, t); });
            reg("project",
                [=](benchmark::State& s) { project(s, n, t, Derivative::spectral, false); });
            reg("project_centralDifference", [=](benchmark::State& s) {
                project(s, n, t, Derivative::centralDifference, false);
            });
            reg("project_ghosts1",
                [=](benchmark::State& s) { project(s, n, t, Derivative::spectral, true); });
        }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
