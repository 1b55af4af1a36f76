#pragma once
// What system/vortex3dDict selects (case/Vortex3dDict.cpp has the keys and their meaning).
#include "core/Vec3.hpp"
#include "vortex/InterpolationKernels.hpp"

namespace fieldkit::vortex {

enum class Method { vic, covector };
enum class Diffusion { spectral, pse, none };
enum class TimeScheme { rk2, rk3, rk4 };

struct Settings {
    Method method = Method::vic;
    Diffusion diffusion = Diffusion::spectral;
    TimeScheme timeScheme = TimeScheme::rk3;
    int remeshInterval = 1;
    double lagrangianCfl = 0.5; // Δt ‖∇u‖∞ ≤ lagrangianCfl
    InterpolationKernel interpolation = InterpolationKernel::lagrange6; // covector
    bool dealias = true;                                                // 2/3 rule
    Vec3 meanVelocity = Vec3::Zero();
    int diagnosticsInterval = 1;
};

// An explicit Runge-Kutta scheme as its Butcher tableau (stages s ≤ 4):
//   rk2  Heun: c = (0, 1), b = (1/2, 1/2)
//   rk3  Shu-Osher SSP-RK3: c = (0, 1, 1/2), b = (1/6, 1/6, 2/3)
//   rk4  the classical scheme: c = (0, 1/2, 1/2, 1), b = (1/6, 1/3, 1/3, 1/6)
struct ButcherTableau {
    int stages = 0;
    double a[4][4] = {};
    double b[4] = {};
};
ButcherTableau butcherTableau(TimeScheme scheme);
int order(TimeScheme scheme);

} // namespace fieldkit::vortex
