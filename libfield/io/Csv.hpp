#pragma once
// Time-series CSV files of postProcessing/: `# comment` lines, one header line of column names,
// then one row per sample, numbers printed with %.17g so that a restarted run that truncates
// and re-appends gives a byte-identical file.
#include <filesystem>
#include <string>
#include <vector>

#include "io/Posix.hpp"

namespace fieldkit::io {

class CsvWriter {
public:
    // A new or empty file gets the comment lines (each prefixed "# ") and the header, written
    // atomically; parent directories are created. An existing file is appended to after
    // checking its header (the first line not starting with '#') equals the columns and its last
    // line is complete; otherwise InputError naming the file. Column names must not contain ','
    // or a newline (std::invalid_argument).
    CsvWriter(std::filesystem::path path, std::vector<std::string> columns,
              std::vector<std::string> commentLines = {});

    // Appends one row, one value per column (std::invalid_argument otherwise), with one write
    // so that the row reaches the file whole; RunError naming the path on failure.
    void writeRow(const std::vector<double>& values);
    // fdatasyncs what was written (call at write times, not per row).
    void flush();

    const std::filesystem::path& path() const { return path_; }
    const std::vector<std::string>& columns() const { return columns_; }

private:
    std::filesystem::path path_;
    std::vector<std::string> columns_;
    posix::UniqueFd fd_;
};

// Rewrites `csv` atomically keeping its comment and header lines and the rows whose first column
// (time) is <= T, with a relative tolerance of 1e-12 so a row at exactly the restart time is
// kept; an incomplete last line (a crash mid-row) is dropped. Kept lines stay byte-identical and
// an unchanged file is not rewritten. Run it before a CsvWriter opens the file (a writer holds
// the replaced file). InputError for an unreadable file or a row whose time is not a number.
void truncateCsvAfter(const std::filesystem::path& csv, double T);

// Adds rows (one value per column, the time first) to a time-series CSV written as CsvWriter
// writes it, replacing the rows of the same times (to 1e-12 relative) and keeping the others,
// in time order; a new file gets the comment lines and the header. Written atomically. For
// utilities that compute rows of stored times (postProcess). InputError for a file with other
// columns.
void mergeCsvRows(const std::filesystem::path& csv, const std::vector<std::string>& columns,
                  const std::vector<std::string>& commentLines,
                  const std::vector<std::vector<double>>& rows);

// truncateCsvAfter(f, T) for every postProcessing/**/*.csv of the case (hidden files skipped),
// except a sampled set's (in a folder below postProcessing/NAME/ named by a time, its first
// column not `time`: rows along a line, written at that time), whose folder is removed whole
// when its time is after T and kept as it is otherwise.
void truncatePostProcessing(const std::filesystem::path& caseDir, double T);

} // namespace fieldkit::io
