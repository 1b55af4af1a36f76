#pragma once
// The uniform Cartesian grid of METHODS §0: values at cell centres x_i = origin + (i + ½) dx,
// walls on the box faces. The grid knows its global cell counts and the box this process owns.
#include <array>
#include <string>
#include <string_view>

#include "core/Box.hpp"
#include "core/Vec3.hpp"

namespace fieldkit {

enum class BoundaryKind { periodic, wall, movingWall, inlet, outlet };
enum Face : int { xmin = 0, xmax, ymin, ymax, zmin, zmax };
inline constexpr std::array<const char*, 6> faceNames{"xmin", "xmax", "ymin",
                                                      "ymax", "zmin", "zmax"};

std::string_view toString(BoundaryKind kind);

// What a face does, and its values where the kind needs them.
struct FaceCondition {
    BoundaryKind kind = BoundaryKind::periodic;
    Vec3 velocity = Vec3::Zero(); // movingWall, inlet
    double pressure = 0.0;        // outlet
};

class Grid {
public:
    Grid() = default;
    Grid(Index3 cells, const Vec3& origin, const Vec3& length,
         const std::array<FaceCondition, 6>& faces = {});

    const Index3& cells() const { return cells_; }
    int cells(int axis) const { return cells_[axis]; }
    const Vec3& origin() const { return origin_; }
    const Vec3& length() const { return length_; }
    const Vec3& spacing() const { return spacing_; }
    double spacing(int axis) const { return spacing_[axis]; }
    double cellVolume() const { return spacing_.prod(); }
    std::int64_t cellCount() const { return global().count(); }
    Vec3 centre() const { return origin_ + 0.5 * length_; }

    // All cells of the grid, and the cells this process owns (the whole grid when serial).
    Box global() const { return {{0, 0, 0}, {cells_[0] - 1, cells_[1] - 1, cells_[2] - 1}}; }
    const Box& local() const { return local_; }
    void setLocal(const Box& owned) { local_ = owned; }

    Vec3 cellCentre(int i, int j, int k) const {
        return {origin_[0] + (i + 0.5) * spacing_[0], origin_[1] + (j + 0.5) * spacing_[1],
                origin_[2] + (k + 0.5) * spacing_[2]};
    }

    const FaceCondition& face(Face f) const { return faces_[f]; }
    const std::array<FaceCondition, 6>& faces() const { return faces_; }
    bool periodic(int axis) const {
        return faces_[2 * axis].kind == BoundaryKind::periodic &&
               faces_[2 * axis + 1].kind == BoundaryKind::periodic;
    }
    bool fullyPeriodic() const { return periodic(0) && periodic(1) && periodic(2); }

    // Wraps a position into [origin, origin + length) along every periodic axis.
    Vec3 wrap(Vec3 x) const;
    // The separation a - b with the minimum-image convention on periodic axes.
    Vec3 minimumImage(const Vec3& a, const Vec3& b) const;

private:
    Index3 cells_{1, 1, 1};
    Vec3 origin_ = Vec3::Zero();
    Vec3 length_ = Vec3::Ones();
    Vec3 spacing_ = Vec3::Ones();
    std::array<FaceCondition, 6> faces_{};
    Box local_{{0, 0, 0}, {0, 0, 0}};
};

} // namespace fieldkit
