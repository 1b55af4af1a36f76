#include "io/Csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

namespace fieldkit::io {

namespace fs = std::filesystem;

namespace {

std::string joinColumns(const std::vector<std::string>& columns) {
    std::string line;
    for (std::size_t c = 0; c < columns.size(); ++c) {
        if (c) line += ',';
        line += columns[c];
    }
    return line;
}

std::string readWholeFile(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string() + ": cannot read (" + std::strerror(errno) + ")");
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The first line not starting with '#', and whether the file ends with a complete line.
struct ExistingCsv {
    std::string header;
    bool headerFound = false;
    bool complete = false;
};

ExistingCsv inspect(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string() + ": cannot read (" + std::strerror(errno) + ")");
    ExistingCsv csv;
    for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line[0] == '#') continue;
        csv.header = line;
        csv.headerFound = true;
        break;
    }
    in.clear();
    in.seekg(-1, std::ios::end);
    csv.complete = in.get() == '\n';
    return csv;
}

// "# " before every line; a comment with newlines becomes several comment lines.
std::string commentBlock(const std::vector<std::string>& comments) {
    std::string text;
    for (const auto& comment : comments) {
        std::size_t start = 0;
        do {
            const std::size_t end = std::min(comment.find('\n', start), comment.size());
            text.append("# ").append(comment, start, end - start).append("\n");
            start = end + 1;
        } while (start < comment.size());
    }
    return text;
}

bool keepTime(double t, double T) {
    return t <= T || std::abs(t - T) <= 1e-12 * std::max(std::abs(t), std::abs(T));
}

// The time a folder's name is (a whole number in the %g style of time names), if it is one.
std::optional<double> timeOfName(const std::string& name) {
    double t = 0;
    const auto [end, err] = std::from_chars(name.data(), name.data() + name.size(), t);
    if (err != std::errc() || end != name.data() + name.size() || !std::isfinite(t))
        return std::nullopt;
    return t;
}

// Whether the CSV's header (its first line not a comment) begins with the column time.
bool startsWithTimeColumn(const fs::path& csv) {
    std::ifstream in(csv);
    for (std::string line; std::getline(in, line);)
        if (!line.empty() && line[0] != '#') return line.rfind("time", 0) == 0;
    return true;
}

} // namespace

CsvWriter::CsvWriter(fs::path path, std::vector<std::string> columns,
                     std::vector<std::string> commentLines)
    : path_(std::move(path)), columns_(std::move(columns)) {
    if (columns_.empty())
        throw std::invalid_argument("CsvWriter: no columns for " + path_.string());
    for (const auto& c : columns_)
        if (c.find_first_of(",\n\r") != std::string::npos)
            throw std::invalid_argument("CsvWriter: column name '" + c + "' of " + path_.string() +
                                        " contains ',' or a newline");
    const std::string header = joinColumns(columns_);

    struct stat st {};
    const bool fresh = ::stat(path_.c_str(), &st) != 0 || st.st_size == 0;
    if (fresh) {
        const std::string text = commentBlock(commentLines) + header + "\n";
        if (!path_.parent_path().empty()) {
            std::error_code ec;
            fs::create_directories(path_.parent_path(), ec);
            if (ec)
                throw RunError(path_.parent_path().string() +
                               ": cannot create directory: " + ec.message());
        }
        atomicWriteFile(path_, text);
    } else {
        const ExistingCsv existing = inspect(path_);
        if (!existing.headerFound)
            throw InputError(path_.string() + ": no header line, expected '" + header + "'");
        if (existing.header != header)
            throw InputError(path_.string() + ": header '" + printable(existing.header) +
                             "' does not match the columns '" + header + "'");
        if (!existing.complete)
            throw InputError(path_.string() +
                             ": last line is incomplete (an interrupted write); truncate the file "
                             "to the restart time first");
    }
    fd_ = posix::open(path_, O_WRONLY | O_APPEND);
}

void CsvWriter::writeRow(const std::vector<double>& values) {
    if (values.size() != columns_.size())
        throw std::invalid_argument("CsvWriter: " + std::to_string(values.size()) +
                                    " values for the " + std::to_string(columns_.size()) +
                                    " columns of " + path_.string());
    std::string line;
    char buf[32];
    for (std::size_t c = 0; c < values.size(); ++c) {
        if (c) line += ',';
        std::snprintf(buf, sizeof buf, "%.17g", values[c]);
        line += buf;
    }
    line += '\n';
    posix::writeAll(fd_.get(), path_, line);
}

void CsvWriter::flush() {
    if (::fdatasync(fd_.get()) != 0) posix::throwErrno(path_, errno, "cannot fdatasync");
}

void truncateCsvAfter(const fs::path& csv, double T) {
    const std::string text = readWholeFile(csv);
    std::string kept;
    kept.reserve(text.size());
    bool headerSeen = false;
    std::size_t lineNumber = 0;
    for (std::size_t start = 0; start < text.size();) {
        const std::size_t nl = text.find('\n', start);
        if (nl == std::string::npos) break; // incomplete last line: an interrupted write
        ++lineNumber;
        const std::string_view line(text.data() + start, nl - start);
        bool keep = true;
        if (line.empty() || line[0] == '#') {
        } else if (!headerSeen) {
            headerSeen = true;
        } else {
            const std::string_view first = line.substr(0, line.find(','));
            double t = 0;
            const auto [ptr, ec] = std::from_chars(first.data(), first.data() + first.size(), t);
            if (ec != std::errc() || ptr != first.data() + first.size())
                throw InputError(csv.string() + ":" + std::to_string(lineNumber) +
                                 ": first column '" + printable(std::string(first)) +
                                 "' is not a number (expected the time)");
            keep = keepTime(t, T);
        }
        if (keep) kept.append(text, start, nl + 1 - start);
        start = nl + 1;
    }
    if (kept.size() != text.size()) atomicWriteFile(csv, kept);
}

void mergeCsvRows(const fs::path& csv, const std::vector<std::string>& columns,
                  const std::vector<std::string>& commentLines,
                  const std::vector<std::vector<double>>& rows) {
    std::string header;
    for (const auto& c : columns) {
        if (!header.empty()) header += ',';
        header += c;
    }
    std::string head;
    std::vector<std::pair<double, std::string>> lines; // (time, row)
    if (fs::exists(csv)) {
        const std::string text = readWholeFile(csv);
        bool headerSeen = false;
        for (std::size_t start = 0; start < text.size();) {
            std::size_t nl = text.find('\n', start);
            if (nl == std::string::npos) break;
            const std::string line = text.substr(start, nl - start);
            start = nl + 1;
            if (line.empty() || line[0] == '#' || !headerSeen) {
                if (!line.empty() && line[0] != '#') {
                    headerSeen = true;
                    if (line != header)
                        throw InputError(csv.string() + ": its columns '" + printable(line) +
                                         "' are not '" + header +
                                         "' (remove the file, or give the function another name)");
                }
                head += line + "\n";
                continue;
            }
            double t = 0;
            const auto [ptr, ec] = std::from_chars(line.data(), line.data() + line.size(), t);
            if (ec != std::errc())
                throw InputError(csv.string() + ": a row whose first column is not the time");
            (void)ptr;
            lines.emplace_back(t, line);
        }
    }
    if (head.empty()) {
        for (const auto& c : commentLines) head += "# " + c + "\n";
        head += header + "\n";
    }
    for (const auto& row : rows) {
        if (row.size() != columns.size())
            throw std::invalid_argument("mergeCsvRows: a row of " + std::to_string(row.size()) +
                                        " values for " + std::to_string(columns.size()) +
                                        " columns");
        const double t = row.front();
        std::erase_if(lines, [&](const auto& l) {
            return std::abs(l.first - t) <= 1e-12 * std::max(std::abs(l.first), std::abs(t));
        });
        std::string text;
        char buf[32];
        for (double v : row) {
            std::snprintf(buf, sizeof buf, "%.17g", v);
            if (!text.empty()) text += ',';
            text += buf;
        }
        lines.emplace_back(t, text);
    }
    std::stable_sort(lines.begin(), lines.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    std::string out = head;
    for (const auto& l : lines) out += l.second + "\n";
    fs::create_directories(csv.parent_path());
    atomicWriteFile(csv, out);
}

void truncatePostProcessing(const fs::path& caseDir, double T) {
    const fs::path post = caseDir / "postProcessing";
    if (!fs::is_directory(post)) return;
    std::vector<fs::path> files;
    std::error_code ec;
    for (fs::recursive_directory_iterator it(post, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (!name.empty() && name[0] == '.') {
            if (it->is_directory()) it.disable_recursion_pending();
            continue;
        }
        if (it->path().extension() == ".csv" && it->is_regular_file()) files.push_back(it->path());
    }
    if (ec) throw InputError(post.string() + ": cannot list directory (" + ec.message() + ")");
    std::sort(files.begin(), files.end());
    std::vector<fs::path> stale;
    for (const auto& f : files) {
        // A sampled set (function objects' lines: postProcessing/NAME/<time>/FIELD.csv and its
        // picture, rows along the set, not in time) goes with its folder when the folder's time
        // does; the name is rounded to timePrecision, so the folder of the start time stays.
        const fs::path folder = f.parent_path();
        const auto folderTime = timeOfName(folder.filename().string());
        if (folderTime && folder.parent_path() != post && !startsWithTimeColumn(f)) {
            if (*folderTime > T + 1e-9 * std::max(1.0, std::abs(T)) &&
                std::find(stale.begin(), stale.end(), folder) == stale.end())
                stale.push_back(folder);
            continue;
        }
        truncateCsvAfter(f, T);
    }
    for (const auto& folder : stale) {
        fs::remove_all(folder, ec);
        if (ec) throw RunError(folder.string() + ": cannot remove (" + ec.message() + ")");
    }
}

} // namespace fieldkit::io
