#include "output/VtkFiles.hpp"

#include <vtkAOSDataArrayTemplate.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLWriter.h>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

namespace fieldkit {

namespace {

template <class T>
using Array = vtkAOSDataArrayTemplate<T>;

// The interior cells of `f`, tuples in VTK's cell order (x fastest), components interleaved.
template <class T>
vtkSmartPointer<Array<T>> cellArray(const std::string& name, const Field<T>& f) {
    const Box in = f.interior();
    const int nc = f.components();
    auto array = vtkSmartPointer<Array<T>>::New();
    array->SetName(name.c_str());
    array->SetNumberOfComponents(nc);
    array->SetNumberOfTuples(in.count());
    T* out = array->GetPointer(0);
    const auto v = f.view();
    vtkIdType n = 0;
    for (int k = in.lo[2]; k <= in.hi[2]; ++k)
        for (int j = in.lo[1]; j <= in.hi[1]; ++j)
            for (int i = in.lo[0]; i <= in.hi[0]; ++i)
                for (int c = 0; c < nc; ++c) out[n++] = v(i, j, k, c);
    return array;
}

// Rows of `columns` (structure of arrays) as one interleaved point-data array.
vtkSmartPointer<vtkDoubleArray> pointArray(const std::string& name,
                                           const std::vector<const std::vector<double>*>& columns,
                                           std::size_t count) {
    auto array = vtkSmartPointer<vtkDoubleArray>::New();
    array->SetName(name.c_str());
    const int nc = int(columns.size());
    array->SetNumberOfComponents(nc);
    array->SetNumberOfTuples(vtkIdType(count));
    double* out = array->GetPointer(0);
    for (std::size_t p = 0; p < count; ++p)
        for (int c = 0; c < nc; ++c) out[p * std::size_t(nc) + std::size_t(c)] = (*columns[c])[p];
    return array;
}

void addTimeValue(vtkDataObject* data, double time) {
    auto t = vtkSmartPointer<vtkDoubleArray>::New();
    t->SetName("TimeValue");
    t->SetNumberOfTuples(1);
    t->SetValue(0, time);
    data->GetFieldData()->AddArray(t);
}

// Appended raw binary, zlib; written to memory and put into place atomically.
void writeAtomically(vtkXMLWriter* writer, const std::filesystem::path& file) {
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToZLib();
    writer->WriteToOutputStringOn();
    if (writer->Write() != 1)
        throw RunError(file.string() + ": VTK could not write the file (error code " +
                       std::to_string(writer->GetErrorCode()) + ")");
    io::atomicWriteFile(file, writer->GetOutputString());
}

} // namespace

void writeVtkImageData(const std::filesystem::path& file, const Grid& grid, double time,
                       const std::vector<NamedField>& fields) {
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(grid.cells(0) + 1, grid.cells(1) + 1, grid.cells(2) + 1);
    image->SetOrigin(grid.origin()[0], grid.origin()[1], grid.origin()[2]);
    image->SetSpacing(grid.spacing(0), grid.spacing(1), grid.spacing(2));
    for (const NamedField& f : fields)
        std::visit(
            [&](const auto& field) { image->GetCellData()->AddArray(cellArray(f.name, field)); },
            *f.field);
    addTimeValue(image, time);
    auto writer = vtkSmartPointer<vtkXMLImageDataWriter>::New();
    writer->SetInputData(image);
    writeAtomically(writer, file);
}

void writeVtkParticles(const std::filesystem::path& file, const ParticleSet& particles,
                       double time) {
    const std::size_t n = particles.size();
    auto points = vtkSmartPointer<vtkPoints>::New();
    points->SetDataTypeToDouble();
    points->SetNumberOfPoints(vtkIdType(n));
    auto vertices = vtkSmartPointer<vtkCellArray>::New();
    vertices->AllocateExact(vtkIdType(n), vtkIdType(n));
    for (std::size_t p = 0; p < n; ++p) {
        points->SetPoint(vtkIdType(p), particles.x[0][p], particles.x[1][p], particles.x[2][p]);
        const vtkIdType id = vtkIdType(p);
        vertices->InsertNextCell(1, &id);
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetVerts(vertices);
    auto* data = poly->GetPointData();
    data->AddArray(pointArray("v", {&particles.v[0], &particles.v[1], &particles.v[2]}, n));
    data->AddArray(pointArray("mass", {&particles.mass}, n));
    if (particles.hasAffine()) {
        std::vector<const std::vector<double>*> c;
        for (const auto& column : particles.C) c.push_back(&column);
        data->AddArray(pointArray("C", c, n));
    }
    if (particles.hasCirculation())
        data->AddArray(pointArray(
            "alpha", {&particles.alpha[0], &particles.alpha[1], &particles.alpha[2]}, n));
    addTimeValue(poly, time);
    auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    writer->SetInputData(poly);
    writeAtomically(writer, file);
}

std::string vtkGridFileName(const std::string& caseName, const std::string& timeName) {
    return caseName + "_" + timeName + ".vti";
}

std::string vtkParticleFileName(const std::string& caseName, const std::string& timeName) {
    return caseName + "_particles_" + timeName + ".vtp";
}

} // namespace fieldkit
