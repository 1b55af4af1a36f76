#pragma once
// The pressure of a divergence-free velocity where no closed form is known: the solution of
// ∇²p = −ρ ∂_i u_j ∂_j u_i (the divergence of Euler's momentum equation), mean-free, by
// spectral derivatives on a periodic box (products formed on the grid, not dealiased).
#include "core/Field.hpp"

namespace fieldkit {

class Spectral;

void poissonPressure(Spectral& spectral, const VectorField& U, double rho, ScalarField& p);

} // namespace fieldkit
