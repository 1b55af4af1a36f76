#include "output/DiagnosticsCsv.hpp"

#include "io/Csv.hpp"

namespace fieldkit {

DiagnosticsCsv::DiagnosticsCsv(const std::filesystem::path& file, const Grid& grid, bool withOmega,
                               std::vector<std::string> extraColumns, const char* divergence) {
    std::vector<std::string> columns{"time"};
    for (auto& c : diagnosticsColumns(withOmega)) columns.push_back(c);
    for (auto& c : extraColumns) columns.push_back(c);
    csv_ = std::make_unique<io::CsvWriter>(
        file, columns, std::vector<std::string>{diagnosticsDefinitions(grid, divergence)});
}

DiagnosticsCsv::~DiagnosticsCsv() = default;

void DiagnosticsCsv::write(double time, const Diagnostics& d, const std::vector<double>& extra) {
    std::vector<double> row{time};
    for (double v : diagnosticsValues(d)) row.push_back(v);
    for (double v : extra) row.push_back(v);
    csv_->writeRow(row);
}

void DiagnosticsCsv::flush() { csv_->flush(); }

} // namespace fieldkit
