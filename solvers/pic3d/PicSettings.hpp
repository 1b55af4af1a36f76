#pragma once
// system/pic3dDict: the transfer scheme, kernel, seeding, advection and projection of pic3d.
#include <cstdint>
#include <optional>

#include "applications/pic3d/Pic3dCase.hpp"
#include "case/Case.hpp"
#include "particles/FaceTransfer.hpp"
#include "particles/Interpolation.hpp"
#include "particles/Kernels.hpp"
#include "particles/Transfer.hpp"
#include "pressure/PoissonSolver.hpp"

namespace fieldkit::pic3d {

enum class Projection { spectral, centralDifference, none };
// METHODS §2's step, or §2a's advection–reflection (two half steps, two projections).
enum class Splitting { firstOrder, reflection };

struct Settings {
    TransferScheme transfer = TransferScheme::apic;
    double flipRatio = 0.97;
    KernelType kernel = KernelType::quadratic;
    int particlesPerCell = 8;
    std::uint64_t seed = 1;
    AdvectionScheme advection = AdvectionScheme::rk2;
    Projection projection = Projection::spectral;
    Splitting splitting = Splitting::firstOrder;
    int diagnosticsInterval = 1;
    // The pressure solve (METHODS §3a): none for automaticMethod's choice; multigrid's
    // stopping rule.
    std::optional<pressure::PoissonMethod> pressureSolver;
    pressure::SolverControls pressureControls;
    // What the faces beyond a wall hold: no slip with viscosity, free slip without.
    WallSlip wallSlip = WallSlip::free;
    // With walls and nu > 0 the explicit viscous step's stability limit on deltaT.
    std::optional<double> viscousLimit;
};

Settings readSettings(const Case& c);

} // namespace fieldkit::pic3d
