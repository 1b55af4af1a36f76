#pragma once
// The bytes this process sends to other ranks, by what they carry: the measured communication
// volume behind the log's summary of a parallel run and docs/SCALING.md's weak-scaling model.
// Halo and particle bytes are counted as they are sent; FFT transposes happen inside FFTW-MPI,
// so their bytes are computed from its layout (see spectral/SpectralState.cpp).
#include <array>
#include <cstdint>

namespace fieldkit::parallel {

enum class Traffic { halo, particles, transpose };
inline constexpr int trafficKinds = 3;

void countSent(Traffic kind, std::uint64_t bytes);
// Totals since the process started, indexed by Traffic.
std::array<std::uint64_t, trafficKinds> bytesSent();

} // namespace fieldkit::parallel
