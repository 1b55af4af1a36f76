#include "spectral/Fftw.hpp"

#include <algorithm>
#include <new>

#include "core/Error.hpp"

namespace fieldkit::fftw {

namespace {
std::mutex& plannerMutex() {
    static std::mutex m;
    return m;
}

template <class T>
Buffer<T> allocate(std::size_t count) {
    const std::size_t n = std::max<std::size_t>(count, 1);
    Buffer<T> b(static_cast<T*>(fftw_malloc(sizeof(T) * n)));
    if (!b) throw std::bad_alloc();
    std::fill(b.get(), b.get() + n, T{});
    return b;
}
} // namespace

Buffer<double> allocateReal(std::size_t count) { return allocate<double>(count); }
Buffer<Complex> allocateComplex(std::size_t count) { return allocate<Complex>(count); }

void DestroyPlan::operator()(fftw_plan p) const {
    auto lock = plannerLock();
    fftw_destroy_plan(p);
}

std::unique_lock<std::mutex> plannerLock() { return std::unique_lock<std::mutex>(plannerMutex()); }

namespace {
// FFTW's threaded jobs run on the OpenMP pool, not on FFTW's own pthreads: the spectral-space
// loops between transforms use that pool, and two pools on the same cores fight (an idle
// OpenMP worker spins for a while after each loop, stealing a core from FFTW's threads).
void openmpLoop(void* (*work)(char*), char* jobs, std::size_t size, int count, void*) {
#pragma omp parallel for schedule(static) num_threads(count)
    for (int i = 0; i < count; ++i) work(jobs + std::size_t(i) * size);
}
} // namespace

void initThreads() {
    static const bool ok = [] {
        auto lock = plannerLock();
        if (fftw_init_threads() == 0) return false;
        fftw_threads_set_callback(openmpLoop, nullptr);
        return true;
    }();
    if (!ok) throw RunError("Spectral: fftw_init_threads failed");
}

} // namespace fieldkit::fftw
