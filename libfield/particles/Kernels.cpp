#include "particles/Kernels.hpp"

#include "particles/Stencil.hpp"

namespace fieldkit {

std::string_view toString(KernelType kernel) {
    switch (kernel) {
    case KernelType::linear: return "linear";
    case KernelType::quadratic: return "quadratic";
    case KernelType::cubic: return "cubic";
    }
    return "unknown";
}

std::optional<KernelType> kernelTypeFromName(std::string_view name) {
    for (KernelType k : {KernelType::linear, KernelType::quadratic, KernelType::cubic})
        if (name == toString(k)) return k;
    return std::nullopt;
}

int kernelWidth(KernelType kernel) {
    return withBSpline(kernel, [](auto k) { return decltype(k)::width; });
}

Mat3 kernelInertia(KernelType kernel, const Grid& grid, const Vec3& x) {
    const StencilGrid g(grid);
    Mat3 d = Mat3::Zero();
    for (int a = 0; a < 3; ++a) {
        const double h2 = g.axis[a].spacing * g.axis[a].spacing;
        switch (kernel) {
        case KernelType::linear: {
            const double s = g.axis[a].coordinate(x[a]);
            const double f = s - 0.5 - LinearBSpline::base(s);
            d(a, a) = f * (1.0 - f) * h2;
            break;
        }
        case KernelType::quadratic: d(a, a) = 0.25 * h2; break;
        case KernelType::cubic: d(a, a) = h2 / 3.0; break;
        }
    }
    return d;
}

} // namespace fieldkit
