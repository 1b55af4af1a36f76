#pragma once
// A closed triangulated surface read from an STL file (ASCII or binary) by VTK's vtkSTLReader,
// placed by a scale, rotations about x, y and z (degrees, in that order, about the origin) and a
// translation, and the signed distance to it (vtkImplicitPolyDataDistance: the exact distance to
// the nearest triangle, negative inside, the normals oriented outward by vtkPolyDataNormals).
// setFields' `shape = stl` regions (Regions.hpp) are these.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>

#include "core/Vec3.hpp"

namespace fieldkit {

class SurfaceMesh {
public:
    struct Placement {
        double scale = 1;
        Vec3 rotateDegrees = Vec3::Zero();
        Vec3 translate = Vec3::Zero();
    };

    // std::invalid_argument with a reason for a user (a missing file, a file that is not STL,
    // a surface that is not closed: "3 open edges") before anything is computed.
    static std::shared_ptr<const SurfaceMesh> read(const std::filesystem::path& file,
                                                   const Placement& placement);
    ~SurfaceMesh();

    // Thread-safe (VTK's locator is not: calls are serialised).
    double signedDistance(const Vec3& x) const;
    std::int64_t triangles() const;
    // The placed surface's bounding box.
    Vec3 lower() const;
    Vec3 upper() const;

private:
    SurfaceMesh();
    struct Impl;
    std::unique_ptr<Impl> impl_;
    mutable std::mutex mutex_;
};

} // namespace fieldkit
