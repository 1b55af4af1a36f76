// Obstacles on the staggered grid of pic3d (METHODS §3a): particles carried into a solid cell
// go back to the nearest point of the nearest fluid cell and none is lost
// (particles/Obstacles.hpp), and the explicit viscous step sees an obstacle's faces as no-slip
// walls (pressure/StaggeredFields.hpp): rows of solid cells in a periodic box give the same
// step as the walls of a channel, the same arithmetic, so equal to the last bit; the load on the
// obstacles is the boundary term of the discrete momentum equation summed over the fluid faces.
#include <gtest/gtest.h>

#include <random>

#include "core/Error.hpp"
#include "core/Loop.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "particles/Obstacles.hpp"
#include "pressure/ObstacleForce.hpp"
#include "pressure/PressureDomain.hpp"
#include "pressure/StaggeredFields.hpp"

using namespace fieldkit;

extern "C" const char* __asan_default_options() { return "fast_unwind_on_malloc=0"; }

namespace {

std::array<FaceCondition, 6> periodicFaces() { return {}; }

// An 8 x 8 x 1 box of unit cells, periodic, solid in cells [3, 5] x [3, 5].
Field<std::uint8_t> blockOfSolid(const Grid& g) {
    Field<std::uint8_t> solid(g, 1, 0, "solid");
    loopSerial(g.global(),
               [&](int i, int j, int k) { solid(i, j, k) = i >= 3 && i <= 5 && j >= 3 && j <= 5; });
    return solid;
}

} // namespace

TEST(KeepOutOfSolids, MovesParticlesToTheNearestFluidCellAndLosesNone) {
    const Grid g({8, 8, 1}, Vec3::Zero(), Vec3(8, 8, 1), periodicFaces());
    const Field<std::uint8_t> solid = blockOfSolid(g);
    ParticleSet p;
    p.push_back(Vec3(4.2, 4.5, 0.5), Vec3(1, 2, 0), 1); // deep: 1.2 from the left face
    p.push_back(Vec3(3.3, 5.9, 0.5), Vec3::Zero(), 1);  // near the top face (0.1 from it)
    p.push_back(Vec3(1.5, 1.5, 0.5), Vec3::Zero(), 1);  // in the fluid
    EXPECT_EQ(keepOutOfSolids(p, solid), 2u);
    ASSERT_EQ(p.size(), 3u);
    const double inset = 1e-6;
    EXPECT_DOUBLE_EQ(p.x[0][0], 3 - inset);
    EXPECT_DOUBLE_EQ(p.x[1][0], 4.5);
    EXPECT_DOUBLE_EQ(p.x[0][1], 3.3);
    EXPECT_DOUBLE_EQ(p.x[1][1], 6 + inset);
    EXPECT_EQ(p.position(2), Vec3(1.5, 1.5, 0.5));
    EXPECT_EQ(p.velocity(0), Vec3(1, 2, 0)); // only positions change
}

TEST(KeepOutOfSolids, CrossesPeriodicFacesAndNeverAWall) {
    std::array<FaceCondition, 6> faces{};
    faces[Face(2)].kind = BoundaryKind::wall; // ymin
    faces[Face(3)].kind = BoundaryKind::wall; // ymax
    const Grid g({8, 8, 1}, Vec3::Zero(), Vec3(8, 8, 1), faces);
    Field<std::uint8_t> solid(g, 1, 0, "solid");
    loopSerial(g.global(), [&](int i, int j, int k) { solid(i, j, k) = i == 0 || j == 0; });
    ParticleSet p;
    p.push_back(Vec3(0.2, 4.5, 0.5), Vec3::Zero(), 1); // nearest fluid across x = 0: cell 7
    p.push_back(Vec3(4.5, 0.3, 0.5), Vec3::Zero(), 1); // the wall below: up into row 1
    EXPECT_EQ(keepOutOfSolids(p, solid), 2u);
    EXPECT_DOUBLE_EQ(p.x[0][0], 8 - 1e-6); // wrapped into the box
    EXPECT_DOUBLE_EQ(p.x[1][1], 1 + 1e-6);
}

TEST(KeepOutOfSolids, AParticleDeeperThanTheSearchIsARunError) {
    const Grid g({16, 16, 1}, Vec3::Zero(), Vec3(16, 16, 1), periodicFaces());
    Field<std::uint8_t> solid(g, 1, 0, "solid");
    loopSerial(g.global(), [&](int i, int j, int k) { solid(i, j, k) = i >= 2 && i <= 13; });
    ParticleSet p;
    p.push_back(Vec3(8.5, 8.5, 0.5), Vec3::Zero(), 1);
    EXPECT_THROW(keepOutOfSolids(p, solid), RunError);
}

TEST(DiffuseExplicitly, RowsOfSolidCellsAreNoSlipWalls) {
    // A channel with walls at y = 0 and y = 8 (8 rows), and a periodic box of 10 rows whose
    // first and last are solid: fluid row j of the channel is row j + 1 of the box.
    std::array<FaceCondition, 6> walls{};
    walls[Face(2)].kind = BoundaryKind::wall;
    walls[Face(3)].kind = BoundaryKind::wall;
    const Index3 nChannel{6, 8, 5}, nBox{6, 10, 5};
    const Grid channel(nChannel, Vec3::Zero(), Vec3(6, 8, 5) * 0.1, walls);
    const Grid box(nBox, Vec3::Zero(), Vec3(6, 10, 5) * 0.1, periodicFaces());
    const parallel::SlabDecomposition channelSlabs(channel, parallel::Communicator::serial());
    const parallel::SlabDecomposition boxSlabs(box, parallel::Communicator::serial());
    pressure::CellKinds kinds(box, 1, 0, "kinds");
    loopSerial(box.global(), [&](int i, int j, int k) {
        kinds(i, j, k) =
            std::uint8_t(j == 0 || j == 9 ? pressure::CellKind::solid : pressure::CellKind::fluid);
    });
    const pressure::PressureDomain inChannel(channelSlabs, parallel::Communicator::serial());
    const pressure::PressureDomain inBox(boxSlabs, parallel::Communicator::serial(), kinds);

    // Random faces, the prescribed ones 0 (the wall faces, the obstacles' faces).
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    VectorField uChannel(channel, 3, 0, "U"), uBox(box, 3, 0, "U");
    uBox.fill(0);
    loopSerial(channel.global(), [&](int i, int j, int k) {
        for (int a = 0; a < 3; ++a) {
            const double value = a == 1 && j == 0 ? 0.0 : u(rng);
            uChannel(i, j, k, a) = value;
            uBox(i, j + 1, k, a) = value;
        }
    });
    const double nu = 0.3, dt = 0.2 * pressure::explicitViscousLimit(channel, nu);
    pressure::diffuseExplicitly(inChannel, uChannel, nu, dt);
    pressure::diffuseExplicitly(inBox, uBox, nu, dt);
    loopSerial(channel.global(), [&](int i, int j, int k) {
        for (int a = 0; a < 3; ++a)
            ASSERT_EQ(uBox(i, j + 1, k, a), uChannel(i, j, k, a))
                << "component " << a << " at " << i << " " << j << " " << k;
    });
}

TEST(ObstacleLoad, IsTheBoundaryTermOfTheMomentumEquationsSumOverTheFluidFaces) {
    // A periodic box with a block of solid cells and a random face velocity (the obstacles'
    // faces 0) and pressure. Summed over the fluid faces of component a, the pressure gradient
    // and the explicit step's viscous term telescope to what crosses the obstacles' faces:
    //   F_a = Σ_faces [ A_a (p_i − p_{i−a}) − ρ ν V (L u)_a ],
    // the load obstacleLoad adds up face by face; equal to round-off of the sums' terms.
    const Grid g({10, 9, 8}, Vec3(0.1, 0.2, 0.3), Vec3(1.0, 0.9, 1.2), periodicFaces());
    const parallel::SlabDecomposition slabs(g, parallel::Communicator::serial());
    pressure::CellKinds kinds(g, 1, 0, "kinds");
    loopSerial(g.global(), [&](int i, int j, int k) {
        const bool inBlock = i >= 3 && i <= 6 && j >= 2 && j <= 5 && k >= 1 && k <= 4;
        const bool carved = i == 6 && j == 5; // an L-shaped notch: corner faces too
        kinds(i, j, k) = std::uint8_t(inBlock && !carved ? pressure::CellKind::solid
                                                         : pressure::CellKind::fluid);
    });
    const pressure::PressureDomain domain(slabs, parallel::Communicator::serial(), kinds);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> r(-1, 1);
    VectorField u(g, 3, 0, "U");
    ScalarField p(g, 1, 0, "p");
    const auto solidAt = [&](Index3 c) {
        for (int a = 0; a < 3; ++a) c[a] = (c[a] + g.cells(a)) % g.cells(a);
        return !domain.fluid(c[0], c[1], c[2]);
    };
    loopSerial(g.global(), [&](int i, int j, int k) {
        p(i, j, k) = domain.fluid(i, j, k) ? r(rng) : 0.0;
        for (int a = 0; a < 3; ++a) {
            Index3 below{i, j, k};
            below[a] -= 1;
            u(i, j, k, a) = solidAt({i, j, k}) || solidAt(below) ? 0.0 : r(rng);
        }
    });
    const double rho = 1.3, nu = 0.07, dt = 0.1 * pressure::explicitViscousLimit(g, nu);
    const Vec3 centre(0.5, 0.6, 0.7);
    const pressure::Load load = pressure::obstacleLoad(domain, u, p, rho, nu, centre);

    VectorField stepped = u;
    pressure::diffuseExplicitly(domain, stepped, nu, dt);
    Vec3 expected = Vec3::Zero();
    double scale = 0;
    loopSerial(g.global(), [&](int i, int j, int k) {
        for (int a = 0; a < 3; ++a) {
            Index3 below{i, j, k};
            below[a] -= 1;
            if (solidAt({i, j, k}) || solidAt(below)) continue;
            for (int c = 0; c < 3; ++c) below[c] = (below[c] + g.cells(c)) % g.cells(c);
            const double area = g.cellVolume() / g.spacing(a);
            const double pressure = area * (p(i, j, k) - p(below[0], below[1], below[2]));
            const double viscous =
                rho * g.cellVolume() * (stepped(i, j, k, a) - u(i, j, k, a)) / dt;
            expected[a] += pressure - viscous;
            scale = std::max({scale, std::abs(pressure), std::abs(viscous)});
        }
    });
    for (int a = 0; a < 3; ++a)
        EXPECT_NEAR(load.force[a], expected[a], 1e-14 * scale * double(g.cellCount()))
            << "component " << a;
    EXPECT_GT(load.force.norm(), 100 * 1e-14 * scale * double(g.cellCount())); // not trivially 0
    // A uniform pressure pushes on a closed body from every side: no net force, no moment.
    ScalarField uniform(g, 1, 0, "p");
    loopSerial(g.global(), [&](int i, int j, int k) { uniform(i, j, k) = 2.5; });
    const pressure::Load still = pressure::obstacleLoad(domain, u, uniform, rho, 0.0, centre);
    EXPECT_LE(still.force.norm(), 1e-13);
    EXPECT_LE(still.moment.norm(), 1e-13);
}

TEST(ObstacleFaceLoad, IsTheMomentumOnTheFacesOfSolidCellsPerUnitTime) {
    // One solid cell in a periodic box, and one beside a wall: each cell has two faces along
    // each axis, every other face holds no obstacle's momentum, and a wall's own face is the
    // wall's. With m = 2 and u = (1, -3, 0.5) on every face, the load is 2 faces x m u / dt
    // per axis for the periodic box; beside the wall at y = 0 the lower y face is not counted.
    std::array<FaceCondition, 6> faces{};
    faces[Face(2)].kind = BoundaryKind::wall;
    faces[Face(3)].kind = BoundaryKind::wall;
    for (const bool wall : {false, true}) {
        const Grid g({6, 5, 4}, Vec3::Zero(), Vec3(0.6, 0.5, 0.4), wall ? faces : periodicFaces());
        const parallel::SlabDecomposition slabs(g, parallel::Communicator::serial());
        pressure::CellKinds kinds(g, 1, 0, "kinds");
        kinds.fill(std::uint8_t(pressure::CellKind::fluid));
        const Index3 c{2, wall ? 0 : 2, 1};
        kinds(c[0], c[1], c[2]) = std::uint8_t(pressure::CellKind::solid);
        const pressure::PressureDomain domain(slabs, parallel::Communicator::serial(), kinds);
        VectorField m(g, 3, 0, "m"), u(g, 3, 0, "U");
        const Vec3 velocity(1, -3, 0.5);
        loopSerial(g.global(), [&](int i, int j, int k) {
            for (int a = 0; a < 3; ++a) {
                m(i, j, k, a) = 2;
                u(i, j, k, a) = velocity[a];
            }
        });
        const double dt = 0.25;
        const pressure::Load load = pressure::obstacleFaceLoad(domain, m, u, dt);
        Vec3 expected = 2 * 2 * velocity / dt;
        if (wall) expected[1] /= 2;
        for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(load.force[a], expected[a]) << a;
        // The moment about the origin of forces at the counted faces' centres.
        Vec3 moment = Vec3::Zero();
        for (int a = 0; a < 3; ++a)
            for (const int side : {0, 1}) {
                if (wall && a == 1 && side == 0) continue;
                Vec3 x = g.cellCentre(c[0], c[1], c[2]);
                x[a] += (side - 0.5) * g.spacing(a);
                Vec3 F = Vec3::Zero();
                F[a] = 2 * velocity[a] / dt;
                moment += x.cross(F);
            }
        for (int a = 0; a < 3; ++a) EXPECT_NEAR(load.moment[a], moment[a], 1e-14) << a;
    }
}
