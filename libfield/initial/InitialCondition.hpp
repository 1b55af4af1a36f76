#pragma once
// The initial conditions setFields knows (METHODS §7 for the formulas), as plain parameter
// structs: what [initial] and [ring.NAME] of system/setFieldsDict say, already checked.
// Periodic patterns are scaled to the box: X_a = 2π (x_a − origin_a) / L_a.
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "core/Vec3.hpp"

namespace fieldkit {

enum class InitialType {
    uniform,         // u = velocity
    taylorGreen2D,   // u = U0 (sin X cos Y, −cos X sin Y, 0)
    taylorGreen3D,   // u = U0 (sin X cos Y cos Z, −cos X sin Y cos Z, 0), the Re = 1600 form
    abc,             // u = (A sin kZ + C cos kY, B sin kX + A cos kZ, C sin kY + B cos kX)
    shearLayer,      // doubly periodic tanh shear layers with a sinusoidal cross-flow
    vortexRing,      // Gaussian-core rings: ω given, projected, u from ω
    rigidRotation,   // u = Ω × (x − centre), minimum-image separation
    randomSolenoidal // u = ∇ × A, A filtered white noise: a random field with a peaked spectrum
};

std::string_view toString(InitialType type);
std::optional<InitialType> initialTypeFromName(std::string_view name);

// A ring of radius R about `centre` in the plane normal to `axis` (unit), with the Gaussian core
// ω = Γ/(π δ²) exp(−r²/δ²) e_θ, e_θ = axis × ρ̂, r the distance from the core circle. With Γ > 0
// the ring moves along +axis.
struct VortexRingSpec {
    double radius = 1;
    double delta = 0.2;
    double circulation = 1;
    Vec3 centre = Vec3::Zero();
    Vec3 axis = Vec3::UnitZ();
};

struct InitialCondition {
    InitialType type = InitialType::uniform;
    Vec3 velocity = Vec3::Zero();         // uniform
    double U0 = 1;                        // taylorGreen2D/3D, shearLayer
    double A = 1, B = 1, C = 1;           // abc
    int k = 1;                            // abc: mode number, the wavenumber is 2π k / L
    double thickness = 1.0 / 30;          // shearLayer: tanh width as a fraction of the box height
    double perturbation = 0.05;           // shearLayer: cross-flow amplitude relative to U0
    int mode = 1;                         // shearLayer: cross-flow mode number along x
    Vec3 angularVelocity = Vec3::UnitZ(); // rigidRotation
    Vec3 centre = Vec3::Zero();           // rigidRotation (the box centre unless set)
    double k0 = 4;          // randomSolenoidal: spectrum peak, in units of 2π/L (largest edge)
    double energy = 0.5;    // randomSolenoidal: kinetic energy ½⟨|u|²⟩
    std::uint64_t seed = 1; // randomSolenoidal
    std::vector<VortexRingSpec> rings; // vortexRing
};

} // namespace fieldkit
