#pragma once
// postProcessing/diagnostics.csv (and fieldDiagnostics.csv): a comment line stating the
// definitions, the header "time,<METHODS 6 columns>[,extra...]", one row per sample.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "diagnostics/Diagnostics.hpp"

namespace fieldkit {
namespace io {
class CsvWriter;
}

class DiagnosticsCsv {
public:
    // divergence: the operator behind maxDivergence (diagnostics/Diagnostics.hpp).
    DiagnosticsCsv(const std::filesystem::path& file, const Grid& grid, bool withOmega,
                   std::vector<std::string> extraColumns = {},
                   const char* divergence = centralDivergence);
    ~DiagnosticsCsv();
    void write(double time, const Diagnostics& d, const std::vector<double>& extra = {});
    void flush();

private:
    std::unique_ptr<io::CsvWriter> csv_;
};

} // namespace fieldkit
