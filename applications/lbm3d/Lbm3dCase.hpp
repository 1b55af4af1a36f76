#pragma once
// lbm3d's case rules, shared by the solver and the utilities: system/lbm3dDict's schema and the
// solids setFields writes (METHODS 4).
#include "case/Dictionary.hpp"
#include "core/Grid.hpp"
#include "initial/SolverApplication.hpp"
#include "initial/StartState.hpp"

namespace fieldkit {

DictionarySchema lbm3dDictSchema(); // Lbm3dDict.cpp

// U and p, and the solid mask of the regions with U = 0 inside solids, and their signed
// distance solidDistance (for interpolated bounce-back) where a region is solid.
StartState lbm3dStartState(const SetFieldsSpec& spec, const Grid& grid, double rho,
                           Spectral* spectral);

SolverApplication describeLbm3d(); // for applications/Registry.cpp

} // namespace fieldkit
