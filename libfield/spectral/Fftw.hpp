#pragma once
// RAII owners of FFTW buffers and plans, and the process-wide FFTW set-up. Only fftw_execute*
// is thread-safe in FFTW, so planning, plan destruction and wisdom go through plannerLock().
#include <fftw3.h>

#include <complex>
#include <cstddef>
#include <memory>
#include <mutex>
#include <type_traits>

namespace fieldkit::fftw {

// std::complex<double> has the layout of fftw_complex (both are double[2]).
using Complex = std::complex<double>;
inline fftw_complex* raw(Complex* p) { return reinterpret_cast<fftw_complex*>(p); }

struct FreeBuffer {
    void operator()(void* p) const { fftw_free(p); }
};
template <class T>
using Buffer = std::unique_ptr<T[], FreeBuffer>;

// fftw_malloc'd (SIMD-aligned) and zeroed; throws std::bad_alloc.
Buffer<double> allocateReal(std::size_t count);
Buffer<Complex> allocateComplex(std::size_t count);

struct DestroyPlan {
    void operator()(fftw_plan p) const;
};
using Plan = std::unique_ptr<std::remove_pointer_t<fftw_plan>, DestroyPlan>;

// Serialises every FFTW call that is not an execute.
std::unique_lock<std::mutex> plannerLock();
// fftw_init_threads, once per process; throws RunError if it fails.
void initThreads();

} // namespace fieldkit::fftw
