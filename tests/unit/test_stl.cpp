// STL surfaces as setFields regions (libfield/initial/SurfaceMesh.hpp, issue 20): a closed
// triangulated sphere written as binary STL (float32 vertices, as STL stores them) gives
//   - the analytic sphere's cells except in the shell between the facets' nearest plane and the
//     sphere (the only place the two surfaces differ), and
//   - a signed distance whose magnitude is the exact distance to the file's own triangles (a
//     brute-force point-triangle distance over all of them) to 1e-9 dx, negative inside;
// placement (scale, rotate, translate) moves the distance with the surface; ASCII STL reads the
// same; a missing file, a file that is not STL and an open surface are errors with a reason.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <vector>

#include "TempDir.hpp"
#include "initial/Regions.hpp"
#include "initial/SurfaceMesh.hpp"

using namespace fieldkit;
using fieldkit::test::TempDir;

namespace {

using Triangle = std::array<Vec3, 3>;

// An icosahedron subdivided `levels` times, projected onto the sphere (centre, radius), with
// vertices rounded to float as an STL file holds them; outward-wound.
std::vector<Triangle> icosphere(const Vec3& centre, double radius, int levels) {
    const double t = (1 + std::sqrt(5.0)) / 2;
    std::vector<Vec3> v{{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                        {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    std::vector<std::array<int, 3>> f{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                      {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                      {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                      {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
    for (auto& p : v) p.normalize();
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<int, int>, int> mid;
        const auto middle = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            if (auto it = mid.find(key); it != mid.end()) return it->second;
            v.push_back((v[std::size_t(a)] + v[std::size_t(b)]).normalized());
            return mid[key] = int(v.size()) - 1;
        };
        std::vector<std::array<int, 3>> g;
        for (const auto& [a, b, c] : f) {
            const int ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
            g.push_back({a, ab, ca});
            g.push_back({b, bc, ab});
            g.push_back({c, ca, bc});
            g.push_back({ab, bc, ca});
        }
        f = g;
    }
    std::vector<Triangle> out;
    for (const auto& tri : f) {
        Triangle T;
        for (int k = 0; k < 3; ++k) {
            const Vec3 p = centre + radius * v[std::size_t(tri[std::size_t(k)])];
            T[std::size_t(k)] = Vec3(float(p[0]), float(p[1]), float(p[2]));
        }
        out.push_back(T);
    }
    return out;
}

void writeBinaryStl(const std::filesystem::path& file, const std::vector<Triangle>& triangles) {
    std::ofstream out(file, std::ios::binary);
    char header[80] = "fieldkit test sphere";
    out.write(header, 80);
    const std::uint32_t n = std::uint32_t(triangles.size());
    out.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& t : triangles) {
        const Vec3 normal = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
        float values[12];
        for (int c = 0; c < 3; ++c) values[c] = float(normal[c]);
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) values[3 + 3 * k + c] = float(t[std::size_t(k)][c]);
        out.write(reinterpret_cast<const char*>(values), sizeof values);
        const std::uint16_t attribute = 0;
        out.write(reinterpret_cast<const char*>(&attribute), 2);
    }
}

void writeAsciiStl(const std::filesystem::path& file, const std::vector<Triangle>& triangles) {
    std::ofstream out(file);
    out.precision(9); // a float's digits: the same vertices as the binary file
    out << "solid sphere\n";
    for (const auto& t : triangles) {
        const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
        out << "facet normal " << n[0] << " " << n[1] << " " << n[2] << "\nouter loop\n";
        for (const auto& p : t) out << "vertex " << p[0] << " " << p[1] << " " << p[2] << "\n";
        out << "endloop\nendfacet\n";
    }
    out << "endsolid sphere\n";
}

// The closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
Vec3 closestOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0) return a;
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
    const double denom = 1 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

double bruteForceDistance(const Vec3& p, const std::vector<Triangle>& triangles) {
    double best = 1e300;
    for (const auto& t : triangles)
        best = std::min(best, (p - closestOnTriangle(p, t[0], t[1], t[2])).norm());
    return best;
}

// The smallest distance from the centre to a triangle: inside it the mesh surely contains x.
double innerRadius(const Vec3& centre, const std::vector<Triangle>& triangles) {
    return bruteForceDistance(centre, triangles);
}

Region stlRegion(std::shared_ptr<const SurfaceMesh> surface) {
    Region r;
    r.shape = RegionShape::stl;
    r.surface = std::move(surface);
    return r;
}

} // namespace

TEST(StlRegion, SphereGivesTheAnalyticCellsOutsideTheFacetShell) {
    TempDir dir;
    const Grid g({32, 32, 32}, Vec3::Zero(), Vec3::Ones());
    const Vec3 c(0.51, 0.48, 0.5);
    const double R = 0.3;
    const auto triangles = icosphere(c, R, 3);
    writeBinaryStl(dir.path / "sphere.stl", triangles);
    const Region stl = stlRegion(SurfaceMesh::read(dir.path / "sphere.stl", {}));
    Region sphere;
    sphere.shape = RegionShape::sphere;
    sphere.centre = c;
    sphere.radius = R;
    const double inner = innerRadius(c, triangles);
    int differ = 0, inShell = 0;
    for (int k = 0; k < 32; ++k)
        for (int j = 0; j < 32; ++j)
            for (int i = 0; i < 32; ++i) {
                const Vec3 x = g.cellCentre(i, j, k);
                const double r = (x - c).norm();
                const bool shell = r >= inner && r <= R;
                inShell += shell;
                if (stl.contains(x) != sphere.contains(x)) {
                    ++differ;
                    EXPECT_TRUE(shell) << "cell " << i << " " << j << " " << k << " at r = " << r;
                }
            }
    std::printf("STL icosphere (1280 triangles, inner radius %.6f of %.2f): %d of %d shell cells "
                "differ from the analytic sphere\n",
                inner, R, differ, inShell);
}

TEST(StlRegion, SignedDistanceIsTheExactDistanceToTheTriangles) {
    TempDir dir;
    const double dx = 1.0 / 32;
    const Vec3 c(0.51, 0.48, 0.5);
    const double R = 0.3;
    const auto triangles = icosphere(c, R, 3);
    writeBinaryStl(dir.path / "sphere.stl", triangles);
    const auto mesh = SurfaceMesh::read(dir.path / "sphere.stl", {});
    EXPECT_EQ(mesh->triangles(), 1280);
    const double inner = innerRadius(c, triangles);
    for (int n = 0; n < 150; ++n) {
        // Points from the centre out to beyond the box, on scattered directions.
        const double r = 0.6 * R * (n % 30) / 15.0 + 0.001;
        const Vec3 dir3 =
            Vec3(std::sin(1.7 * n), std::cos(2.3 * n), std::sin(0.9 * n + 1)).normalized();
        const Vec3 x = c + r * dir3;
        const double d = mesh->signedDistance(x);
        EXPECT_NEAR(std::abs(d), bruteForceDistance(x, triangles), 1e-9 * dx) << "r = " << r;
        if (r < inner) {
            EXPECT_LT(d, 0) << "r = " << r;
        }
        if (r > R) {
            EXPECT_GT(d, 0) << "r = " << r;
        }
    }
}

TEST(StlRegion, PlacementMovesTheSurface) {
    TempDir dir;
    const auto triangles = icosphere(Vec3(0.2, 0.1, -0.1), 0.25, 2);
    writeBinaryStl(dir.path / "s.stl", triangles);
    const auto plain = SurfaceMesh::read(dir.path / "s.stl", {});
    SurfaceMesh::Placement placement;
    placement.scale = 2;
    placement.rotateDegrees = Vec3(30, -45, 60);
    placement.translate = Vec3(1, 2, 3);
    const auto moved = SurfaceMesh::read(dir.path / "s.stl", placement);
    const Vec3 r = placement.rotateDegrees * (M_PI / 180);
    const Eigen::Matrix3d rot =
        (Eigen::AngleAxisd(r[2], Vec3::UnitZ()) * Eigen::AngleAxisd(r[1], Vec3::UnitY()) *
         Eigen::AngleAxisd(r[0], Vec3::UnitX()))
            .toRotationMatrix();
    for (int n = 0; n < 40; ++n) {
        const Vec3 x(0.4 * std::sin(n), 0.3 * std::cos(1.3 * n), 0.35 * std::sin(0.7 * n));
        const Vec3 y = rot * (2 * x) + placement.translate;
        EXPECT_NEAR(moved->signedDistance(y), 2 * plain->signedDistance(x), 1e-9);
    }
}

TEST(StlRegion, AsciiAndBinaryFilesGiveTheSameRegion) {
    TempDir dir;
    const auto triangles = icosphere(Vec3(0.5, 0.5, 0.5), 0.3, 2);
    writeBinaryStl(dir.path / "b.stl", triangles);
    writeAsciiStl(dir.path / "a.stl", triangles);
    const auto a = SurfaceMesh::read(dir.path / "a.stl", {});
    const auto b = SurfaceMesh::read(dir.path / "b.stl", {});
    EXPECT_EQ(a->triangles(), b->triangles());
    for (int n = 0; n < 100; ++n) {
        const Vec3 x(0.5 + 0.4 * std::sin(n), 0.5 + 0.4 * std::cos(1.7 * n),
                     0.5 + 0.4 * std::sin(2.9 * n));
        EXPECT_EQ(a->signedDistance(x) < 0, b->signedDistance(x) < 0);
        EXPECT_NEAR(a->signedDistance(x), b->signedDistance(x), 1e-12);
    }
}

TEST(StlRegion, BadFilesAreErrorsWithAReason) {
    TempDir dir;
    const auto expectError = [&](const std::filesystem::path& file, const char* words) {
        try {
            SurfaceMesh::read(file, {});
            ADD_FAILURE() << file << " was read";
        } catch (const std::invalid_argument& e) {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    };
    expectError(dir.path / "none.stl", "no such file");
    {
        std::ofstream out(dir.path / "text.stl");
        out << "this is not a surface\n";
    }
    expectError(dir.path / "text.stl", "is not an STL file");
    auto open = icosphere(Vec3::Zero(), 1, 1);
    open.pop_back(); // a hole of one triangle: three open edges
    writeBinaryStl(dir.path / "open.stl", open);
    expectError(dir.path / "open.stl", "3 open or non-manifold edges");
}
