#pragma once
// The sampling function objects: `probes` (a time series per field at fixed points,
// postProcessing/NAME/FIELD.csv, appended across restarts and cut like diagnostics.csv) and
// `lines` (OpenFOAM's sets with lineUniform: nPoints evenly spaced from start to end, ends
// included, one postProcessing/NAME/<time>/FIELD.csv per written time). Both interpolate
// trilinearly (PointSampler).
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "functions/FunctionObject.hpp"
#include "functions/PointSampler.hpp"
#include "io/Csv.hpp"

namespace fieldkit {

// Column names of one field with nc components at point index n: p_0, or U_x_0 U_y_0 U_z_0.
std::vector<std::string> componentColumns(const std::string& field, int nc,
                                          const std::string& suffix);

class Probes final : public FunctionObject {
public:
    // fields: the state's fields at the start (for their component counts). In a run, rank 0
    // appends to postProcessing/NAME/FIELD.csv (a restart has cut them); offline (postProcess)
    // the rows of the times sampled replace those of the same times at flush(), the others kept.
    Probes(FunctionSpec spec, const Grid& grid, const std::filesystem::path& postProcessing,
           const FieldLookup& fields, const parallel::SlabDecomposition& slabs,
           const parallel::Communicator& comm, bool offline);
    bool samplesInTime() const override { return true; }
    void sample(const FunctionState& state) override;
    void flush() override;
    std::string describe() const override;

private:
    PointSampler sampler_;
    const parallel::SlabDecomposition* slabs_;
    parallel::Communicator comm_;
    struct Series {
        std::filesystem::path file;
        std::vector<std::string> columns, comments;
        std::unique_ptr<io::CsvWriter> writer; // in a run
        std::vector<std::vector<double>> rows; // offline, until flush()
    };
    bool offline_;
    std::map<std::string, Series> series_; // rank 0's, by field
};

// A reference curve of a lines object: (fraction of the line's length, value) per line of a
// text file, `#` lines skipped; InputError naming the file and line otherwise.
std::vector<std::pair<double, double>> readReferenceCurve(const std::filesystem::path& file);

class Lines final : public FunctionObject {
public:
    // Besides FIELD.csv, FIELD.png per written time (each component against the distance along
    // the line), the reference curve drawn on the first field's.
    Lines(FunctionSpec spec, const Grid& grid, const std::filesystem::path& postProcessing,
          const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm);
    void write(const FunctionState& state, const std::string& timeName,
               io::FieldFileWriter* fields) override;
    std::string describe() const override;

private:
    void plot(const std::string& field, int components, const std::vector<double>& values,
              const std::filesystem::path& png, const std::string& timeName) const;

    PointSampler sampler_;
    std::vector<std::pair<double, double>> reference_;
    std::filesystem::path folder_; // postProcessing/NAME
    const parallel::SlabDecomposition* slabs_;
    parallel::Communicator comm_;
};

} // namespace fieldkit
