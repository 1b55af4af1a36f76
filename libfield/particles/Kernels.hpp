#pragma once
// The 1D transfer kernels of METHODS §1 as small structs with one interface, so that the stencil
// code and the transfer loops are templates over the kernel and unroll their fixed-width loops.
//
// Each kernel K gives:
//   K::width                 nodes per axis
//   K::base(s)               the first node of the footprint, s = (x_p - origin)/dx >= 0 (the
//                            floor of METHODS §1 by truncation and one comparison: cheaper)
//   K::weights(t, w)         w[a] = N(t - a), t = (x_p - x_base)/dx the distance from the base node
//   K::derivatives(t, dn)    dn[a] = N'(t - a), the derivative with respect to r
//   K::value(r)              N(r) itself, zero outside the support (the definition, for tests)
// With r = (x_p - x_i)/dx, the derivative of w_ip with respect to x_p is N'(r)/dx.
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "core/Grid.hpp"
#include "core/Vec3.hpp"

namespace fieldkit {

// The B-splines used by PIC, FLIP and APIC.
enum class KernelType { linear, quadratic, cubic };

std::string_view toString(KernelType kernel);
std::optional<KernelType> kernelTypeFromName(std::string_view name);

// floor(s - 1/2) - shift for s >= 0, exactly (s - int(s) is exact).
inline int halfCellBase(double s, int shift) {
    const int c = int(s);
    return c - shift - (s - c < 0.5 ? 1 : 0);
}

struct LinearBSpline {
    static constexpr int width = 2;
    static int base(double s) { return halfCellBase(s, 0); }
    static void weights(double t, double* w) {
        w[0] = 1.0 - t;
        w[1] = t;
    }
    static void derivatives(double, double* dn) {
        dn[0] = -1.0;
        dn[1] = 1.0;
    }
    static double value(double r) {
        const double a = std::abs(r);
        return a < 1.0 ? 1.0 - a : 0.0;
    }
};

struct QuadraticBSpline {
    static constexpr int width = 3;
    static int base(double s) { return int(s) - 1; }
    // t in [1/2, 3/2): node 0 is on the outer branch, node 1 the centre one, node 2 the outer one.
    static void weights(double t, double* w) {
        const double u = 1.5 - t, c = t - 1.0, v = t - 0.5;
        w[0] = 0.5 * u * u;
        w[1] = 0.75 - c * c;
        w[2] = 0.5 * v * v;
    }
    static void derivatives(double t, double* dn) {
        dn[0] = t - 1.5;
        dn[1] = -2.0 * (t - 1.0);
        dn[2] = t - 0.5;
    }
    static double value(double r) {
        const double a = std::abs(r);
        if (a < 0.5) return 0.75 - a * a;
        if (a < 1.5) return 0.5 * (1.5 - a) * (1.5 - a);
        return 0.0;
    }
};

struct CubicBSpline {
    static constexpr int width = 4;
    static int base(double s) { return halfCellBase(s, 1); }
    // t in [1, 2): nodes 0 and 3 are on the outer branch, nodes 1 and 2 on the inner one.
    static void weights(double t, double* w) {
        const double u = 2.0 - t, p = t - 1.0; // |r| of nodes 2 and 1
        w[0] = u * u * u / 6.0;
        w[1] = 0.5 * p * p * p - p * p + 2.0 / 3.0;
        w[2] = 0.5 * u * u * u - u * u + 2.0 / 3.0;
        w[3] = p * p * p / 6.0;
    }
    static void derivatives(double t, double* dn) {
        const double u = 2.0 - t, p = t - 1.0;
        dn[0] = -0.5 * u * u;
        dn[1] = 1.5 * p * p - 2.0 * p;
        dn[2] = -(1.5 * u * u - 2.0 * u);
        dn[3] = 0.5 * p * p;
    }
    static double value(double r) {
        const double a = std::abs(r);
        if (a < 1.0) return 0.5 * a * a * a - a * a + 2.0 / 3.0;
        if (a < 2.0) return (2.0 - a) * (2.0 - a) * (2.0 - a) / 6.0;
        return 0.0;
    }
};

// Monaghan's M4' remeshing kernel of the vortex solver: interpolating (M4'(0) = 1,
// M4'(±1) = 0), conserves moments 0, 1 and 2, and is negative on its outer branch.
struct M4PrimeKernel {
    static constexpr int width = 4;
    static int base(double s) { return halfCellBase(s, 1); }
    static void weights(double t, double* w) {
        const double u = 2.0 - t, p = t - 1.0; // |r| of nodes 2 and 1; nodes 0 and 3 at 1+p, 1+u
        w[0] = 0.5 * u * u * (-p);
        w[1] = 1.0 - 2.5 * p * p + 1.5 * p * p * p;
        w[2] = 1.0 - 2.5 * u * u + 1.5 * u * u * u;
        w[3] = 0.5 * p * p * (-u);
    }
    static void derivatives(double t, double* dn) {
        const double u = 2.0 - t, p = t - 1.0;
        // Outer branch f(a) = (2 - a)^2 (1 - a)/2 has f'(a) = -(2 - a)(4 - 3a)/2.
        dn[0] = -0.5 * u * (1.0 - 3.0 * p);
        dn[1] = -5.0 * p + 4.5 * p * p;
        dn[2] = -(-5.0 * u + 4.5 * u * u);
        dn[3] = 0.5 * p * (1.0 - 3.0 * u);
    }
    static double value(double r) {
        const double a = std::abs(r);
        if (a < 1.0) return 1.0 - 2.5 * a * a + 1.5 * a * a * a;
        if (a < 2.0) return 0.5 * (2.0 - a) * (2.0 - a) * (1.0 - a);
        return 0.0;
    }
};

// Calls f(K{}) with the kernel struct of a run-time KernelType, so one templated body serves all.
template <class F>
decltype(auto) withBSpline(KernelType kernel, F&& f) {
    switch (kernel) {
    case KernelType::linear: return f(LinearBSpline{});
    case KernelType::quadratic: return f(QuadraticBSpline{});
    case KernelType::cubic: return f(CubicBSpline{});
    }
    throw std::invalid_argument("withBSpline: unknown KernelType");
}

int kernelWidth(KernelType kernel);

// D_p = Σ_i w_ip (x_i - x_p)(x_i - x_p)ᵀ of METHODS §1 for a particle at x: dx_a²/4 on each axis
// for the quadratic kernel, dx_a²/3 for the cubic, f_a (1 - f_a) dx_a² for the linear kernel with
// f_a the offset of x from its base node in cells (singular on a node). The affine angular
// momentum of METHODS §6 uses B_p = C_p D_p. Wall axes are taken as if the footprint were whole.
Mat3 kernelInertia(KernelType kernel, const Grid& grid, const Vec3& x);

} // namespace fieldkit
