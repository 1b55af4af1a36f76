#pragma once
// Per-axis wavenumber tables in FFTW's index order, computed once so that the spectral-space
// loops only look values up.
#include <vector>

namespace fieldkit {

// The signed mode m in [-n/2, n/2) of FFTW index `index` on an axis of n cells.
constexpr int signedMode(int index, int n) { return index <= (n - 1) / 2 ? index : index - n; }
constexpr bool isNyquist(int index, int n) { return n % 2 == 0 && index == n / 2; }

struct AxisWavenumbers {
    std::vector<double> exact;    // k = 2π m / L (true value at Nyquist, for diffusion)
    std::vector<double> modified; // k' = sin(k dx)/dx, exactly 0 at m = 0 and at Nyquist
    std::vector<double> keep;     // 0 at the Nyquist index of an even axis, else 1
};

// The first `count` indices of an axis of n cells and length L: count = n for a full axis,
// n/2 + 1 for the halved (x) axis of a real-to-complex transform.
//
// On a collocated grid |k'| = 0 only where every axis has m = 0 or m = -n/2, so the modes with
// |k'| = 0, k != 0 all have a Nyquist index and `keep` zeroes them.
AxisWavenumbers axisWavenumbers(int n, double length, int count);

} // namespace fieldkit
