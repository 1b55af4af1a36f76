// Properties of the lattice Boltzmann library (METHODS §4): conservation to round-off, the
// viscosity and convergence order of decaying Taylor-Green flow, exact TRT Poiseuille flow,
// collisionless recurrence, mirror symmetry of the lid-driven cube, obstacle force balance;
// each for both streamings (two lattices and in place), which must also agree bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numeric>
#include <random>

#include "LbmTestSupport.hpp"

using namespace fieldkit;
using namespace fieldkit::lbm;
using namespace fieldkit::lbmtest;

namespace {

constexpr double pi = 3.141592653589793;

} // namespace

TEST(Lattice, WeightsGiveIsotropicMomentsUpToSecondOrder) {
    for (LatticeType t : {LatticeType::D3Q19, LatticeType::D3Q27}) {
        const LatticeInfo L = latticeInfo(t);
        double w0 = 0, w1[3] = {0, 0, 0}, w2[3][3] = {};
        for (int q = 0; q < L.Q; ++q) {
            w0 += L.w[q];
            for (int a = 0; a < 3; ++a) {
                w1[a] += L.w[q] * L.c[q][a];
                for (int b = 0; b < 3; ++b) w2[a][b] += L.w[q] * L.c[q][a] * L.c[q][b];
            }
            for (int a = 0; a < 3; ++a) EXPECT_EQ(L.c[opposite(q)][a], -L.c[q][a]);
        }
        EXPECT_NEAR(w0, 1.0, 1e-15) << L.name;
        for (int a = 0; a < 3; ++a) {
            EXPECT_NEAR(w1[a], 0.0, 1e-15) << L.name;
            for (int b = 0; b < 3; ++b) EXPECT_NEAR(w2[a][b], a == b ? cs2 : 0.0, 1e-15);
        }
    }
}

// A box with a periodic x axis, a wall below, a lid moving along x and z above, and walls in z:
// bounce-back and the tangential lid keep Σ f to round-off for every lattice and collision.
// (Where two moving walls meet, a link through the edge takes one wall's velocity and the mass
// is not conserved exactly; a single lid is the case the rule is made for.)
TEST(LbmConservation, MassConservedToRoundOffWithPeriodicWallAndMovingWallFaces) {
    LatticeFaces faces{};
    faces[ymin] = face(BoundaryKind::wall);
    faces[ymax] = face(BoundaryKind::movingWall, {0.05, 0, 0.03});
    faces[zmin] = face(BoundaryKind::wall);
    faces[zmax] = face(BoundaryKind::wall);
    const Grid g = latticeGrid({12, 10, 8}, faces);
    const int steps = 200;
    for (Streaming st : streamings)
        for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27})
            for (CollisionModel c : {CollisionModel::bgk, CollisionModel::trt,
                                     CollisionModel::regularized, CollisionModel::none}) {
                auto lbm = LatticeBoltzmann::create(
                    g, faces, nullptr, settingsOf(l, c, 0.7, {0, 0, 0}, Precision::float64, st));
                lbm->initialiseEquilibrium(nullptr, randomVelocity(g, 0.05, 3));
                const double m0 = lbm->totalMass();
                for (int s = 0; s < steps; ++s) lbm->step();
                // Each step adds round-off of the order of eps per population sum: steps * 1e-15
                // relative bounds it with a wide margin; a single lost link would be ~1e-4.
                EXPECT_NEAR(lbm->totalMass() / m0, 1.0, steps * 1e-15) << caseName(l, c, st);
            }
}

TEST(LbmConservation, MomentumConservedOnPeriodicBoxWithoutForce) {
    const Grid g = latticeGrid({10, 12, 9}, periodicFaces());
    for (Streaming st : streamings)
        for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27})
            for (CollisionModel c :
                 {CollisionModel::bgk, CollisionModel::trt, CollisionModel::regularized}) {
                auto lbm = LatticeBoltzmann::create(
                    g, periodicFaces(), nullptr,
                    settingsOf(l, c, 0.6, {0, 0, 0}, Precision::float64, st));
                lbm->initialiseEquilibrium(nullptr, randomVelocity(g, 0.05, 5));
                const Vec3 p0 = lbm->totalMomentum();
                for (int s = 0; s < 200; ++s) lbm->step();
                // Round-off of sums of 1080 nodes * Q values of size ~0.05: far below 1e-12.
                EXPECT_LT((lbm->totalMomentum() - p0).norm(), 1e-12) << caseName(l, c, st);
            }
}

// Guo forcing adds exactly F = ρ g per node and step to the momentum of a periodic box.
TEST(LbmConservation, ForcedPeriodicBoxGainsMomentumAtTheBodyForceRate) {
    const Grid g = latticeGrid({8, 6, 5}, periodicFaces());
    const std::array<double, 3> acc{1e-5, -2e-5, 3e-5};
    for (Streaming st : streamings)
        for (CollisionModel c :
             {CollisionModel::bgk, CollisionModel::trt, CollisionModel::regularized}) {
            auto lbm = LatticeBoltzmann::create(
                g, periodicFaces(), nullptr,
                settingsOf(LatticeType::D3Q19, c, 0.9, acc, Precision::float64, st));
            lbm->initialiseEquilibrium(nullptr, randomVelocity(g, 0.02, 9));
            const double mass = lbm->totalMass();
            const Vec3 p0 = lbm->totalMomentum();
            const int steps = 100;
            for (int s = 0; s < steps; ++s) lbm->step();
            const Vec3 expected = p0 + steps * mass * Vec3(acc[0], acc[1], acc[2]);
            EXPECT_LT((lbm->totalMomentum() - expected).norm(), 1e-13)
                << toString(c) << " " << toString(st);
        }
}

namespace {

// Decaying 2D Taylor-Green flow on an N x N x 1 periodic lattice (METHODS §7 in lattice units,
// box side N, k = 2π/N): u = U sin kx cos ky, v = −U cos kx sin ky, ρ = 1 + p/c_s².
struct TaylorGreen {
    int N;
    double U;
    double k() const { return 2 * pi / N; }
    double x(int i) const { return k() * (i + 0.5); }

    void initial(const Grid& g, ScalarField& rho, VectorField& u) const {
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i) {
                u(i, j, 0, 0) = U * std::sin(x(i)) * std::cos(x(j));
                u(i, j, 0, 1) = -U * std::cos(x(i)) * std::sin(x(j));
                u(i, j, 0, 2) = 0;
                const double p = U * U / 4 * (std::cos(2 * x(i)) + std::cos(2 * x(j)));
                rho(i, j, 0) = 1.0 + p / cs2;
            }
        (void)g;
    }
    // The amplitude of the u mode: the projection of u on sin kx cos ky.
    double amplitude(const VectorField& u) const {
        double num = 0, den = 0;
        for (int j = 0; j < N; ++j)
            for (int i = 0; i < N; ++i) {
                const double m = std::sin(x(i)) * std::cos(x(j));
                num += u(i, j, 0, 0) * m;
                den += m * m;
            }
        return num / den;
    }
};

// The viscosity from a least-squares fit of ln A(t) = a − 2 ν k² t over [t0, t1].
double measuredViscosity(LatticeType l, CollisionModel c, double tau, Streaming streaming,
                         Precision precision = Precision::float64) {
    const TaylorGreen tg{64, 0.05};
    const Grid g = latticeGrid({64, 64, 1}, periodicFaces());
    auto lbm = LatticeBoltzmann::create(g, periodicFaces(), nullptr,
                                        settingsOf(l, c, tau, {0, 0, 0}, precision, streaming));
    ScalarField rho = makeScalarField(g);
    VectorField u = makeVectorField(g);
    tg.initial(g, rho, u);
    lbm->initialiseEquilibrium(&rho, u);
    const double nu = cs2 * (tau - 0.5), rate = 2 * nu * tg.k() * tg.k();
    const int t0 = 200, t1 = t0 + int(1.0 / rate); // past the acoustic transient, one e-fold
    double st = 0, sy = 0, stt = 0, sty = 0;
    int n = 0;
    for (int t = 1; t <= t1; ++t) {
        lbm->step();
        if (t >= t0 && t % 10 == 0) {
            lbm->moments(rho, u, nullptr);
            const double y = std::log(tg.amplitude(u));
            st += t, sy += y, stt += double(t) * t, sty += t * y, ++n;
        }
    }
    const double slope = (n * sty - st * sy) / (n * stt - st * st);
    return -slope / (2 * tg.k() * tg.k());
}

} // namespace

TEST(LbmTaylorGreen, MeasuredViscosityWithinHalfPercentOfTheory) {
    for (Streaming st : streamings)
        for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27})
            for (CollisionModel c : {CollisionModel::bgk, CollisionModel::trt})
                for (double tau : {0.6, 0.8, 1.0}) {
                    const double theory = cs2 * (tau - 0.5);
                    const double measured = measuredViscosity(l, c, tau, st);
                    EXPECT_NEAR(measured / theory, 1.0, 0.005)
                        << caseName(l, c, st) << " tau " << tau << ": nu " << measured;
                }
}

// FP32 storage holds f − w and computes in float (libfield/lbm/Storage.hpp): the decay rate
// is as exact as in FP64.
TEST(LbmFloatStorage, MeasuredViscosityWithinHalfPercentOfTheory) {
    for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27})
        for (CollisionModel c : {CollisionModel::bgk, CollisionModel::trt})
            for (double tau : {0.6, 0.8, 1.0}) {
                const double theory = cs2 * (tau - 0.5);
                const double measured =
                    measuredViscosity(l, c, tau, Streaming::inPlace, Precision::float32);
                EXPECT_NEAR(measured / theory, 1.0, 0.005)
                    << caseName(l, c, Streaming::inPlace) << " float tau " << tau << ": nu "
                    << measured;
            }
}

// Each step rounds every stored deviation f − w to float, and the float collision rounds a few
// times at the size of the deviations (ρ − 1 and the equilibria in deviation form), so the mass
// changes per step by at most a few float ulps of Σ |f − w|, not of Σ f: 4 ε steps Σ|f − w| / m
// bounds it (measured: 4e-9 and 7e-10 against 1.9e-5). Stored as f, the same bound would be 26
// times wider here (Σ f / Σ |f − w| at U = 0.05), and float arithmetic on f drifted past this
// one (3.5e-5 in 2000 steps, docs/performance/lbm3d.md).
TEST(LbmFloatStorage, MassChangeBoundedByFloatRoundOffOfTheDeviations) {
    const TaylorGreen tg{64, 0.05};
    const Grid g = latticeGrid({64, 64, 1}, periodicFaces());
    for (Streaming st : streamings)
        for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27}) {
            auto lbm = LatticeBoltzmann::create(
                g, periodicFaces(), nullptr,
                settingsOf(l, CollisionModel::trt, 0.8, {0, 0, 0}, Precision::float32, st));
            ScalarField rho = makeScalarField(g);
            VectorField u = makeVectorField(g);
            tg.initial(g, rho, u);
            lbm->initialiseEquilibrium(&rho, u);
            const LatticeInfo L = lbm->lattice();
            double deviations = 0;
            for (int q = 0; q < L.Q; ++q)
                for (int j = 0; j < 64; ++j)
                    for (int i = 0; i < 64; ++i)
                        deviations += std::abs(lbm->population(q, i, j, 0) - L.w[q]);
            const double m0 = lbm->totalMass();
            const int steps = 2000;
            for (int s = 0; s < steps; ++s) lbm->step();
            const double bound = 4 * std::ldexp(1.0, -24) * steps * deviations / m0;
            EXPECT_LE(std::abs(lbm->totalMass() / m0 - 1.0), bound)
                << caseName(l, CollisionModel::trt, st) << " bound " << bound;
            EXPECT_LT(deviations, m0 / 10); // the deviations are small: the point of the shift
        }
}

TEST(LbmTaylorGreen, VelocityErrorConvergesAtSecondOrderUnderDiffusiveScaling) {
    for (Streaming st : streamings)
        for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27}) {
            const double tau = 0.8, nu = cs2 * (tau - 0.5);
            std::vector<double> errors;
            for (int N : {16, 32, 64}) {
                const TaylorGreen tg{N, 0.04 * 16.0 / N}; // lattice velocity ∝ 1/N
                const Grid g = latticeGrid({N, N, 1}, periodicFaces());
                auto lbm = LatticeBoltzmann::create(
                    g, periodicFaces(), nullptr,
                    settingsOf(l, CollisionModel::bgk, tau, {0, 0, 0}, Precision::float64, st));
                ScalarField rho = makeScalarField(g);
                VectorField u = makeVectorField(g), exact = makeVectorField(g);
                tg.initial(g, rho, u);
                lbm->initialiseEquilibrium(&rho, u);
                const int steps = 32 * (N / 16) * (N / 16); // the same physical time
                for (int s = 0; s < steps; ++s) lbm->step();
                lbm->moments(rho, u, nullptr);
                tg.initial(g, rho, exact);
                const double decay = std::exp(-2 * nu * tg.k() * tg.k() * steps);
                double num = 0, den = 0;
                for (std::int64_t n = 0; n < u.size(); ++n) {
                    num += std::pow(u.data()[n] - decay * exact.data()[n], 2);
                    den += std::pow(decay * exact.data()[n], 2);
                }
                errors.push_back(std::sqrt(num / den));
            }
            for (int r = 0; r + 1 < int(errors.size()); ++r) {
                const double order = std::log2(errors[std::size_t(r)] / errors[std::size_t(r) + 1]);
                EXPECT_GE(order, 1.8)
                    << caseName(l, CollisionModel::bgk, st) << " errors " << errors[std::size_t(r)]
                    << " -> " << errors[std::size_t(r) + 1];
            }
        }
}

namespace {

// Force-driven channel between walls at y = 0 and y = H (nodes at y_j = j + ½), run until
// the streamwise velocity changes by less than 1e-15 per step (the cross-stream components
// are round-off noise of a few 1e-15 that never settles further; stricter than 1e-14: the slowest
// mode decays at π²ν/H² per step, so a step change δ leaves an error of about δ H²/(π²ν), 4e-12 for
// δ = 1e-14 at τ = 0.6); returns the largest error against g y (H − y)/(2ν) relative to u_max.
struct ChannelResult {
    double error;
    VectorField u;
    Field<double> stress;
};

ChannelResult poiseuille(CollisionModel c, double tau, int H, LatticeType l, Streaming st) {
    LatticeFaces faces{};
    faces[ymin] = face(BoundaryKind::wall);
    faces[ymax] = face(BoundaryKind::wall);
    const Grid g = latticeGrid({1, H, 1}, faces);
    const double nu = cs2 * (tau - 0.5), umax = 0.05, acc = 8 * nu * umax / (H * H);
    auto lbm = LatticeBoltzmann::create(g, faces, nullptr,
                                        settingsOf(l, c, tau, {acc, 0, 0}, Precision::float64, st));
    VectorField u = makeVectorField(g);
    Field<double> stress(g, 6);
    lbm->initialiseEquilibrium(nullptr, u);
    runToSteadyChannel(*lbm, u, &stress);
    double error = 0;
    for (int j = 0; j < H; ++j) {
        const double y = j + 0.5, exact = acc * y * (H - y) / (2 * nu);
        error = std::max(error, std::abs(u(0, j, 0, 0) - exact) / umax);
    }
    return {error, u, stress};
}

} // namespace

TEST(LbmPoiseuille, TrtWithMagicThreeSixteenthsIsExact) {
    for (Streaming st : streamings)
        for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27})
            for (double tau : {0.6, 1.0, 2.0}) {
                const ChannelResult r = poiseuille(CollisionModel::trt, tau, 12, l, st);
                EXPECT_LE(r.error, 1e-10) << caseName(l, CollisionModel::trt, st) << " tau " << tau;
            }
}

TEST(LbmPoiseuille, TrtStressIsTheExactShearStress) {
    // σ_xy = ρ ν du/dy = ρ g (H/2 − y) for the exact profile (ρ = 1 + O(u²) here).
    const int H = 12;
    const double tau = 0.8, nu = cs2 * (tau - 0.5), acc = 8 * nu * 0.05 / (H * H);
    for (Streaming st : streamings) {
        const ChannelResult r = poiseuille(CollisionModel::trt, tau, H, LatticeType::D3Q19, st);
        for (int j = 0; j < H; ++j) {
            const double exact = acc * (H / 2.0 - (j + 0.5));
            EXPECT_NEAR(r.stress(0, j, 0, 3), exact, 1e-6 * acc * H) << toString(st) << " j " << j;
        }
    }
}

TEST(LbmPoiseuille, BgkConvergesAtSecondOrderAtFixedTau) {
    for (Streaming st : streamings) {
        std::vector<double> errors;
        for (int H : {8, 16, 32})
            errors.push_back(poiseuille(CollisionModel::bgk, 0.9, H, LatticeType::D3Q19, st).error);
        for (int r = 0; r < 2; ++r) {
            EXPECT_GT(errors[std::size_t(r)], 1e-8); // BGK is not exact: the order is measurable
            EXPECT_GE(std::log2(errors[std::size_t(r)] / errors[std::size_t(r) + 1]), 1.8)
                << toString(st) << " " << errors[std::size_t(r)] << " -> "
                << errors[std::size_t(r) + 1];
        }
    }
}

TEST(LbmCollisionless, PopulationsReturnBitIdenticalAfterLcmSteps) {
    const Index3 n{4, 6, 5};
    const int period = std::lcm(std::lcm(n[0], n[1]), n[2]);
    const Grid g = latticeGrid(n, periodicFaces());
    for (Streaming st : streamings)
        for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27})
            for (Precision p : {Precision::float64, Precision::float32}) {
                auto lbm = LatticeBoltzmann::create(
                    g, periodicFaces(), nullptr,
                    settingsOf(l, CollisionModel::none, 0.8, {0, 0, 0}, p, st));
                const int Q = lbm->lattice().Q;
                std::mt19937_64 rng(7);
                std::uniform_real_distribution<double> r(0.0, 1.0);
                std::vector<double> start;
                for (int q = 0; q < Q; ++q)
                    for (int k = 0; k < n[2]; ++k)
                        for (int j = 0; j < n[1]; ++j)
                            for (int i = 0; i < n[0]; ++i) {
                                lbm->setPopulation(q, i, j, k, r(rng));
                                start.push_back(lbm->population(q, i, j, k));
                            }
                auto snapshot = [&] {
                    std::vector<double> now;
                    for (int q = 0; q < Q; ++q)
                        for (int k = 0; k < n[2]; ++k)
                            for (int j = 0; j < n[1]; ++j)
                                for (int i = 0; i < n[0]; ++i)
                                    now.push_back(lbm->population(q, i, j, k));
                    return now;
                };
                // Half way (an odd step: the in-place lattice is read in its shifted state) the
                // populations have moved.
                const int half = period / 2 + 1;
                for (int s = 0; s < half; ++s) lbm->step();
                EXPECT_NE(snapshot(), start);
                for (int s = half; s < period; ++s) lbm->step();
                const auto end = snapshot();
                EXPECT_EQ(std::memcmp(end.data(), start.data(), start.size() * sizeof(double)), 0)
                    << caseName(l, CollisionModel::none, st);
            }
}

// The steady lid-driven cube at Re = 100 (lid ymax moving along x): the flow is symmetric
// about the mid-plane z = nz/2, U(x, y, z) = M U(x, y, nz − z) with M flipping u_z.
TEST(LbmLidDrivenCube, SteadyFlowIsMirrorSymmetricAboutTheMidPlane) {
    const int N = 16;
    const double lid = 0.1, nu = lid * N / 100.0, tau = 0.5 + nu / cs2;
    LatticeFaces faces{};
    for (int f = 0; f < 6; ++f) faces[std::size_t(f)] = face(BoundaryKind::wall);
    faces[ymax] = face(BoundaryKind::movingWall, {lid, 0, 0});
    const Grid g = latticeGrid({N, N, N}, faces);
    for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27})
        for (Streaming st : streamings) {
            auto lbm = LatticeBoltzmann::create(
                g, faces, nullptr,
                settingsOf(l, CollisionModel::trt, tau, {0, 0, 0}, Precision::float64, st));
            ScalarField rho = makeScalarField(g);
            VectorField u = makeVectorField(g), previous = makeVectorField(g);
            lbm->initialiseEquilibrium(nullptr, u);
            const int interval = 500;
            double change = 1;
            for (int s = 0; s < 40 && change > 1e-9 * lid; ++s) {
                for (int t = 0; t < interval; ++t) lbm->step();
                lbm->moments(rho, u, nullptr);
                change = maxDifference(u, previous);
                previous = u;
            }
            // Converged: the velocity changes by less than 1e-9 U_lid over 500 steps.
            EXPECT_LE(change, 1e-9 * lid) << caseName(l, CollisionModel::trt, st);
            EXPECT_GT(maxAbs(u), 0.1 * lid);
            double asymmetry = 0;
            for (int k = 0; k < N; ++k)
                for (int j = 0; j < N; ++j)
                    for (int i = 0; i < N; ++i)
                        for (int a = 0; a < 3; ++a) {
                            const double mirrored = (a == 2 ? -1 : 1) * u(i, j, N - 1 - k, a);
                            asymmetry = std::max(asymmetry, std::abs(u(i, j, k, a) - mirrored));
                        }
            EXPECT_LE(asymmetry, 1e-11 * lid) << caseName(l, CollisionModel::trt, st);
        }
}

// A periodic box driven by a body force past a solid block: at steady state the momentum
// exchange on the block balances the body force on the fluid.
TEST(LbmObstacle, MomentumExchangeBalancesTheBodyForceAtSteadyState) {
    const Grid g = latticeGrid({16, 10, 8}, periodicFaces());
    Field<std::uint8_t> solid(g, 1);
    for (int k = 2; k < 6; ++k)
        for (int j = 3; j < 7; ++j)
            for (int i = 6; i < 10; ++i) solid(i, j, k) = 1;
    const std::array<double, 3> acc{2e-6, 0, 0};
    for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27})
        for (Streaming st : streamings)
            for (CollisionModel c : {CollisionModel::trt, CollisionModel::regularized}) {
                auto lbm = LatticeBoltzmann::create(
                    g, periodicFaces(), &solid, settingsOf(l, c, 0.8, acc, Precision::float64, st));
                VectorField u = makeVectorField(g);
                lbm->initialiseEquilibrium(nullptr, u);
                const double mass = lbm->totalMass();
                for (int s = 0; s < 6000; ++s) lbm->step();
                const Vec3 force = lbm->obstacleForce();
                EXPECT_NEAR(force[0] / (mass * acc[0]), 1.0, 1e-6) << caseName(l, c, st);
                EXPECT_LT(std::abs(force[1]) + std::abs(force[2]), 1e-6 * mass * acc[0]);
            }
}

// The in-place (AA) lattice computes, node by node, the same collision of the same populations
// as the two-lattice one, in the same pack lanes, and its boundary passes the same expressions:
// only the storage differs, so after any number of steps (odd here, so that the in-place
// lattice is read in its shifted state) the populations and the obstacle force agree bit for
// bit, in every lattice, collision model and precision, in half the memory. The case has an inlet,
// an outlet, a wall, a moving lid, a periodic axis, a body force and an obstacle whose rows leave
// spans shorter than a pack.
TEST(LbmStreaming, InPlaceAndTwoLatticeGiveBitIdenticalPopulations) {
    LatticeFaces faces{};
    faces[xmin] = face(BoundaryKind::inlet, {0.02, 0, 0});
    faces[xmax] = face(BoundaryKind::outlet);
    faces[ymin] = face(BoundaryKind::wall);
    faces[ymax] = face(BoundaryKind::movingWall, {0.04, 0, 0.01});
    const Grid g = latticeGrid({19, 9, 6}, faces);
    Field<std::uint8_t> solid(g, 1);
    for (int k = 0; k < 6; ++k)
        for (int j = 2; j < 6; ++j)
            for (int i = 5; i < 8; ++i) solid(i, j, k) = (i + j + k) % 4 != 0;
    const int steps = 37;
    for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27})
        for (CollisionModel c : {CollisionModel::bgk, CollisionModel::trt,
                                 CollisionModel::regularized, CollisionModel::none})
            for (Precision p : {Precision::float64, Precision::float32}) {
                const std::array<double, 3> acc = c == CollisionModel::none
                                                      ? std::array<double, 3>{0, 0, 0}
                                                      : std::array<double, 3>{1e-5, 0, -2e-6};
                std::vector<RunState> runs;
                for (Streaming st : streamings) {
                    auto lbm = LatticeBoltzmann::create(g, faces, &solid,
                                                        settingsOf(l, c, 0.7, acc, p, st));
                    lbm->initialiseEquilibrium(nullptr, randomVelocity(g, 0.03, 11));
                    for (int s = 0; s < steps; ++s) lbm->step();
                    runs.emplace_back(*lbm, g.cells());
                }
                const std::string name = caseName(l, c, Streaming::inPlace) +
                                         (p == Precision::float32 ? " float" : " double");
                EXPECT_TRUE(runs[0].bitIdentical(runs[1])) << name;
                EXPECT_GT(runs[0].force.norm(), 0.0) << name;        // the obstacle is in the flow
                EXPECT_EQ(runs[1].bytes * 2, runs[0].bytes) << name; // one lattice instead of two
            }
}

// The consistent start (issue 20): f = f_eq(ρ, u) − w ρ τ/c_s² Q : S keeps ρ and ρu and carries
// the Chapman–Enskog stress Σ_q c c (f − f_eq) = −2 ρ τ c_s² S, S = ½(∇u + ∇uᵀ), for both
// lattices and both storages (FP32 stores deviations; its tolerance is float's ε times the
// magnitudes, 1e-7; FP64's the sums' round-off, 1e-15).
TEST(LbmInitialise, NonEquilibriumStartKeepsMomentsAndCarriesTheViscousStress) {
    const Grid g = latticeGrid({4, 3, 2}, periodicFaces());
    const double gradient[9] = {0.010, -0.020, 0.005, 0.030, -0.004, 0.002, -0.006, 0.001, -0.006};
    Field<double> gradU(g, 9, 0, "gradU");
    ScalarField rho(g, 1, 0, "rho");
    const VectorField u = randomVelocity(g, 0.05, 7);
    for (int k = 0; k < 2; ++k)
        for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 4; ++i) {
                rho(i, j, k) = 1.0 + 0.01 * (i + 2 * j - k);
                for (int c = 0; c < 9; ++c) gradU(i, j, k, c) = gradient[c];
            }
    for (LatticeType l : {LatticeType::D3Q19, LatticeType::D3Q27})
        for (Precision p : {Precision::float64, Precision::float32}) {
            const double tol = p == Precision::float64 ? 1e-15 : 1e-7;
            const double tau = 0.8;
            auto consistent = LatticeBoltzmann::create(
                g, periodicFaces(), nullptr, settingsOf(l, CollisionModel::trt, tau, {0, 0, 0}, p));
            auto equilibrium = LatticeBoltzmann::create(
                g, periodicFaces(), nullptr, settingsOf(l, CollisionModel::trt, tau, {0, 0, 0}, p));
            consistent->initialise(&rho, u, &gradU);
            equilibrium->initialise(&rho, u, nullptr);
            const LatticeInfo L = latticeInfo(l);
            for (int k = 0; k < 2; ++k)
                for (int j = 0; j < 3; ++j)
                    for (int i = 0; i < 4; ++i) {
                        double m = 0, mu[3] = {}, pi[3][3] = {};
                        for (int q = 0; q < L.Q; ++q) {
                            const double f = consistent->population(q, i, j, k);
                            const double d = f - equilibrium->population(q, i, j, k);
                            m += f;
                            for (int a = 0; a < 3; ++a) {
                                mu[a] += L.c[q][a] * f;
                                for (int b = 0; b < 3; ++b) pi[a][b] += L.c[q][a] * L.c[q][b] * d;
                            }
                        }
                        EXPECT_NEAR(m, rho(i, j, k), 10 * tol);
                        for (int a = 0; a < 3; ++a) {
                            EXPECT_NEAR(mu[a], rho(i, j, k) * u(i, j, k, a), 10 * tol);
                            for (int b = 0; b < 3; ++b) {
                                const double s = 0.5 * (gradient[3 * a + b] + gradient[3 * b + a]);
                                EXPECT_NEAR(pi[a][b], -2 * rho(i, j, k) * tau * cs2 * s, 10 * tol)
                                    << L.name << " " << a << b;
                            }
                        }
                    }
        }
}
