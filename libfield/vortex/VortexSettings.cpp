#include "vortex/VortexSettings.hpp"

#include <stdexcept>

namespace fieldkit::vortex {

ButcherTableau butcherTableau(TimeScheme scheme) {
    ButcherTableau t;
    switch (scheme) {
    case TimeScheme::rk2:
        t.stages = 2;
        t.a[1][0] = 1.0;
        t.b[0] = t.b[1] = 0.5;
        return t;
    case TimeScheme::rk3:
        t.stages = 3;
        t.a[1][0] = 1.0;
        t.a[2][0] = t.a[2][1] = 0.25;
        t.b[0] = t.b[1] = 1.0 / 6.0;
        t.b[2] = 2.0 / 3.0;
        return t;
    case TimeScheme::rk4:
        t.stages = 4;
        t.a[1][0] = t.a[2][1] = 0.5;
        t.a[3][2] = 1.0;
        t.b[0] = t.b[3] = 1.0 / 6.0;
        t.b[1] = t.b[2] = 1.0 / 3.0;
        return t;
    }
    throw std::invalid_argument("butcherTableau: unknown scheme");
}

int order(TimeScheme scheme) {
    return scheme == TimeScheme::rk2 ? 2 : scheme == TimeScheme::rk3 ? 3 : 4;
}

std::string_view toString(InterpolationKernel k) {
    switch (k) {
    case InterpolationKernel::m4prime: return "m4prime";
    case InterpolationKernel::lagrange4: return "lagrange4";
    case InterpolationKernel::lagrange6: return "lagrange6";
    }
    return "unknown";
}

std::optional<InterpolationKernel> interpolationKernelFromName(std::string_view name) {
    if (name == "m4prime") return InterpolationKernel::m4prime;
    if (name == "lagrange4") return InterpolationKernel::lagrange4;
    if (name == "lagrange6") return InterpolationKernel::lagrange6;
    return std::nullopt;
}

} // namespace fieldkit::vortex
