#include "spectral/Wavenumbers.hpp"

#include <cmath>
#include <numbers>

namespace fieldkit {

AxisWavenumbers axisWavenumbers(int n, double length, int count) {
    AxisWavenumbers w;
    w.exact.resize(count);
    w.modified.resize(count);
    w.keep.resize(count);
    const double dx = length / n;
    for (int i = 0; i < count; ++i) {
        const int m = signedMode(i, n);
        const bool nyquist = isNyquist(i, n);
        w.exact[i] = 2.0 * std::numbers::pi * m / length;
        // sin(±π) is ~1e-16, not 0: set the zeros of k' exactly.
        w.modified[i] = (m == 0 || nyquist) ? 0.0 : std::sin(w.exact[i] * dx) / dx;
        w.keep[i] = nyquist ? 0.0 : 1.0;
    }
    return w;
}

} // namespace fieldkit
