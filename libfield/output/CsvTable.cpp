#include "output/CsvTable.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"

namespace fieldkit {

namespace fs = std::filesystem;

namespace {

std::ifstream openForReading(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file.string() + ": cannot open for reading");
    return in;
}

// A number as the CSV writer prints it (%.17g, "nan"), or nothing.
std::optional<double> number(const std::string& text) {
    if (text.empty()) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size()) return std::nullopt;
    return v;
}

std::vector<std::string> split(const std::string& line, char separator) {
    std::vector<std::string> out;
    std::string item;
    std::istringstream in(line);
    while (std::getline(in, item, separator)) out.push_back(item);
    if (!line.empty() && line.back() == separator) out.emplace_back();
    return out;
}

std::vector<double> numbers(const std::vector<std::string>& items, const fs::path& file,
                            int lineNumber) {
    std::vector<double> row;
    for (const auto& item : items) {
        const auto v = number(item);
        if (!v)
            throw InputError(file.string() + ":" + std::to_string(lineNumber) + ": '" +
                             printable(item) + "' is not a number");
        row.push_back(*v);
    }
    return row;
}

} // namespace

std::size_t CsvTable::column(const std::string& name) const {
    for (std::size_t c = 0; c < columns.size(); ++c)
        if (columns[c] == name) return c;
    std::string names;
    for (const auto& c : columns) names += (names.empty() ? "" : " ") + c;
    throw InputError(file.string() + ": no column '" + printable(name) +
                     "'; the columns are: " + names);
}

CsvTable readCsvTable(const fs::path& file) {
    std::ifstream in = openForReading(file);
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    CsvTable table;
    table.file = file;
    std::istringstream lines(text);
    std::string line;
    int lineNumber = 0;
    bool complete = true;
    while (std::getline(lines, line)) {
        ++lineNumber;
        complete = !lines.eof() || (!text.empty() && text.back() == '\n');
        if (!line.empty() && line[0] == '#') continue;
        if (table.columns.empty()) {
            table.columns = split(line, ',');
            continue;
        }
        if (!complete) break; // a row being written
        const auto row = numbers(split(line, ','), file, lineNumber);
        if (row.size() != table.columns.size())
            throw InputError(file.string() + ":" + std::to_string(lineNumber) + ": " +
                             std::to_string(row.size()) + " values, expected " +
                             std::to_string(table.columns.size()));
        table.rows.push_back(row);
    }
    if (table.columns.empty())
        throw InputError(file.string() + ": no header line; expected a diagnostics CSV");
    return table;
}

CsvTable readColumnFile(const fs::path& file) {
    std::ifstream in = openForReading(file);
    CsvTable table;
    table.file = file;
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream items(line);
        std::vector<std::string> words;
        for (std::string w; items >> w;) words.push_back(w);
        if (words.empty()) continue;
        auto row = numbers(words, file, lineNumber);
        if (!table.rows.empty() && row.size() != table.rows.front().size())
            throw InputError(file.string() + ":" + std::to_string(lineNumber) + ": " +
                             std::to_string(row.size()) + " columns, expected " +
                             std::to_string(table.rows.front().size()));
        table.rows.push_back(std::move(row));
    }
    if (table.rows.empty()) throw InputError(file.string() + ": no data rows");
    for (std::size_t c = 1; c <= table.rows.front().size(); ++c)
        table.columns.push_back(std::to_string(c));
    return table;
}

} // namespace fieldkit
