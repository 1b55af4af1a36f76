#include "initial/PoissonPressure.hpp"

#include <array>

#include "core/Loop.hpp"
#include "spectral/Spectral.hpp"

namespace fieldkit {

void poissonPressure(Spectral& spectral, const VectorField& U, double rho, ScalarField& p) {
    const Grid& g = spectral.grid();
    // grad[j](i, j, k, a) = ∂_a u_j
    std::array<VectorField, 3> grad{VectorField(g, 3), VectorField(g, 3), VectorField(g, 3)};
    ScalarField component(g, 1);
    for (int j = 0; j < 3; ++j) {
        parallelFor(g.global(), [&](int x, int y, int z) { component(x, y, z) = U(x, y, z, j); });
        spectral.gradient(component, grad[std::size_t(j)]);
    }
    ScalarField source(g, 1);
    parallelFor(g.global(), [&](int i, int j, int k) {
        double s = 0;
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b)
                s += grad[std::size_t(b)](i, j, k, a) * grad[std::size_t(a)](i, j, k, b);
        source(i, j, k) = -rho * s;
    });
    spectral.solvePoisson(source, p);
}

} // namespace fieldkit
