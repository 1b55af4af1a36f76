// Function objects' building blocks (libfield/functions/): trilinear sampling (exact at cell
// centres and for linear fields, wrapped across periodic faces, held at walls), the derived
// fields against the closed forms of the Taylor–Green and ABC flows (spectral to round-off on a
// periodic box, central differences at second order with walls), and the files they write
// (rows merged by time, a sampled set's time folders cut on a restart, datasets added to an
// existing fields.h5).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numbers>

#include "TempDir.hpp"
#include "core/Error.hpp"
#include "core/Loop.hpp"
#include "functions/DerivedFields.hpp"
#include "functions/FieldAverage.hpp"
#include "functions/ForceCoefficients.hpp"
#include "functions/PointSampler.hpp"
#include "initial/Regions.hpp"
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

namespace {

FunctionSpec averageSpec(bool prime2Mean) {
    FunctionSpec s;
    s.name = "average";
    s.type = FunctionType::fieldAverage;
    s.typeName = "fieldAverage";
    s.fields = {"U", "p"};
    s.prime2Mean = prime2Mean;
    return s;
}

// Drives a FieldAverage over samples (t_n, U = u_n, p = p_n) and returns what it writes.
struct AverageRun {
    Grid g{Index3{3, 2, 2}, Vec3::Zero(), Vec3(1, 1, 1)};
    parallel::SlabDecomposition slabs{g, serial};
    VectorField U{g, 3};
    ScalarField p{g, 1};
    test::TempDir dir;

    std::map<std::string, Field<double>> run(const std::vector<double>& times,
                                             const std::function<double(double, int)>& value) {
        FieldLookup fields = [&](std::string_view n) -> const Field<double>* {
            return n == "U" ? &U : n == "p" ? &p : nullptr;
        };
        FieldAverage average(averageSpec(true), fields, slabs, serial, dir.path / "none", 0.0);
        for (double t : times) {
            loopSerial(g.local(), [&](int i, int j, int k) {
                for (int c = 0; c < 3; ++c) U(i, j, k, c) = value(t, c);
                p(i, j, k) = value(t, 3);
            });
            average.sample({t, 0, fields, {}});
        }
        const fs::path file = dir.path / "fields.h5";
        {
            io::FieldFileWriter w(file, g, {times.back(), 1, "test"});
            w.close();
        }
        io::FieldFileWriter w = io::FieldFileWriter::append(file, g);
        average.write({times.back(), 0, fields, {}}, "t", &w);
        w.close();
        const io::FieldFileReader r(file, g);
        std::map<std::string, Field<double>> out;
        for (const auto& [name, nc] : std::vector<std::pair<std::string, int>>{
                 {"UMean", 3}, {"UPrime2Mean", 6}, {"pMean", 1}, {"pPrime2Mean", 1}}) {
            Field<double> f(g, nc);
            r.read(name, f);
            out.emplace(name, std::move(f));
        }
        averagingTime = r.attribute<double>("fieldAverage.average.averagingTime");
        return out;
    }
    double averagingTime = 0;
};

} // namespace

TEST(FieldAverage, AFieldConstantInTimeIsItsOwnMeanWithNoVariance) {
    AverageRun a;
    const auto x = [](double, int c) { return 1.5 - 0.7 * c; };
    const auto out = a.run({0.1, 0.25, 0.3, 0.7}, x);
    EXPECT_DOUBLE_EQ(a.averagingTime, 0.7);
    // Each of the four updates α m + β x rounds twice: within a few ulps of the value.
    const double ulps = 4 * std::numeric_limits<double>::epsilon();
    loopSerial(a.g.local(), [&](int i, int j, int k) {
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(out.at("UMean")(i, j, k, c), x(0, c), ulps * std::abs(x(0, c)));
        EXPECT_NEAR(out.at("pMean")(i, j, k), x(0, 3), ulps * std::abs(x(0, 3)));
        // Round-off of the squares (|x|^2 ~ 2): a few ulps of 2.
        for (int t = 0; t < 6; ++t) EXPECT_NEAR(out.at("UPrime2Mean")(i, j, k, t), 0.0, 2e-15);
        EXPECT_NEAR(out.at("pPrime2Mean")(i, j, k), 0.0, 2e-15);
    });
}

TEST(FieldAverage, WeighsEachSampleByItsSpanAsOpenFoamDoes) {
    // Samples at t = 0.1, 0.4, 0.5, 1.0 weigh 0.1, 0.3, 0.1, 0.5: mean = sum w x / sum w and
    // prime2Mean = sum w x x' / sum w - mean mean' for x = (t, 2t^2, -1), p = sin t.
    AverageRun a;
    const std::vector<double> t{0.1, 0.4, 0.5, 1.0}, w{0.1, 0.3, 0.1, 0.5};
    auto x = [](double s, int c) {
        return c == 0 ? s : c == 1 ? 2 * s * s : c == 2 ? -1.0 : std::sin(s);
    };
    const auto out = a.run(t, x);
    double mean[4] = {}, second[4][4] = {};
    for (std::size_t n = 0; n < t.size(); ++n)
        for (int c = 0; c < 4; ++c) {
            mean[c] += w[n] * x(t[n], c);
            for (int d = 0; d < 4; ++d) second[c][d] += w[n] * x(t[n], c) * x(t[n], d);
        }
    const int pairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
    const double cov = second[3][3] - mean[3] * mean[3];
    EXPECT_NEAR(out.at("pMean")(1, 1, 1), mean[3], 1e-15);
    EXPECT_NEAR(out.at("pPrime2Mean")(1, 1, 1), cov, 1e-15);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(out.at("UMean")(2, 0, 1, c), mean[c], 1e-15);
    for (int q = 0; q < 6; ++q) {
        const int c = pairs[q][0], d = pairs[q][1];
        EXPECT_NEAR(out.at("UPrime2Mean")(2, 0, 1, q), second[c][d] - mean[c] * mean[d], 1e-15);
    }
}

TEST(ForceCoefficients, SheddingFrequencyFromTheLiftsUpCrossings) {
    // Cl = 0.05 + 0.3 sin(2 pi f t + 0.4), f = 1.7, sampled every 0.01 to t = 5: the
    // interpolated up-crossings give f to the interpolation's error, far below 1e-3.
    const double f = 1.7;
    std::vector<double> t, cd, cl;
    for (int n = 0; n <= 500; ++n) {
        t.push_back(0.01 * n);
        cd.push_back(1.3 + 0.01 * std::cos(4 * pi * f * t.back()));
        cl.push_back(0.05 + 0.3 * std::sin(2 * pi * f * t.back() + 0.4));
    }
    const auto all = sheddingOf(t, cd, cl, std::nullopt);
    ASSERT_TRUE(all);
    EXPECT_EQ(all->periods, 7); // 8 up-crossings in 8.5 periods
    EXPECT_NEAR(all->frequency, f, 1e-3 * f);
    EXPECT_NEAR(all->liftAmplitude, 0.3, 1e-3);
    EXPECT_NEAR(all->meanCd, 1.3, 1e-3);
    // The last 3.6 time units hold 6 crossings (5 periods); the last 2.5 too few.
    ASSERT_TRUE(sheddingOf(t, cd, cl, 3.6));
    EXPECT_NEAR(sheddingOf(t, cd, cl, 3.6)->frequency, f, 1e-3 * f);
    EXPECT_FALSE(sheddingOf(t, cd, cl, 2.5));
    // Noise about zero is not shedding, and noise on a shedding lift does not add crossings.
    std::vector<double> noise(t.size()), noisy(t.size());
    for (std::size_t n = 0; n < t.size(); ++n) {
        noise[n] = 1e-13 * ((n * 7919) % 13 - 6.0);
        noisy[n] = cl[n] + 1e-3 * ((n * 7919) % 13 - 6.0);
    }
    EXPECT_FALSE(sheddingOf(t, cd, noise, std::nullopt));
    ASSERT_TRUE(sheddingOf(t, cd, noisy, std::nullopt));
    EXPECT_EQ(sheddingOf(t, cd, noisy, std::nullopt)->periods, 7);
    EXPECT_NEAR(sheddingOf(t, cd, noisy, std::nullopt)->frequency, f, 3e-3 * f);
}

TEST(ForceCoefficients, FrontalAreasOfTheRegionShapes) {
    std::array<FaceCondition, 6> faces{};
    const Grid g(Index3{40, 20, 1}, Vec3::Zero(), Vec3(4, 2, 0.1), faces);
    Region cylinder;
    cylinder.name = "cylinder";
    cylinder.shape = RegionShape::cylinder;
    cylinder.centre = Vec3(1, 1, 0.05);
    cylinder.radius = 0.1;
    cylinder.solid = true;
    // 2D: across the flow, 2 r times the one-cell span.
    const ObstacleReference c = obstacleReference({cylinder}, Vec3::UnitX(), g);
    ASSERT_TRUE(c.area && c.length && c.centre);
    EXPECT_DOUBLE_EQ(*c.area, 2 * 0.1 * 0.1);
    EXPECT_DOUBLE_EQ(*c.length, 0.2);
    EXPECT_EQ(*c.centre, cylinder.centre);
    Region ball = cylinder;
    ball.shape = RegionShape::sphere;
    EXPECT_DOUBLE_EQ(*obstacleReference({ball}, Vec3::UnitX(), g).area, pi * 0.01);
    Region box;
    box.name = "box";
    box.shape = RegionShape::box;
    box.min = Vec3(1, 0.5, -1);
    box.max = Vec3(1.5, 0.8, 1); // clipped to the domain along z: 0.1
    box.solid = true;
    EXPECT_NEAR(*obstacleReference({box}, Vec3::UnitX(), g).area, 0.3 * 0.1, 1e-15);
    EXPECT_NEAR(*obstacleReference({box}, Vec3(0.6, 0.8, 0), g).area,
                0.6 * 0.3 * 0.1 + 0.8 * 0.5 * 0.1, 1e-15);
    // Two bodies: their areas add; a region that is not solid counts nothing.
    Region open = ball;
    open.solid = false;
    EXPECT_DOUBLE_EQ(*obstacleReference({cylinder, ball, open}, Vec3::UnitX(), g).area,
                     2 * 0.1 * 0.1 + pi * 0.01);
    Region stl;
    stl.shape = RegionShape::stl;
    stl.solid = true;
    EXPECT_FALSE(obstacleReference({cylinder, stl}, Vec3::UnitX(), g).area);
}
