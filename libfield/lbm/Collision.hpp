#pragma once
// The collision operators of METHODS §4 applied to one node's populations in place:
// f ← f*. BGK, TRT (with the split Guo term), regularized (Latt & Chopard) and none (Ω = 0).
#include <string_view>

#include "lbm/Equilibrium.hpp"

namespace fieldkit::lbm {

enum class CollisionModel { bgk, trt, regularized, none };

std::string_view toString(CollisionModel m);

// Relaxation rates in lattice units: ω⁺ = 1/τ (τ⁺ for TRT), ω⁻ from the magic Λ.
struct Relaxation {
    double tau = 1;
    double omegaPlus = 1;
    double omegaMinus = 1;

    static Relaxation fromTau(double tau, double trtMagic) {
        // Λ = (τ⁺ − ½)(τ⁻ − ½)
        const double tauMinus = 0.5 + trtMagic / (tau - 0.5);
        return {tau, 1.0 / tau, 1.0 / tauMinus};
    }
};

// g: the body acceleration in lattice units (F = ρ g); ignored when Forced is false.
template <class L, CollisionModel M, bool Forced>
[[gnu::always_inline]] inline void collide(double* f, const Relaxation& r, const double* g) {
    constexpr int Q = L::Q;
    if constexpr (M == CollisionModel::none) {
        (void)f, (void)r, (void)g;
        return;
    } else {
        const double zero[3] = {0, 0, 0};
        const NodeMoments m = nodeMoments<L>(f, Forced ? g : zero);
        const double* u = m.u;
        const double usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
        const double F[3] = {m.rho * g[0], m.rho * g[1], m.rho * g[2]};
        double feq[Q];
        forEachDirection<Q>([&](auto qc) __attribute__((always_inline)) {
            constexpr int q = decltype(qc)::value;
            feq[q] = equilibrium<L, q>(m.rho, u, usq);
        });

        if constexpr (M == CollisionModel::bgk) {
            const double w = r.omegaPlus, forceFactor = 1.0 - 0.5 * r.omegaPlus;
            forEachDirection<Q>([&](auto qc) __attribute__((always_inline)) {
                constexpr int q = decltype(qc)::value;
                f[q] -= w * (f[q] - feq[q]);
                if constexpr (Forced) f[q] += forceFactor * guoSource<L, q>(u, F);
            });
        } else if constexpr (M == CollisionModel::trt) {
            const double wp = r.omegaPlus, wm = r.omegaMinus;
            const double sp = 1.0 - 0.5 * wp, sm = 1.0 - 0.5 * wm;
            // Rest direction: only the even part.
            f[0] -= wp * (f[0] - feq[0]);
            if constexpr (Forced) f[0] += sp * guoSource<L, 0>(u, F);
            forEachDirection<(Q - 1) / 2>([&](auto pc) __attribute__((always_inline)) {
                constexpr int q = 2 * decltype(pc)::value + 1;
                const double plus = 0.5 * (f[q] + f[q + 1]), minus = 0.5 * (f[q] - f[q + 1]);
                const double eqPlus = 0.5 * (feq[q] + feq[q + 1]);
                const double eqMinus = 0.5 * (feq[q] - feq[q + 1]);
                double dPlus = -wp * (plus - eqPlus), dMinus = -wm * (minus - eqMinus);
                if constexpr (Forced) {
                    const double s = guoSource<L, q>(u, F), sBar = guoSource<L, q + 1>(u, F);
                    dPlus += sp * 0.5 * (s + sBar);
                    dMinus += sm * 0.5 * (s - sBar);
                }
                f[q] += dPlus + dMinus;
                f[q + 1] += dPlus - dMinus;
            });
        } else { // regularized
            // Π^neq = Σ c c (f − f^eq), then f − f^eq ← w/(2c_s⁴) (c c − c_s² I) : Π^neq, plus
            // the first-order part w c·J^neq/c_s², J^neq = Σ c (f − f^eq) = −F/2, which a force
            // leaves and without which the step would not add exactly F to the momentum.
            double p[6] = {0, 0, 0, 0, 0, 0}; // xx yy zz xy yz zx
            const double jneq[3] = {-0.5 * F[0], -0.5 * F[1], -0.5 * F[2]};
            (void)jneq;
            forEachDirection<Q>([&](auto qc) __attribute__((always_inline)) {
                constexpr int q = decltype(qc)::value;
                const double d = f[q] - feq[q];
                const double cx = L::c[q][0], cy = L::c[q][1], cz = L::c[q][2];
                p[0] += cx * cx * d, p[1] += cy * cy * d, p[2] += cz * cz * d;
                p[3] += cx * cy * d, p[4] += cy * cz * d, p[5] += cz * cx * d;
            });
            const double trace = (p[0] + p[1] + p[2]) * cs2;
            const double keep = 1.0 - r.omegaPlus, forceFactor = 1.0 - 0.5 * r.omegaPlus;
            forEachDirection<Q>([&](auto qc) __attribute__((always_inline)) {
                constexpr int q = decltype(qc)::value;
                const double cx = L::c[q][0], cy = L::c[q][1], cz = L::c[q][2];
                const double contraction = cx * cx * p[0] + cy * cy * p[1] + cz * cz * p[2] +
                                           2.0 * (cx * cy * p[3] + cy * cz * p[4] + cz * cx * p[5]);
                double fneq = L::w[q] * 4.5 * (contraction - trace);
                if constexpr (Forced)
                    fneq += L::w[q] * 3.0 * (cx * jneq[0] + cy * jneq[1] + cz * jneq[2]);
                f[q] = feq[q] + keep * fneq;
                if constexpr (Forced) f[q] += forceFactor * guoSource<L, q>(u, F);
            });
        }
    }
}

} // namespace fieldkit::lbm
