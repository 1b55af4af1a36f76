#include "initial/AnalyticFlows.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace fieldkit {

namespace {

using std::cos;
using std::sin;

// X_a = 2π (x_a − origin_a) / L_a: the box mapped onto [0, 2π)³.
Vec3 boxAngles(const Grid& g, const Vec3& x) {
    const double twoPi = 2 * std::numbers::pi;
    return twoPi * (x - g.origin()).cwiseQuotient(g.length());
}

bool sameLength(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(a, b); }

Vec3 abcVelocity(const InitialCondition& ic, const Vec3& X) {
    const double k = ic.k;
    return {ic.A * sin(k * X[2]) + ic.C * cos(k * X[1]),
            ic.B * sin(k * X[0]) + ic.A * cos(k * X[2]),
            ic.C * sin(k * X[1]) + ic.B * cos(k * X[0])};
}

} // namespace

bool isPointwise(InitialType type) {
    return type != InitialType::vortexRing && type != InitialType::randomSolenoidal;
}

VelocityFunction analyticVelocity(const InitialCondition& ic, const Grid& g) {
    switch (ic.type) {
    case InitialType::uniform: return [u = ic.velocity](const Vec3&) { return u; };
    case InitialType::taylorGreen2D:
        return [ic, g](const Vec3& x) -> Vec3 { // a Vec3, not Eigen's expression of a temporary
            const Vec3 X = boxAngles(g, x);
            return Vec3(ic.U0 * sin(X[0]) * cos(X[1]), -ic.U0 * cos(X[0]) * sin(X[1]), 0) +
                   ic.velocity; // translating with it (METHODS 2a's unsteady test)
        };
    case InitialType::taylorGreen3D:
        return [ic, g](const Vec3& x) {
            const Vec3 X = boxAngles(g, x);
            return Vec3(ic.U0 * sin(X[0]) * cos(X[1]) * cos(X[2]),
                        -ic.U0 * cos(X[0]) * sin(X[1]) * cos(X[2]), 0);
        };
    case InitialType::abc:
        return [ic, g](const Vec3& x) { return abcVelocity(ic, boxAngles(g, x)); };
    case InitialType::shearLayer:
        // Two tanh layers at y = L/4 and 3L/4 (periodic in y), a cross-flow of mode m along x.
        return [ic, g](const Vec3& x) {
            const double Y = (x[1] - g.origin()[1]) / g.length()[1];
            const double X = (x[0] - g.origin()[0]) / g.length()[0];
            const double u = Y <= 0.5 ? std::tanh((Y - 0.25) / ic.thickness)
                                      : std::tanh((0.75 - Y) / ic.thickness);
            return Vec3(ic.U0 * u,
                        ic.U0 * ic.perturbation * sin(2 * std::numbers::pi * ic.mode * X), 0);
        };
    case InitialType::rigidRotation:
        return [ic, g](const Vec3& x) {
            return Vec3(ic.angularVelocity.cross(g.minimumImage(x, ic.centre)));
        };
    case InitialType::vortexRing:
    case InitialType::randomSolenoidal: break;
    }
    throw std::logic_error("analyticVelocity: " + std::string(toString(ic.type)) +
                           " is defined on the grid, not pointwise");
}

PressureFunction analyticPressure(const InitialCondition& ic, const Grid& g, double rho) {
    switch (ic.type) {
    case InitialType::uniform: return [](const Vec3&) { return 0.0; };
    case InitialType::taylorGreen2D:
        return [ic, g, rho](const Vec3& x) {
            const Vec3 X = boxAngles(g, x);
            return rho * ic.U0 * ic.U0 / 4 * (cos(2 * X[0]) + cos(2 * X[1]));
        };
    case InitialType::taylorGreen3D:
        return [ic, g, rho](const Vec3& x) {
            const Vec3 X = boxAngles(g, x);
            return rho * ic.U0 * ic.U0 / 16 * (cos(2 * X[0]) + cos(2 * X[1])) * (cos(2 * X[2]) + 2);
        };
    case InitialType::abc:
        // Beltrami: u × ω = 0, so Euler's steady balance is ∇(p/ρ + |u|²/2) = 0; the constant
        // makes p mean-free (⟨|u|²⟩/2 = (A² + B² + C²)/2).
        return [ic, g, rho](const Vec3& x) {
            const double energy = (ic.A * ic.A + ic.B * ic.B + ic.C * ic.C) / 2;
            return rho * (energy - abcVelocity(ic, boxAngles(g, x)).squaredNorm() / 2);
        };
    default: return {};
    }
}

PressureKind pressureKind(InitialType type, const Grid& grid) {
    switch (type) {
    case InitialType::uniform:
    case InitialType::taylorGreen2D:
    case InitialType::taylorGreen3D:
    case InitialType::abc: return PressureKind::analytic;
    case InitialType::rigidRotation: return PressureKind::zero;
    default: return grid.fullyPeriodic() ? PressureKind::poisson : PressureKind::zero;
    }
}

std::optional<std::string> boxRequirement(InitialType type, const Grid& g) {
    const Vec3& L = g.length();
    switch (type) {
    case InitialType::taylorGreen2D:
        if (!sameLength(L[0], L[1]))
            return std::string(
                "equal x and y lengths (taylorGreen2D is divergence free only then)");
        break;
    case InitialType::taylorGreen3D:
    case InitialType::abc:
        if (!sameLength(L[0], L[1]) || !sameLength(L[0], L[2]))
            return std::string("a cubic box (") + std::string(toString(type)) +
                   (type == InitialType::abc ? " is a Beltrami flow only there)"
                                             : " is divergence free with its pressure only there)");
        break;
    case InitialType::vortexRing:
    case InitialType::randomSolenoidal:
        if (!g.fullyPeriodic())
            return std::string("every face periodic (") + std::string(toString(type)) +
                   " is made by FFT)";
        break;
    default: break;
    }
    return std::nullopt;
}

} // namespace fieldkit
