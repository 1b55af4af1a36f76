#pragma once
// vortex3d's case rules, shared by the solver and the utilities: system/vortex3dDict's schema
// and the vortex particles setFields writes (METHODS 5).
#include "case/Dictionary.hpp"
#include "core/Grid.hpp"
#include "initial/SolverApplication.hpp"
#include "initial/StartState.hpp"

namespace fieldkit {

DictionarySchema vortex3dDictSchema(); // Vortex3dDict.cpp

// U and p, omega = ∇ × U (spectral on a periodic box) and one particle per cell at its centre
// with alpha = ω ΔV, mass = ρ ΔV, v = U.
StartState vortex3dStartState(const SetFieldsSpec& spec, const Grid& grid, double rho,
                              Spectral* spectral);

SolverApplication describeVortex3d(); // for applications/Registry.cpp

} // namespace fieldkit
