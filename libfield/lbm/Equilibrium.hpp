#pragma once
// The pointwise maths of METHODS §4 for one node: moments, equilibrium and the Guo forcing term.
// Lattice units; `f` is the node's Q populations, `F` the force density ρ g.
#include "lbm/Lattice.hpp"

namespace fieldkit::lbm {

// ρ and ρu = Σ c f + F/2 of one node.
struct NodeMoments {
    double rho;
    double u[3];
};

template <class L>
[[gnu::always_inline]] inline NodeMoments nodeMoments(const double* f, const double* g) {
    double rho = 0, jx = 0, jy = 0, jz = 0;
    forEachDirection<L::Q>([&](auto qc) __attribute__((always_inline)) {
        constexpr int q = decltype(qc)::value;
        rho += f[q];
        jx += L::c[q][0] * f[q];
        jy += L::c[q][1] * f[q];
        jz += L::c[q][2] * f[q];
    });
    const double inv = 1.0 / rho;
    // F = ρ g, so (Σ c f + F/2)/ρ = Σ c f/ρ + g/2.
    return {rho, {jx * inv + 0.5 * g[0], jy * inv + 0.5 * g[1], jz * inv + 0.5 * g[2]}};
}

// Direction q is a template argument so that c_q and w_q are constants in the kernels.
// f_q^eq = w_q ρ (1 + c·u/c_s² + (c·u)²/(2c_s⁴) − u·u/(2c_s²)).
template <class L, int q>
[[gnu::always_inline]] inline double equilibrium(double rho, const double* u, double usq) {
    const double cu = L::c[q][0] * u[0] + L::c[q][1] * u[1] + L::c[q][2] * u[2];
    return L::w[q] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * usq);
}

// S_q = w_q [ (c − u)/c_s² + (c·u) c/c_s⁴ ] · F.
template <class L, int q>
[[gnu::always_inline]] inline double guoSource(const double* u, const double* F) {
    const double cu = L::c[q][0] * u[0] + L::c[q][1] * u[1] + L::c[q][2] * u[2];
    constexpr double cx = L::c[q][0], cy = L::c[q][1], cz = L::c[q][2];
    return L::w[q] * ((3.0 * (cx - u[0]) + 9.0 * cu * cx) * F[0] +
                      (3.0 * (cy - u[1]) + 9.0 * cu * cy) * F[1] +
                      (3.0 * (cz - u[2]) + 9.0 * cu * cz) * F[2]);
}

} // namespace fieldkit::lbm

namespace fieldkit::lbm {

// The same for a direction known only at run time (moments, output).
template <class L>
[[gnu::always_inline]] inline double equilibrium(int q, double rho, const double* u, double usq) {
    double value = 0;
    forEachDirection<L::Q>([&](auto qc) __attribute__((always_inline)) {
        if (decltype(qc)::value == q) value = equilibrium<L, decltype(qc)::value>(rho, u, usq);
    });
    return value;
}

} // namespace fieldkit::lbm
