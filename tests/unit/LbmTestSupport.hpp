#pragma once
// Small lattice-unit cases and comparisons shared by the lattice Boltzmann unit tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/Field.hpp"
#include "lbm/LatticeBoltzmann.hpp"

namespace fieldkit::lbmtest {

using namespace fieldkit::lbm;

inline LatticeFaces periodicFaces() { return {}; }

inline LatticeFace face(BoundaryKind kind, std::array<double, 3> u = {0, 0, 0}) {
    LatticeFace f;
    f.kind = kind;
    f.velocity = u;
    return f;
}

// A lattice-unit grid (dx = 1) whose faces say which axes are periodic.
inline Grid latticeGrid(Index3 n, const LatticeFaces& faces) {
    std::array<FaceCondition, 6> fc{};
    for (int f = 0; f < 6; ++f) fc[std::size_t(f)].kind = faces[std::size_t(f)].kind;
    return Grid(n, Vec3::Zero(), Vec3(n[0], n[1], n[2]), fc);
}

inline LbmSettings settingsOf(LatticeType lattice, CollisionModel collision, double tau,
                              std::array<double, 3> g = {0, 0, 0},
                              Precision precision = Precision::float64,
                              Streaming streaming = Streaming::twoLattice) {
    LbmSettings s;
    s.lattice = lattice;
    s.collision = collision;
    s.relaxation = Relaxation::fromTau(tau, 3.0 / 16.0);
    s.g = g;
    s.precision = precision;
    s.streaming = streaming;
    return s;
}

constexpr Streaming streamings[] = {Streaming::twoLattice, Streaming::inPlace};

inline std::string toString(Streaming s) {
    return s == Streaming::inPlace ? "inPlace" : "twoLattice";
}

inline VectorField randomVelocity(const Grid& g, double amplitude, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-amplitude, amplitude);
    VectorField v = makeVectorField(g);
    for (std::int64_t n = 0; n < v.size(); ++n) v.data()[n] = u(rng);
    return v;
}

inline double maxAbs(const VectorField& a) {
    double m = 0;
    for (std::int64_t n = 0; n < a.size(); ++n) m = std::max(m, std::abs(a.data()[n]));
    return m;
}

inline double maxDifference(const VectorField& a, const VectorField& b) {
    double m = 0;
    for (std::int64_t n = 0; n < a.size(); ++n)
        m = std::max(m, std::abs(a.data()[n] - b.data()[n]));
    return m;
}

// The largest change of one velocity component.
inline double maxDifference(const VectorField& a, const VectorField& b, int component) {
    double m = 0;
    for (std::int64_t n = 0; n < a.componentSize(); ++n)
        m = std::max(m, std::abs(a.component(component)[n] - b.component(component)[n]));
    return m;
}

inline std::string caseName(LatticeType l, CollisionModel c, Streaming s) {
    return std::string(latticeInfo(l).name) + " " + std::string(toString(c)) + " " + toString(s);
}

// Steps a channel flow along x until u_x changes by less than 1e-15 per step (checked every 200
// steps), leaving the velocity in u and, when given, the stress; a test failure after 400000.
inline void runToSteadyChannel(LatticeBoltzmann& lbm, VectorField& u,
                               Field<double>* stress = nullptr) {
    const Grid& g = u.grid();
    ScalarField rho = makeScalarField(g);
    VectorField previous = makeVectorField(g);
    for (int s = 1;; ++s) {
        lbm.step();
        if (s % 200 == 0) {
            lbm.moments(rho, previous, nullptr);
            lbm.step();
            lbm.moments(rho, u, stress);
            if (maxDifference(u, previous, 0) < 1e-15) return;
        }
        if (s > 400000) {
            ADD_FAILURE() << "no steady state: the velocity still changes by "
                          << maxDifference(u, previous, 0) << " per step";
            return;
        }
    }
}

// A run's fluid populations f_q(i, j, k) (q slowest, x fastest) and obstacle force, to compare
// runs bit for bit.
struct RunState {
    std::vector<double> populations;
    Vec3 force = Vec3::Zero();
    std::int64_t bytes = 0;

    explicit RunState(const LatticeBoltzmann& lbm, Index3 n) {
        for (int q = 0; q < lbm.lattice().Q; ++q)
            for (int k = 0; k < n[2]; ++k)
                for (int j = 0; j < n[1]; ++j)
                    for (int i = 0; i < n[0]; ++i)
                        if (lbm.isFluid(i, j, k)) populations.push_back(lbm.population(q, i, j, k));
        force = lbm.obstacleForce();
        bytes = lbm.populationBytes();
    }
    bool bitIdentical(const RunState& o) const {
        return populations.size() == o.populations.size() &&
               std::memcmp(populations.data(), o.populations.data(),
                           populations.size() * sizeof(double)) == 0 &&
               std::memcmp(force.data(), o.force.data(), 3 * sizeof(double)) == 0;
    }
};

} // namespace fieldkit::lbmtest
