#pragma once
// A postProcessing CSV read back whole (for plotting): the comment lines, the column names of
// the header and the rows. Also whitespace-separated reference data (../shared/reference).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fieldkit {

struct CsvTable {
    std::filesystem::path file;
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;

    // Column index of `name`; InputError naming the file, the column and the columns there are.
    std::size_t column(const std::string& name) const;
};

// `#` comment lines, then a header of names separated by ',', then rows of numbers ("nan"
// allowed); an incomplete last line (a run writing it) is ignored. InputError naming the file
// and line for anything else.
CsvTable readCsvTable(const std::filesystem::path& file);

// Whitespace-separated numbers, `#` comments and blank lines skipped, every row as wide as the
// first; columns are named by their number (1-based, as gnuplot counts).
CsvTable readColumnFile(const std::filesystem::path& file);

} // namespace fieldkit
