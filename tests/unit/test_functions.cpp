// Function objects' building blocks (libfield/functions/): trilinear sampling (exact at cell
// centres and for linear fields, wrapped across periodic faces, held at walls), the derived
// fields against the closed forms of the Taylor–Green and ABC flows (spectral to round-off on a
// periodic box, central differences at second order with walls), and the files they write
// (rows merged by time, a sampled set's time folders cut on a restart, datasets added to an
// existing fields.h5).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <functional>
#include <numbers>

#include "TempDir.hpp"
#include "core/Error.hpp"
#include "core/Loop.hpp"
#include "functions/DerivedFields.hpp"
#include "functions/PointSampler.hpp"
#include "io/Csv.hpp"
#include "io/FieldFile.hpp"

using namespace fieldkit;
namespace fs = std::filesystem;

namespace {

constexpr double pi = std::numbers::pi;

Grid walledGrid(Index3 cells, const Vec3& length) {
    std::array<FaceCondition, 6> faces{};
    for (auto& f : faces) f.kind = BoundaryKind::wall;
    return Grid(cells, Vec3::Zero(), length, faces);
}

const parallel::Communicator serial = parallel::Communicator::serial();

Field<double> fill(const Grid& g, int nc, const std::function<double(const Vec3&, int)>& f) {
    Field<double> out(g, nc);
    auto v = out.view();
    loopSerial(g.local(), [&](int i, int j, int k) {
        for (int c = 0; c < nc; ++c) v(i, j, k, c) = f(g.cellCentre(i, j, k), c);
    });
    return out;
}

} // namespace

TEST(PointSampler, ExactAtCellCentresAndForLinearFields) {
    const Grid g = walledGrid({6, 5, 4}, Vec3(1.2, 1.0, 0.8));
    const parallel::SlabDecomposition slabs(g, serial);
    auto linear = [](const Vec3& x, int c) { return 0.3 + (c + 1) * x[0] - 2 * x[1] + 0.7 * x[2]; };
    const Field<double> f = fill(g, 2, linear);
    // Every cell centre gives its value bit for bit.
    std::vector<Vec3> centres;
    loopSerial(g.local(), [&](int i, int j, int k) { centres.push_back(g.cellCentre(i, j, k)); });
    const auto atCentres = PointSampler(g, centres).sample(f, slabs, serial);
    std::size_t n = 0;
    loopSerial(g.local(), [&](int i, int j, int k) {
        for (int c = 0; c < 2; ++c) EXPECT_EQ(atCentres[n * 2 + c], f(i, j, k, c));
        ++n;
    });
    // Between the centres a linear field is reproduced to round-off.
    const std::vector<Vec3> inside{{0.31, 0.47, 0.2}, {1.0, 0.15, 0.65}, {0.6, 0.5, 0.4}};
    const auto values = PointSampler(g, inside).sample(f, slabs, serial);
    for (std::size_t p = 0; p < inside.size(); ++p)
        for (int c = 0; c < 2; ++c) EXPECT_NEAR(values[p * 2 + c], linear(inside[p], c), 1e-14);
}

TEST(PointSampler, HeldAtWallsAndWrappedAcrossPeriodicFaces) {
    const Grid walls = walledGrid({4, 4, 4}, Vec3(1, 1, 1));
    const parallel::SlabDecomposition wallSlabs(walls, serial);
    const Field<double> f = fill(walls, 1, [](const Vec3& x, int) { return x[0]; });
    // Between the face x = 0 and the first centre (x = 0.125) the value is the first centre's.
    const auto atWall = PointSampler(walls, {{0.0, 0.5, 0.5}, {0.05, 0.5, 0.5}, {1.0, 0.5, 0.5}})
                            .sample(f, wallSlabs, serial);
    EXPECT_EQ(atWall[0], 0.125);
    EXPECT_EQ(atWall[1], 0.125);
    EXPECT_EQ(atWall[2], 0.875);

    const Grid periodic(Index3{4, 4, 4}, Vec3::Zero(), Vec3(1, 1, 1));
    const parallel::SlabDecomposition slabs(periodic, serial);
    // cos(2 pi x) at the centres; at x = 0 and x = 1 (half a cell from the last centre and from
    // the first, across the periodic face) the mean of the two.
    const Field<double> c =
        fill(periodic, 1, [](const Vec3& x, int) { return std::cos(2 * pi * x[0]); });
    const auto wrapped =
        PointSampler(periodic, {{0.0, 0.125, 0.125}, {1.0, 0.125, 0.125}}).sample(c, slabs, serial);
    const double expected = 0.5 * (c(3, 0, 0) + c(0, 0, 0));
    EXPECT_NEAR(wrapped[0], expected, 1e-15);
    EXPECT_NEAR(wrapped[1], expected, 1e-15);
}

namespace {

// u and its exact gradient (∂u_i/∂x_j) for the derived-field tests.
struct Flow {
    std::function<Vec3(const Vec3&)> u;
    std::function<Mat3(const Vec3&)> grad;
};

Flow taylorGreen() {
    return {[](const Vec3& x) {
                return Vec3(std::sin(x[0]) * std::cos(x[1]) * std::cos(x[2]),
                            -std::cos(x[0]) * std::sin(x[1]) * std::cos(x[2]), 0.0);
            },
            [](const Vec3& x) {
                const double sx = std::sin(x[0]), cx = std::cos(x[0]), sy = std::sin(x[1]),
                             cy = std::cos(x[1]), sz = std::sin(x[2]), cz = std::cos(x[2]);
                Mat3 G;
                G << cx * cy * cz, -sx * sy * cz, -sx * cy * sz, sx * sy * cz, -cx * cy * cz,
                    cx * sy * sz, 0, 0, 0;
                return G;
            }};
}

Flow abc(double A, double B, double C) {
    return {[=](const Vec3& x) {
                return Vec3(A * std::sin(x[2]) + C * std::cos(x[1]),
                            B * std::sin(x[0]) + A * std::cos(x[2]),
                            C * std::sin(x[1]) + B * std::cos(x[0]));
            },
            [=](const Vec3& x) {
                Mat3 G;
                G << 0, -C * std::sin(x[1]), A * std::cos(x[2]), B * std::cos(x[0]), 0,
                    -A * std::sin(x[2]), -B * std::sin(x[0]), C * std::cos(x[1]), 0;
                return G;
            }};
}

double exactQ(const Mat3& G) {
    const Mat3 S = 0.5 * (G + G.transpose()), W = 0.5 * (G - G.transpose());
    return 0.5 * (W.squaredNorm() - S.squaredNorm());
}

double exactLambda2(const Mat3& G) {
    const Mat3 S = 0.5 * (G + G.transpose()), W = 0.5 * (G - G.transpose());
    Eigen::SelfAdjointEigenSolver<Mat3> e(S * S + W * W);
    return e.eigenvalues()[1];
}

struct Errors {
    double omega = 0, q = 0, l2 = 0;
};

// Largest errors of omega, Q and lambda2 against the closed forms.
Errors derivedErrors(const Grid& g, const Flow& flow, Spectral* spectral) {
    const parallel::SlabDecomposition slabs(g, serial);
    const VectorField U = fill(g, 3, [&](const Vec3& x, int c) { return flow.u(x)[c]; });
    GradientField G = makeGradientField(g);
    velocityGradient(U, G, spectral, slabs, serial);
    VectorField omega(g, 3);
    vorticityFromGradient(G, omega);
    ScalarField q(g, 1), l2(g, 1);
    qCriterion(G, q);
    lambda2(G, l2);
    Errors e;
    loopSerial(g.local(), [&](int i, int j, int k) {
        const Mat3 exact = flow.grad(g.cellCentre(i, j, k));
        const Vec3 w(exact(2, 1) - exact(1, 2), exact(0, 2) - exact(2, 0),
                     exact(1, 0) - exact(0, 1));
        for (int c = 0; c < 3; ++c) e.omega = std::max(e.omega, std::abs(omega(i, j, k, c) - w[c]));
        e.q = std::max(e.q, std::abs(q(i, j, k) - exactQ(exact)));
        e.l2 = std::max(e.l2, std::abs(l2(i, j, k) - exactLambda2(exact)));
    });
    return e;
}

} // namespace

TEST(DerivedFields, SpectralOnAPeriodicBoxIsExactForTaylorGreenAndAbc) {
    const Grid g(Index3{16, 16, 16}, Vec3::Zero(), Vec3::Constant(2 * pi));
    Spectral spectral(g, FftPlanner::estimate);
    for (const Flow& flow : {taylorGreen(), abc(1.0, 0.7, 0.4)}) {
        const Errors e = derivedErrors(g, flow, &spectral);
        // Single Fourier modes: the derivatives are exact up to the transforms' round-off.
        EXPECT_LT(e.omega, 1e-13);
        EXPECT_LT(e.q, 1e-13);
        EXPECT_LT(e.l2, 1e-13);
    }
}

TEST(DerivedFields, AbcVorticityIsTheVelocity) {
    // A Beltrami flow: omega = u (k = 1), and Q = 1/2 (|W|^2 - |S|^2) from the closed form.
    const Grid g(Index3{12, 12, 12}, Vec3::Zero(), Vec3::Constant(2 * pi));
    Spectral spectral(g, FftPlanner::estimate);
    const parallel::SlabDecomposition slabs(g, serial);
    const Flow flow = abc(1.0, 0.7, 0.4);
    const VectorField U = fill(g, 3, [&](const Vec3& x, int c) { return flow.u(x)[c]; });
    GradientField G = makeGradientField(g);
    velocityGradient(U, G, &spectral, slabs, serial);
    VectorField omega(g, 3);
    vorticityFromGradient(G, omega);
    double worst = 0;
    loopSerial(g.local(), [&](int i, int j, int k) {
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(omega(i, j, k, c) - U(i, j, k, c)));
    });
    EXPECT_LT(worst, 1e-13);
}

TEST(DerivedFields, CentralDifferencesWithWallsConvergeAtSecondOrder) {
    // The Taylor–Green field in a walled box [0, pi]^3 (one-sided differences at the walls):
    // halving the cell must divide each error by about 4.
    Errors coarse, fine;
    for (int n : {16, 32}) {
        const Errors e =
            derivedErrors(walledGrid({n, n, n}, Vec3::Constant(pi)), taylorGreen(), nullptr);
        (n == 16 ? coarse : fine) = e;
    }
    const double orderOmega = std::log2(coarse.omega / fine.omega);
    const double orderQ = std::log2(coarse.q / fine.q);
    const double orderL2 = std::log2(coarse.l2 / fine.l2);
    EXPECT_GT(orderOmega, 1.8) << coarse.omega << " -> " << fine.omega;
    EXPECT_GT(orderQ, 1.8) << coarse.q << " -> " << fine.q;
    EXPECT_GT(orderL2, 1.8) << coarse.l2 << " -> " << fine.l2;
    EXPECT_LT(fine.omega, 0.02);
}

TEST(FunctionFiles, MergedRowsReplaceTheirTimesAndKeepTheOthers) {
    const test::TempDir dir;
    const fs::path csv = dir.path / "probes" / "U.csv";
    const std::vector<std::string> columns{"time", "U_x_0"};
    io::mergeCsvRows(csv, columns, {"probes"}, {{0.2, 2.0}, {0.0, 0.5}});
    EXPECT_EQ(test::readText(csv), "# probes\ntime,U_x_0\n0,0.5\n0.20000000000000001,2\n");
    io::mergeCsvRows(csv, columns, {"other comment"}, {{0.1, 1.0}, {0.2, 3.0}});
    EXPECT_EQ(test::readText(csv),
              "# probes\ntime,U_x_0\n0,0.5\n0.10000000000000001,1\n0.20000000000000001,3\n");
    EXPECT_THROW(io::mergeCsvRows(csv, {"time", "p_0"}, {}, {{0.1, 1.0}}), InputError);
}

TEST(FunctionFiles, ARestartRemovesTheSetsAfterItsTimeAndKeepsTheRest) {
    const test::TempDir dir;
    const fs::path post = dir.path / "postProcessing";
    for (const char* t : {"0.1", "0.2", "0.30000000000000004", "1e-05"})
        test::writeText(post / "centreLine" / t / "U.csv", "distance,x,y,z,U_x\n0,0,0,0,5\n");
    test::writeText(post / "diagnostics.csv", "time,kineticEnergy\n0.1,1\n0.2,2\n");
    io::truncatePostProcessing(dir.path, 0.2);
    EXPECT_TRUE(fs::exists(post / "centreLine" / "0.1" / "U.csv"));
    EXPECT_TRUE(fs::exists(post / "centreLine" / "1e-05" / "U.csv"));
    // The folder of the start time stays whole: its rows are positions, not times.
    EXPECT_EQ(test::readText(post / "centreLine" / "0.2" / "U.csv"),
              "distance,x,y,z,U_x\n0,0,0,0,5\n");
    EXPECT_FALSE(fs::exists(post / "centreLine" / "0.30000000000000004"));
    EXPECT_EQ(test::readText(post / "diagnostics.csv"), "time,kineticEnergy\n0.1,1\n0.2,2\n");
}

TEST(FunctionFiles, AppendAddsAndReplacesDatasetsOfAnExistingFile) {
    const test::TempDir dir;
    const Grid g(Index3{4, 3, 2}, Vec3::Zero(), Vec3(1, 1, 1));
    const fs::path path = dir.path / "fields.h5";
    const Field<double> U = fill(g, 3, [](const Vec3& x, int c) { return x[c]; });
    {
        io::FieldFileWriter w(path, g, {0.5, 7, "test"});
        w.write("U", U);
        w.close();
    }
    const Field<double> first = fill(g, 1, [](const Vec3& x, int) { return x[0] + x[1]; });
    const Field<double> second = fill(g, 1, [](const Vec3& x, int) { return -x[2]; });
    for (const Field<double>* q : {&first, &second}) {
        io::FieldFileWriter w = io::FieldFileWriter::append(path, g);
        w.write("Q", *q);
        w.close();
    }
    const io::FieldFileReader r(path, g);
    EXPECT_EQ(r.meta().time, 0.5);
    EXPECT_EQ(r.meta().step, 7);
    EXPECT_EQ(r.datasets(), (std::vector<std::string>{"Q", "U"}));
    Field<double> back(g, 1), backU(g, 3);
    r.read("Q", back);
    r.read("U", backU);
    loopSerial(g.local(), [&](int i, int j, int k) {
        EXPECT_EQ(back(i, j, k), second(i, j, k));
        for (int c = 0; c < 3; ++c) EXPECT_EQ(backU(i, j, k, c), U(i, j, k, c));
    });
    // Another grid's file is refused, as a reader refuses it.
    EXPECT_THROW(
        io::FieldFileWriter::append(path, Grid(Index3{4, 3, 3}, Vec3::Zero(), Vec3(1, 1, 1))),
        InputError);
}
