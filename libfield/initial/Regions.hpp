#pragma once
// The [region.NAME] sections of setFieldsDict: a box, sphere, cylinder or closed STL surface
// (SurfaceMesh.hpp) that sets, inside it,
// the velocity, the lbm3d solid mask and whether pic3d seeds particles there. Regions apply in
// file order (a later one wins where they overlap); a cell is inside when its centre is, a
// particle when its cell is. Shapes are not wrapped across periodic faces.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/Field.hpp"
#include "core/Vec3.hpp"

namespace fieldkit {

enum class RegionShape { box, sphere, cylinder, stl };

class SurfaceMesh;

struct Region {
    std::string name;
    RegionShape shape = RegionShape::box;
    Vec3 min = Vec3::Zero(), max = Vec3::Zero(); // box (closed: min <= x <= max)
    Vec3 centre = Vec3::Zero();                  // sphere, cylinder (its mid-point)
    double radius = 0;                           // sphere, cylinder
    Vec3 axis = Vec3::UnitZ();                   // cylinder, unit length
    std::optional<double> length;                // cylinder; infinite along its axis without
    std::shared_ptr<const SurfaceMesh> surface;  // stl: the placed, closed surface
    std::optional<Vec3> U;
    std::optional<bool> solid;
    std::optional<bool> seedParticles;

    bool contains(const Vec3& x) const;
    // The signed distance from x to the shape's surface: negative inside, exact for all three
    // shapes (a box's and a finite cylinder's measured to their nearest face, edge or corner).
    double signedDistance(const Vec3& x) const;
};

// What forceCoefficients takes by default from the solid regions (solid = true) of a case: the
// sum of their frontal areas normal to dragDir from their shapes (a sphere π r²; a cylinder
// across the drag 2 r L with L its length or, infinite, the box's extent along its axis (a 2D
// case's one-cell span); along it π r²; a box its projected faces, clipped to the domain; none
// for an STL surface or an infinite oblique cylinder), and the first solid region's centre and
// size (a diameter; a box's extent along the first axis across the drag).
struct ObstacleReference {
    std::optional<double> area, length;
    std::optional<Vec3> centre;
    std::string description; // of the area, for the log
};
ObstacleReference obstacleReference(const std::vector<Region>& regions, const Vec3& dragDir,
                                    const Grid& grid);

// U = region U in the cells inside each region that sets one.
void applyRegionVelocity(const std::vector<Region>& regions, VectorField& U);

// 1 in the cells the last region containing them marks solid, 0 elsewhere.
Field<std::uint8_t> solidMask(const std::vector<Region>& regions, const Grid& grid);

// The signed distance to the solid of the regions at each cell centre (negative in solids), the
// regions combined in file order as the mask is (solid: the union, min(d, d_r); solid = false:
// the region carved out, max(d, −d_r)); empty if no region sets solid = true. lbm3d's
// interpolated bounce-back places the wall where it crosses zero along each link.
std::optional<ScalarField> solidDistance(const std::vector<Region>& regions, const Grid& grid);

// Whether a point (a cell centre) is seeded: `everywhere` ([initial] seedParticles) unless the
// last region containing it that says otherwise.
bool seededAt(const Vec3& x, bool everywhere, const std::vector<Region>& regions);

} // namespace fieldkit
