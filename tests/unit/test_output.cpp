// The output module: toVTK's VTK files read back with VTK's own readers, the .pvd and XDMF
// indexes parsed as XML and checked against what was written, the grid-dataset shapes, the CSV
// reading behind plotDiagnostics and the gnuplot quoting.
#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUtilities.h>

#include <map>
#include <set>

#include "TempDir.hpp"
#include "core/Error.hpp"
#include "io/FieldFile.hpp"
#include "output/CsvTable.hpp"
#include "output/Gnuplot.hpp"
#include "output/GridDataset.hpp"
#include "output/PvdIndex.hpp"
#include "output/VtkFiles.hpp"
#include "output/XdmfIndex.hpp"
#include "output/Xml.hpp"

using namespace fieldkit;
namespace fs = std::filesystem;

namespace {

const Grid grid({3, 4, 5}, Vec3(-1.0, 0.5, 2.0), Vec3(1.5, 2.0, 3.0));

// A field whose every value differs: value = c + 10 i + 100 j + 1000 k + offset.
template <class T>
Field<T> numbered(int components, double offset = 0) {
    Field<T> f(grid, components);
    for (int c = 0; c < components; ++c)
        for (int k = 0; k < grid.cells(2); ++k)
            for (int j = 0; j < grid.cells(1); ++j)
                for (int i = 0; i < grid.cells(0); ++i)
                    f(i, j, k, c) = T(std::uint8_t(c + 10 * i + 100 * j + 1000 * k + offset) +
                                      (std::is_integral_v<T> ? 0.0 : 0.25 + offset));
    return f;
}

vtkSmartPointer<vtkXMLDataElement> readXml(const fs::path& file) {
    return vtkSmartPointer<vtkXMLDataElement>::Take(
        vtkXMLUtilities::ReadElementFromFile(file.c_str()));
}

std::vector<vtkXMLDataElement*> children(vtkXMLDataElement* e, const std::string& name) {
    std::vector<vtkXMLDataElement*> out;
    for (int n = 0; n < e->GetNumberOfNestedElements(); ++n)
        if (name == e->GetNestedElement(n)->GetName()) out.push_back(e->GetNestedElement(n));
    return out;
}

template <class T>
void expectCellArrayEquals(vtkDataArray* array, const Field<T>& f, int vtkType) {
    ASSERT_NE(array, nullptr);
    EXPECT_EQ(array->GetDataType(), vtkType);
    ASSERT_EQ(array->GetNumberOfComponents(), f.components());
    ASSERT_EQ(array->GetNumberOfTuples(), grid.cellCount());
    vtkIdType cell = 0;
    for (int k = 0; k < grid.cells(2); ++k)
        for (int j = 0; j < grid.cells(1); ++j)
            for (int i = 0; i < grid.cells(0); ++i, ++cell)
                for (int c = 0; c < f.components(); ++c)
                    ASSERT_EQ(array->GetComponent(cell, c), double(f(i, j, k, c)))
                        << "cell " << i << " " << j << " " << k << " component " << c;
}

} // namespace

TEST(VtkFiles, ImageDataReadBackByVtkHoldsTheGridAndEveryFieldExactly) {
    test::TempDir dir;
    const AnyField U = numbered<double>(3);
    const AnyField p = numbered<float>(1, 0.5);
    const AnyField solid = numbered<std::uint8_t>(1);
    const auto file = dir.path / "case_0.5.vti";
    writeVtkImageData(file, grid, 0.5, {{"U", &U}, {"p", &p}, {"solid", &solid}});

    const std::string text = test::readText(file);
    EXPECT_NE(text.find("compressor=\"vtkZLibDataCompressor\""), std::string::npos);
    EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);

    auto reader = vtkSmartPointer<vtkXMLImageDataReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    int dims[3];
    image->GetDimensions(dims);
    EXPECT_EQ(dims[0], 4);
    EXPECT_EQ(dims[1], 5);
    EXPECT_EQ(dims[2], 6);
    for (int a = 0; a < 3; ++a) {
        EXPECT_EQ(image->GetOrigin()[a], grid.origin()[a]);
        EXPECT_EQ(image->GetSpacing()[a], grid.spacing(a));
    }
    EXPECT_EQ(image->GetCellData()->GetNumberOfArrays(), 3);
    expectCellArrayEquals(image->GetCellData()->GetArray("U"), std::get<Field<double>>(U),
                          VTK_DOUBLE);
    expectCellArrayEquals(image->GetCellData()->GetArray("p"), std::get<Field<float>>(p),
                          VTK_FLOAT);
    expectCellArrayEquals(image->GetCellData()->GetArray("solid"),
                          std::get<Field<std::uint8_t>>(solid), VTK_UNSIGNED_CHAR);
    ASSERT_NE(image->GetFieldData()->GetArray("TimeValue"), nullptr);
    EXPECT_EQ(image->GetFieldData()->GetArray("TimeValue")->GetComponent(0, 0), 0.5);
}

TEST(VtkFiles, ParticlesReadBackByVtkHoldPositionsAndEveryQuantityExactly) {
    test::TempDir dir;
    ParticleSet ps;
    ps.enableAffine();
    ps.enableCirculation();
    for (int p = 0; p < 7; ++p) {
        ps.push_back(Vec3(0.1 * p, 0.2 * p, 0.3 * p), Vec3(p, -p, 2 * p), 1.0 + p);
        for (int c = 0; c < 9; ++c) ps.C[c].back() = 0.01 * (10 * p + c);
        for (int a = 0; a < 3; ++a) ps.alpha[a].back() = -0.5 * p + a;
    }
    const auto file = dir.path / "case_particles_1.vtp";
    writeVtkParticles(file, ps, 1.0);

    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    ASSERT_EQ(poly->GetNumberOfPoints(), 7);
    EXPECT_EQ(poly->GetNumberOfVerts(), 7);
    vtkPointData* pd = poly->GetPointData();
    ASSERT_NE(pd->GetArray("v"), nullptr);
    ASSERT_NE(pd->GetArray("mass"), nullptr);
    ASSERT_NE(pd->GetArray("C"), nullptr);
    ASSERT_NE(pd->GetArray("alpha"), nullptr);
    EXPECT_EQ(pd->GetArray("C")->GetNumberOfComponents(), 9);
    for (vtkIdType p = 0; p < 7; ++p) {
        for (int a = 0; a < 3; ++a) {
            EXPECT_EQ(poly->GetPoint(p)[a], ps.x[a][p]);
            EXPECT_EQ(pd->GetArray("v")->GetComponent(p, a), ps.v[a][p]);
            EXPECT_EQ(pd->GetArray("alpha")->GetComponent(p, a), ps.alpha[a][p]);
        }
        for (int c = 0; c < 9; ++c) EXPECT_EQ(pd->GetArray("C")->GetComponent(p, c), ps.C[c][p]);
        EXPECT_EQ(pd->GetArray("mass")->GetComponent(p, 0), ps.mass[p]);
    }
}

TEST(VtkFiles, ParticlesWithoutAffineOrCirculationHaveNoSuchArrays) {
    test::TempDir dir;
    ParticleSet ps;
    ps.push_back(Vec3(0.1, 0.2, 0.3), Vec3(1, 2, 3), 1.0);
    writeVtkParticles(dir.path / "p.vtp", ps, 0.0);
    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName((dir.path / "p.vtp").c_str());
    reader->Update();
    EXPECT_EQ(reader->GetOutput()->GetPointData()->GetArray("C"), nullptr);
    EXPECT_EQ(reader->GetOutput()->GetPointData()->GetArray("alpha"), nullptr);
    EXPECT_EQ(reader->GetOutput()->GetPointData()->GetNumberOfArrays(), 2);
}

TEST(PvdIndex, ListsThisCasesFilesByTimeAndPartAndNothingElse) {
    test::TempDir dir;
    const std::string name = "a&b";
    for (const std::string& f :
         {vtkGridFileName(name, "0.5"), vtkParticleFileName(name, "0.5"),
          vtkGridFileName(name, "10"), vtkGridFileName(name, "2"), std::string(".a&b_3.vti.tmp.1"),
          std::string("other_1.vti"), std::string("a&b_x.vti"), std::string("a&b_1.vtp")})
        test::writeText(dir.path / f, "x");
    const auto pvd = writePvdIndex(dir.path, name);
    EXPECT_EQ(pvd, dir.path / "a&b.pvd");
    auto root = readXml(pvd);
    ASSERT_NE(root, nullptr);
    EXPECT_STREQ(root->GetAttribute("type"), "Collection");
    const auto sets = children(root->FindNestedElementWithName("Collection"), "DataSet");
    const std::vector<std::tuple<double, int, std::string>> expected{
        {0.5, 0, "a&b_0.5.vti"},
        {0.5, 1, "a&b_particles_0.5.vtp"},
        {2, 0, "a&b_2.vti"},
        {10, 0, "a&b_10.vti"}};
    ASSERT_EQ(sets.size(), expected.size());
    for (std::size_t n = 0; n < sets.size(); ++n) {
        EXPECT_EQ(std::stod(sets[n]->GetAttribute("timestep")), std::get<0>(expected[n]));
        EXPECT_EQ(std::stoi(sets[n]->GetAttribute("part")), std::get<1>(expected[n]));
        EXPECT_EQ(sets[n]->GetAttribute("file"), std::get<2>(expected[n]));
    }
}

TEST(GridDataset, ShapesAreClassifiedByLayout) {
    auto shape = [](std::vector<std::uint64_t> dims) {
        io::DatasetInfo info;
        info.dims = std::move(dims);
        return gridDatasetShape(info, grid);
    };
    EXPECT_EQ(shape({5, 4, 3})->components, 1);
    EXPECT_EQ(shape({5, 4, 3, 6})->components, 6);
    EXPECT_EQ(shape({5, 4, 3, 6})->layout, DatasetLayout::pointMajor);
    EXPECT_EQ(shape({19, 5, 4, 3})->components, 19);
    EXPECT_EQ(shape({19, 5, 4, 3})->layout, DatasetLayout::componentMajor);
    EXPECT_FALSE(shape({3, 4, 5}));
    EXPECT_FALSE(shape({7, 3}));
    EXPECT_FALSE(shape({5, 4, 3, 2, 1}));
}

TEST(GridDataset, ReadsEachStoredTypeAndLayoutAsWritten) {
    test::TempDir dir;
    const auto f = numbered<float>(19);
    const auto s = numbered<std::uint8_t>(1);
    {
        io::FieldFileWriter w(dir.path / "fields.h5", grid, {});
        w.writeComponentMajor("f", f);
        w.write("solid", s);
    }
    const io::FieldFileReader r(dir.path / "fields.h5", grid);
    const AnyField fr = readGridDataset(r, "f", grid);
    const AnyField sr = readGridDataset(r, "solid", grid);
    ASSERT_TRUE(std::holds_alternative<Field<float>>(fr));
    ASSERT_TRUE(std::holds_alternative<Field<std::uint8_t>>(sr));
    EXPECT_EQ(componentsOf(fr), 19);
    EXPECT_TRUE(std::equal(f.data(), f.data() + f.size(), std::get<Field<float>>(fr).data()));
    EXPECT_TRUE(
        std::equal(s.data(), s.data() + s.size(), std::get<Field<std::uint8_t>>(sr).data()));
    EXPECT_EQ(valueAt(fr, 2, 3, 4, 18), double(f(2, 3, 4, 18)));
}

TEST(XdmfIndex, DescribesEveryPointMajorGridDatasetOfEveryTime) {
    test::TempDir dir;
    const fs::path caseDir = dir.path / "my<case>";
    std::map<std::string, std::set<std::string>> written{
        {"0", {"U", "solid", "stress", "f"}}, {"0.5", {"U", "p", "solid", "stress", "f"}}};
    for (const auto& [time, names] : written) {
        fs::create_directories(caseDir / time);
        io::FieldFileWriter w(caseDir / time / "fields.h5", grid, {std::stod(time), 0, "test"});
        w.write("U", numbered<double>(3));
        if (names.count("p")) w.write("p", numbered<float>(1));
        w.write("solid", numbered<std::uint8_t>(1));
        w.write("stress", numbered<double>(6));
        w.writeComponentMajor("f", numbered<double>(19));
    }
    fs::create_directories(caseDir / "1"); // a time without fields.h5: not listed
    writeXdmfIndex(caseDir, grid);
    EXPECT_EQ(xdmfIndexPath(caseDir), caseDir / "my<case>.xmf");
    auto root = readXml(xdmfIndexPath(caseDir));
    ASSERT_NE(root, nullptr);
    vtkXMLDataElement* collection = root->FindNestedElementWithName("Domain")->GetNestedElement(0);
    EXPECT_STREQ(collection->GetAttribute("Name"), "my<case>");
    EXPECT_STREQ(collection->GetAttribute("CollectionType"), "Temporal");
    const auto grids = children(collection, "Grid");
    ASSERT_EQ(grids.size(), 2u);
    const std::map<std::string, std::string> types{
        {"U", "Vector"}, {"p", "Scalar"}, {"solid", "Scalar"}, {"stress", "Tensor6"}};
    const std::map<std::string, std::string> dims{
        {"U", "5 4 3 3"}, {"p", "5 4 3"}, {"solid", "5 4 3"}, {"stress", "5 4 3 6"}};
    const std::map<std::string, std::string> numbers{
        {"U", "Float8"}, {"p", "Float4"}, {"solid", "UChar1"}, {"stress", "Float8"}};
    for (std::size_t n = 0; n < grids.size(); ++n) {
        const std::string time = n == 0 ? "0" : "0.5";
        vtkXMLDataElement* g = grids[n];
        EXPECT_EQ(g->GetAttribute("Name"), time);
        EXPECT_EQ(std::stod(g->FindNestedElementWithName("Time")->GetAttribute("Value")),
                  std::stod(time));
        vtkXMLDataElement* topology = g->FindNestedElementWithName("Topology");
        EXPECT_STREQ(topology->GetAttribute("TopologyType"), "3DCoRectMesh");
        EXPECT_STREQ(topology->GetAttribute("Dimensions"), "6 5 4"); // nz+1 ny+1 nx+1
        vtkXMLDataElement* geometry = g->FindNestedElementWithName("Geometry");
        EXPECT_STREQ(geometry->GetAttribute("GeometryType"), "ORIGIN_DXDYDZ");
        EXPECT_STREQ(geometry->GetNestedElement(0)->GetCharacterData(), "2 0.5 -1");
        EXPECT_STREQ(geometry->GetNestedElement(1)->GetCharacterData(),
                     "0.59999999999999998 0.5 0.5");
        std::set<std::string> listed;
        for (vtkXMLDataElement* a : children(g, "Attribute")) {
            const std::string name = a->GetAttribute("Name");
            listed.insert(name);
            EXPECT_STREQ(a->GetAttribute("Center"), "Cell");
            EXPECT_EQ(a->GetAttribute("AttributeType"), types.at(name));
            vtkXMLDataElement* item = a->GetNestedElement(0);
            EXPECT_EQ(item->GetAttribute("Dimensions"), dims.at(name));
            EXPECT_EQ(std::string(item->GetAttribute("NumberType")) +
                          item->GetAttribute("Precision"),
                      numbers.at(name));
            EXPECT_STREQ(item->GetAttribute("Format"), "HDF");
            EXPECT_EQ(item->GetCharacterData(), time + "/fields.h5:/" + name);
        }
        std::set<std::string> expected = written[time];
        expected.erase("f"); // component-major: no XDMF attribute
        EXPECT_EQ(listed, expected) << "time " << time;
    }
}

TEST(CsvTable, ReadsHeaderAndRowsSkippingCommentsAndAnIncompleteLastLine) {
    test::TempDir dir;
    test::writeText(dir.path / "d.csv", "# definitions\ntime,a,b\n0,1,2\n0.5,nan,4\n1,5");
    const CsvTable t = readCsvTable(dir.path / "d.csv");
    EXPECT_EQ(t.columns, (std::vector<std::string>{"time", "a", "b"}));
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_TRUE(std::isnan(t.rows[1][1]));
    EXPECT_EQ(t.column("b"), 2u);
    try {
        t.column("kineticEnergy");
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(
            std::string(e.what()).find("no column 'kineticEnergy'; the columns are: time a b"),
            std::string::npos)
            << e.what();
    }
    test::writeText(dir.path / "bad.csv", "time,a\n0,x\n");
    EXPECT_THROW(readCsvTable(dir.path / "bad.csv"), InputError);
}

TEST(CsvTable, ReadsWhitespaceColumnFilesAsTheReferenceDataIsWritten) {
    test::TempDir dir;
    test::writeText(dir.path / "r.dat", "# t E\n\n0  0.125 1e-3\n0.01\t0.12 2e-3 # note\n");
    const CsvTable t = readColumnFile(dir.path / "r.dat");
    EXPECT_EQ(t.columns, (std::vector<std::string>{"1", "2", "3"}));
    ASSERT_EQ(t.rows.size(), 2u);
    EXPECT_EQ(t.rows[1][2], 2e-3);
    test::writeText(dir.path / "ragged.dat", "0 1\n1 2 3\n");
    EXPECT_THROW(readColumnFile(dir.path / "ragged.dat"), InputError);
}

TEST(Text, GnuplotAndXmlQuotingEscapeTheirQuotes) {
    EXPECT_EQ(gnuplotQuote("it's"), "'it''s'");
    EXPECT_EQ(xmlEscape("a<b & \"c\""), "a&lt;b &amp; &quot;c&quot;");
}
