// Spectral on slabs (FFTW-MPI with -parallel) against Spectral on the whole grid of one rank.
//
// Tolerance: both compute the same exact expression with different FFT factorisations, whose
// round-off grows like ε log2 N (N = cells) relative to the field's magnitude; the bound used
// is 4 ε log2 N · max|serial result| per cell (measured worst case printed by the tests).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <vector>

#include "MpiTest.hpp"
#include "core/Error.hpp"
#include "core/Field.hpp"
#include "spectral/Spectral.hpp"

using namespace fieldkit;
using fieldkit::test::sharedScratch;
using fieldkit::test::world;

namespace {

// Rough values with energy in every mode, Nyquist included, so the Nyquist rule is exercised.
double rough(int i, int j, int k, int c) {
    const double x = std::sin(12.9898 * i + 78.233 * j + 37.719 * k + 4.1 * c) * 43758.5453;
    return x - std::floor(x) - 0.5 + 0.3 * std::cos(0.7 * i + 1.3 * k + c);
}

template <class Fill>
void fillInterior(Field<double>& f, Fill&& value) {
    const Box in = f.interior();
    for (int c = 0; c < f.components(); ++c)
        for (int k = in.lo[2]; k <= in.hi[2]; ++k)
            for (int j = in.lo[1]; j <= in.hi[1]; ++j)
                for (int i = in.lo[0]; i <= in.hi[0]; ++i) f(i, j, k, c) = value(i, j, k, c);
}

double tolerance(const Grid& g, const Field<double>& serial) {
    double peak = 0;
    const Box in = serial.interior();
    for (int c = 0; c < serial.components(); ++c)
        for (int k = in.lo[2]; k <= in.hi[2]; ++k)
            for (int j = in.lo[1]; j <= in.hi[1]; ++j)
                for (int i = in.lo[0]; i <= in.hi[0]; ++i)
                    peak = std::max(peak, std::abs(serial(i, j, k, c)));
    return 4 * std::numeric_limits<double>::epsilon() * std::log2(double(g.cellCount())) * peak;
}

// Largest |slab − serial| over all ranks' slabs, checked against the tolerance.
void expectRoundOffEqual(const Field<double>& slab, const Field<double>& serial, const Grid& g,
                         const std::string& what) {
    double worst = 0;
    const Box in = slab.interior();
    for (int c = 0; c < slab.components(); ++c)
        for (int k = in.lo[2]; k <= in.hi[2]; ++k)
            for (int j = in.lo[1]; j <= in.hi[1]; ++j)
                for (int i = in.lo[0]; i <= in.hi[0]; ++i)
                    worst = std::max(worst, std::abs(slab(i, j, k, c) - serial(i, j, k, c)));
    worst = world().max(worst);
    const double tol = tolerance(g, serial);
    if (world().isRoot())
        std::printf("  %-34s max |distributed - serial| = %.3g = %.2f x tolerance\n", what.c_str(),
                    worst, worst / tol);
    EXPECT_LE(worst, tol) << what;
}

struct Case {
    Grid grid;
    parallel::SlabDecomposition slabs;
    Spectral serial;
    Spectral distributed;
    explicit Case(const Grid& g, FftPlanner planner = FftPlanner::estimate)
        : grid(g), slabs(g, world()), serial(g, planner), distributed(slabs, world(), planner) {}
    Field<double> whole(int components) const { return Field<double>(grid, components, 0); }
    Field<double> slab(int components, int ghosts = 1) const {
        return Field<double>(slabs.localGrid(), components, ghosts);
    }
};

// Even and odd axes, unequal lengths, slabs of different thickness.
std::vector<Grid> grids() {
    return {Grid({12, 10, 9}, Vec3::Zero(), Vec3(2.0, 1.5, 3.0)),
            Grid({8, 7, 16}, Vec3(-1.0, 0.0, 0.5), Vec3(1.0, 1.0, 2.0))};
}

} // namespace

TEST(SpectralOnSlabs, ProjectionEqualsSerialToRoundOff) {
    for (const Grid& g : grids())
        for (Derivative d : {Derivative::spectral, Derivative::centralDifference}) {
            Case cs(g);
            auto u = cs.whole(3);
            auto us = cs.slab(3);
            fillInterior(u, rough);
            fillInterior(us, rough);
            cs.serial.project(u, d);
            cs.distributed.project(us, d);
            expectRoundOffEqual(us, u, g,
                                d == Derivative::spectral ? "project (spectral)"
                                                          : "project (centralDifference)");
        }
}

// FFTW_MEASURE (the solvers' default) may pick other factorisations on each side.
TEST(SpectralOnSlabs, ProjectionWithMeasuredPlansEqualsSerialToRoundOff) {
    const Grid g({32, 24, 30}, Vec3::Zero(), Vec3(1.0, 1.0, 1.0));
    Case cs(g, FftPlanner::measure);
    auto u = cs.whole(3);
    auto us = cs.slab(3);
    fillInterior(u, rough);
    fillInterior(us, rough);
    cs.serial.project(u);
    cs.distributed.project(us);
    expectRoundOffEqual(us, u, g, "project (measured plans, 32x24x30)");
}

TEST(SpectralOnSlabs, PoissonSolveEqualsSerialToRoundOff) {
    for (const Grid& g : grids()) {
        Case cs(g);
        auto rhs = cs.whole(1), phi = cs.whole(1);
        auto rhsSlab = cs.slab(1, 0), phiSlab = cs.slab(1, 2);
        fillInterior(rhs, rough);
        fillInterior(rhsSlab, rough);
        cs.serial.solvePoisson(rhs, phi);
        cs.distributed.solvePoisson(rhsSlab, phiSlab);
        expectRoundOffEqual(phiSlab, phi, g, "solvePoisson");
    }
}

TEST(SpectralOnSlabs, CurlAndVelocityFromVorticityEqualSerialToRoundOff) {
    for (const Grid& g : grids()) {
        Case cs(g);
        auto u = cs.whole(3), omega = cs.whole(3);
        auto us = cs.slab(3), omegas = cs.slab(3);
        fillInterior(u, rough);
        fillInterior(us, rough);
        cs.serial.curl(u, omega);
        cs.distributed.curl(us, omegas);
        expectRoundOffEqual(omegas, omega, g, "curl (spectral)");
        cs.serial.curl(u, omega, Derivative::centralDifference);
        cs.distributed.curl(us, omegas, Derivative::centralDifference);
        expectRoundOffEqual(omegas, omega, g, "curl (centralDifference)");
        cs.serial.velocityFromVorticity(omega, u);
        cs.distributed.velocityFromVorticity(omegas, us);
        expectRoundOffEqual(us, u, g, "velocityFromVorticity");
    }
}

TEST(SpectralOnSlabs, PressureGradientDivergenceAndDiffusionEqualSerialToRoundOff) {
    for (const Grid& g : grids())
        for (Derivative d : {Derivative::spectral, Derivative::centralDifference}) {
            const std::string name =
                d == Derivative::spectral ? " (spectral)" : " (centralDifference)";
            Case cs(g);
            auto u = cs.whole(3), p = cs.whole(1), grad = cs.whole(3), div = cs.whole(1);
            auto us = cs.slab(3), ps = cs.slab(1), grads = cs.slab(3, 0), divs = cs.slab(1, 2);
            fillInterior(u, rough);
            fillInterior(us, rough);
            cs.serial.divergence(u, div, d);
            cs.distributed.divergence(us, divs, d);
            expectRoundOffEqual(divs, div, g, "divergence" + name);
            cs.serial.project(u, p, 1.2, 0.01, d);
            cs.distributed.project(us, ps, 1.2, 0.01, d);
            expectRoundOffEqual(us, u, g, "project with pressure: u" + name);
            expectRoundOffEqual(ps, p, g, "project with pressure: p" + name);
            cs.serial.gradient(p, grad, d);
            cs.distributed.gradient(ps, grads, d);
            expectRoundOffEqual(grads, grad, g, "gradient" + name);
            cs.serial.diffuse(u, 0.3, 0.05);
            cs.distributed.diffuse(us, 0.3, 0.05);
            expectRoundOffEqual(us, u, g, "diffuse (vector)");
            cs.serial.diffuse(p, 0.3, 0.05);
            cs.distributed.diffuse(ps, 0.3, 0.05);
            expectRoundOffEqual(ps, p, g, "diffuse (scalar)");
        }
}

TEST(SpectralOnSlabs, InverseOfForwardIsNTimesTheField) {
    if (!world().isParallel()) GTEST_SKIP();
    const Grid g = grids()[0];
    Case cs(g);
    auto f = cs.slab(2), back = cs.slab(2);
    fillInterior(f, rough);
    std::vector<std::complex<double>> modes(std::size_t(cs.distributed.modeBufferSize()));
    cs.distributed.forward(f, 1, modes.data());
    cs.distributed.inverse(modes.data(), back, 0);
    auto scaled = cs.slab(1);
    fillInterior(scaled,
                 [&](int i, int j, int k, int) { return double(g.cellCount()) * f(i, j, k, 1); });
    Field<double> result = cs.slab(1);
    fillInterior(result, [&](int i, int j, int k, int) { return back(i, j, k, 0); });
    expectRoundOffEqual(result, scaled, g, "inverse(forward(f)) vs N f");
}

TEST(SpectralOnSlabs, WisdomFromRankZeroIsWrittenAndBadWisdomFailsEveryRank) {
    const auto dir = sharedScratch("wisdom");
    const Grid g = grids()[1];
    const parallel::SlabDecomposition slabs(g, world());
    // A parallel run keeps its wisdom beside the serial runs' file, in mpiWisdomFile(file).
    const auto file = dir / "fftw.wisdom";
    const auto written = world().isParallel() ? mpiWisdomFile(file) : file;
    { Spectral s(slabs, world(), FftPlanner::estimate, file); }
    world().barrier();
    EXPECT_TRUE(std::filesystem::exists(written));
    { Spectral again(slabs, world(), FftPlanner::estimate, file); } // imports it
    const auto bad = dir / "bad.wisdom";
    if (world().isRoot())
        std::ofstream(world().isParallel() ? mpiWisdomFile(bad) : bad) << "not wisdom\n";
    world().barrier();
    EXPECT_THROW(Spectral(slabs, world(), FftPlanner::estimate, bad), InputError);
    world().barrier();
}

TEST(SpectralOnSlabs, SerialStandInIsTheSerialSpectralBitForBit) {
    const Grid g = grids()[0];
    const auto serialComm = parallel::Communicator::serial();
    const parallel::SlabDecomposition whole(g, serialComm);
    Spectral standIn(whole, serialComm, FftPlanner::estimate);
    Spectral serial(g, FftPlanner::estimate);
    Field<double> a(g, 3, 1), b(g, 3, 0);
    fillInterior(a, rough);
    fillInterior(b, rough);
    standIn.project(a);
    serial.project(b);
    const Box in = b.interior();
    int wrong = 0;
    for (int c = 0; c < 3; ++c)
        for (int k = in.lo[2]; k <= in.hi[2]; ++k)
            for (int j = in.lo[1]; j <= in.hi[1]; ++j)
                for (int i = in.lo[0]; i <= in.hi[0]; ++i) wrong += a(i, j, k, c) != b(i, j, k, c);
    EXPECT_EQ(wrong, 0);
}
