#include "initial/SurfaceMesh.hpp"

#include <vtkCleanPolyData.h>
#include <vtkFeatureEdges.h>
#include <vtkImplicitPolyDataDistance.h>
#include <vtkNew.h>
#include <vtkObject.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>
#include <vtkTriangleFilter.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace fieldkit {

struct SurfaceMesh::Impl {
    vtkSmartPointer<vtkPolyData> surface;
    vtkNew<vtkImplicitPolyDataDistance> distance;
};

SurfaceMesh::SurfaceMesh() : impl_(std::make_unique<Impl>()) {}
SurfaceMesh::~SurfaceMesh() = default;

namespace {

// VTK reports a bad file on its own output window; the caller's one error line says it instead.
struct QuietVtk {
    QuietVtk() { vtkObject::GlobalWarningDisplayOff(); }
    ~QuietVtk() { vtkObject::GlobalWarningDisplayOn(); }
};

Eigen::Matrix3d rotation(const Vec3& degrees) {
    const Vec3 r = degrees * (std::numbers::pi / 180.0);
    const Eigen::Matrix3d x = Eigen::AngleAxisd(r[0], Vec3::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d y = Eigen::AngleAxisd(r[1], Vec3::UnitY()).toRotationMatrix();
    const Eigen::Matrix3d z = Eigen::AngleAxisd(r[2], Vec3::UnitZ()).toRotationMatrix();
    return z * y * x; // x first
}

} // namespace

std::shared_ptr<const SurfaceMesh> SurfaceMesh::read(const std::filesystem::path& file,
                                                     const Placement& placement) {
    if (!std::filesystem::is_regular_file(file))
        throw std::invalid_argument(file.string() + ": no such file");
    const QuietVtk quiet;
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName(file.string().c_str());
    reader->Update();
    if (reader->GetErrorCode() != 0 || !reader->GetOutput() ||
        reader->GetOutput()->GetNumberOfPolys() == 0)
        throw std::invalid_argument(file.string() + " is not an STL file (no triangle read)");
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(reader->GetOutputPort());
    vtkNew<vtkCleanPolyData> clean; // merges the vertices STL repeats per triangle
    clean->SetInputConnection(triangles->GetOutputPort());
    clean->PointMergingOn();
    clean->SetTolerance(0.0);
    clean->Update();

    vtkNew<vtkFeatureEdges> edges;
    edges->SetInputConnection(clean->GetOutputPort());
    edges->BoundaryEdgesOn();
    edges->NonManifoldEdgesOn();
    edges->FeatureEdgesOff();
    edges->ManifoldEdgesOff();
    edges->Update();
    if (const vtkIdType open = edges->GetOutput()->GetNumberOfLines(); open > 0)
        throw std::invalid_argument(file.string() + " is not a closed surface (" +
                                    std::to_string(open) +
                                    " open or non-manifold edges): inside and outside are "
                                    "undefined");

    vtkSmartPointer<vtkPolyData> placed = vtkSmartPointer<vtkPolyData>::New();
    placed->DeepCopy(clean->GetOutput());
    const Eigen::Matrix3d R = rotation(placement.rotateDegrees);
    vtkPoints* points = placed->GetPoints();
    vtkNew<vtkPoints> moved;
    moved->SetDataTypeToDouble();
    moved->SetNumberOfPoints(points->GetNumberOfPoints());
    for (vtkIdType p = 0; p < points->GetNumberOfPoints(); ++p) {
        double x[3];
        points->GetPoint(p, x);
        const Vec3 y = R * (placement.scale * Vec3(x[0], x[1], x[2])) + placement.translate;
        moved->SetPoint(p, y[0], y[1], y[2]);
    }
    placed->SetPoints(moved);

    vtkNew<vtkPolyDataNormals> normals; // outward, so that the distance is negative inside
    normals->SetInputData(placed);
    normals->ComputeCellNormalsOn();
    normals->ComputePointNormalsOn();
    normals->SplittingOff();
    normals->ConsistencyOn();
    normals->AutoOrientNormalsOn();
    normals->Update();

    std::shared_ptr<SurfaceMesh> mesh(new SurfaceMesh());
    mesh->impl_->surface = normals->GetOutput();
    mesh->impl_->distance->SetInput(mesh->impl_->surface);
    return mesh;
}

double SurfaceMesh::signedDistance(const Vec3& x) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    double p[3] = {x[0], x[1], x[2]};
    return impl_->distance->EvaluateFunction(p);
}

std::int64_t SurfaceMesh::triangles() const { return impl_->surface->GetNumberOfPolys(); }

Vec3 SurfaceMesh::lower() const {
    double b[6];
    impl_->surface->GetBounds(b);
    return {b[0], b[2], b[4]};
}

Vec3 SurfaceMesh::upper() const {
    double b[6];
    impl_->surface->GetBounds(b);
    return {b[1], b[3], b[5]};
}

} // namespace fieldkit
