#include "case/Dictionary.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace po = boost::program_options;

namespace fieldkit {

// ---------------------------------------------------------------- checks

Check<double> positive() {
    return [](const double& v) -> std::optional<std::string> {
        if (v > 0) return std::nullopt;
        return "a number > 0";
    };
}
Check<double> nonNegative() {
    return [](const double& v) -> std::optional<std::string> {
        if (v >= 0) return std::nullopt;
        return "a number >= 0";
    };
}
Check<double> greaterThan(double lo) {
    return [lo](const double& v) -> std::optional<std::string> {
        if (v > lo) return std::nullopt;
        return "a number > " + detail::defaultText(lo);
    };
}
Check<double> inRange(double lo, double hi) {
    return [lo, hi](const double& v) -> std::optional<std::string> {
        if (v >= lo && v <= hi) return std::nullopt;
        return "a number in [" + detail::defaultText(lo) + ", " + detail::defaultText(hi) + "]";
    };
}
Check<int> atLeast(int lo) {
    return [lo](const int& v) -> std::optional<std::string> {
        if (v >= lo) return std::nullopt;
        return "an integer >= " + std::to_string(lo);
    };
}
Check<Index3> allAtLeast(int lo) {
    return [lo](const Index3& v) -> std::optional<std::string> {
        if (v[0] >= lo && v[1] >= lo && v[2] >= lo) return std::nullopt;
        return "three integers >= " + std::to_string(lo);
    };
}
Check<Vec3> allPositive() {
    return [](const Vec3& v) -> std::optional<std::string> {
        if (v.minCoeff() > 0) return std::nullopt;
        return "three numbers > 0";
    };
}

// ---------------------------------------------------------------- value types

namespace detail {

std::string defaultText(double v) {
    std::ostringstream s;
    s.precision(12);
    s << v;
    return s.str();
}
std::string defaultText(int v) { return std::to_string(v); }
std::string defaultText(bool v) { return v ? "true" : "false"; }
std::string defaultText(const std::string& v) { return v; }
std::string defaultText(const Vec3& v) {
    return defaultText(v[0]) + " " + defaultText(v[1]) + " " + defaultText(v[2]);
}
std::string defaultText(const Index3& v) {
    return std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]);
}

namespace {
std::vector<std::string> splitWords(const std::vector<std::string>& tokens) {
    std::vector<std::string> words;
    for (const auto& t : tokens) {
        std::istringstream in(t);
        std::string w;
        while (in >> w) words.push_back(w);
    }
    return words;
}

template <class T>
bool parseNumber(const std::string& word, T& out) {
    const char* end = word.data() + word.size();
    auto [ptr, ec] = std::from_chars(word.data(), end, out);
    return ec == std::errc() && ptr == end;
}

template <class T, int N>
void validateList(boost::any& out, const std::vector<std::string>& tokens) {
    po::validators::check_first_occurrence(out);
    const auto words = splitWords(tokens);
    NumberList<T, N> list;
    if (words.size() != std::size_t(N))
        throw po::invalid_option_value(po::validators::get_single_string(tokens));
    for (int n = 0; n < N; ++n)
        if (!parseNumber(words[std::size_t(n)], list.values[std::size_t(n)]))
            throw po::invalid_option_value(words[std::size_t(n)]);
    out = list;
}
} // namespace

void validate(boost::any& out, const std::vector<std::string>& tokens, DoubleTriple*, int) {
    validateList<double, 3>(out, tokens);
}
void validate(boost::any& out, const std::vector<std::string>& tokens, IntTriple*, int) {
    validateList<int, 3>(out, tokens);
}
void validate(boost::any& out, const std::vector<std::string>& tokens, TrueOrFalse*, int) {
    po::validators::check_first_occurrence(out);
    const auto words = splitWords(tokens);
    if (words.size() != 1 || (words[0] != "true" && words[0] != "false"))
        throw po::invalid_option_value(po::validators::get_single_string(tokens));
    out = TrueOrFalse{words[0] == "true"};
}

} // namespace detail

// ---------------------------------------------------------------- schema

DictionarySchema::DictionarySchema(std::string name, std::filesystem::path relativePath,
                                   std::string purpose)
    : name_(std::move(name)), path_(std::move(relativePath)), purpose_(std::move(purpose)) {}

DictionarySchema& DictionarySchema::choice(const std::string& key, std::vector<std::string> words,
                                           const std::string& defaultWord,
                                           const std::string& meaning) {
    std::string allowed;
    for (const auto& w : words) allowed += (allowed.empty() ? "" : " | ") + w;
    Check<std::string> check = [words,
                                allowed](const std::string& v) -> std::optional<std::string> {
        if (std::find(words.begin(), words.end(), v) != words.end()) return std::nullopt;
        return "one of: " + allowed;
    };
    if (defaultWord.empty())
        required<std::string>(key, meaning, check);
    else
        optional<std::string>(key, defaultWord, meaning, check);
    keys_.back().expected = "one of: " + allowed;
    return *this;
}

bool DictionarySchema::hasKey(const std::string& key) const {
    return std::any_of(keys_.begin(), keys_.end(), [&](const Key& k) { return k.key == key; });
}

std::string DictionarySchema::usage() const {
    std::ostringstream out;
    out << "  " << path_.string();
    if (!purpose_.empty()) out << ": " << purpose_;
    out << "\n";
    std::string section;
    for (const auto& k : keys_) {
        const auto dot = k.key.rfind('.');
        const std::string sec = dot == std::string::npos ? "" : k.key.substr(0, dot);
        const std::string name = dot == std::string::npos ? k.key : k.key.substr(dot + 1);
        if (sec != section) {
            out << "    [" << sec << "]\n";
            section = sec;
        }
        out << "    " << (sec.empty() ? "" : "  ") << name << " = "
            << (k.required              ? "(required)"
                : k.defaultText.empty() ? "(optional)"
                                        : k.defaultText)
            << "\n        " << k.meaning << "; " << k.expected << "\n";
    }
    return out.str();
}

// ---------------------------------------------------------------- reading

namespace {

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return {};
    const auto e = s.find_last_not_of(" \t\r");
    return s.substr(b, e - b + 1);
}

std::size_t editDistance(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            const bool same = std::tolower(a[i - 1]) == std::tolower(b[j - 1]);
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (same ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}

std::string suggestion(const std::string& word, const std::vector<std::string>& candidates) {
    std::string best;
    std::size_t bestDistance = 3; // only close matches are worth suggesting
    for (const auto& c : candidates) {
        const auto d = editDistance(word, c);
        if (d < bestDistance) {
            bestDistance = d;
            best = c;
        }
    }
    return best.empty() ? "" : "; did you mean '" + best + "'?";
}

std::string join(const std::vector<std::string>& words) {
    std::string out;
    for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
    return out;
}

std::string sectionOf(const std::string& key) {
    const auto dot = key.rfind('.');
    return dot == std::string::npos ? "" : key.substr(0, dot);
}

// Where each key stands in the file, so messages can name the line. This only locates keys;
// Program_options does the parsing.
struct Located {
    int line = 0;
    std::string value;
};

struct FileScan {
    std::map<std::string, Located> keys;
    std::vector<std::pair<std::string, int>> sections;
};

FileScan scanLines(const std::string& file, const std::string& content) {
    for (std::size_t n = 0, line = 1; n < content.size(); ++n) {
        const unsigned char c = static_cast<unsigned char>(content[n]);
        if (c == '\n') ++line;
        if ((c < 0x20 && c != '\n' && c != '\t' && c != '\r') || c == 0x7f)
            throw InputError(
                file + ":" + std::to_string(line) + ": not a text dictionary (control byte " +
                printable(std::string(1, char(c))) + "); expected 'key = value' lines");
    }
    FileScan scan;
    std::istringstream in(content);
    std::string raw, section;
    for (int line = 1; std::getline(in, raw); ++line) {
        std::string text = raw;
        if (auto hash = text.find('#'); hash != std::string::npos) text.erase(hash);
        text = trim(text);
        if (text.empty()) continue;
        const std::string where = file + ":" + std::to_string(line) + ": ";
        if (text.front() == '[') {
            if (text.back() != ']' || text.size() < 3)
                throw InputError(where + "malformed section header '" + printable(text) +
                                 "'; expected '[name]'");
            section = trim(text.substr(1, text.size() - 2));
            scan.sections.emplace_back(section, line);
            continue;
        }
        const auto eq = text.find('=');
        if (eq == std::string::npos) {
            // OpenFOAM writes "endTime 10;" and uses braces; fieldkit's dictionaries are INI.
            std::istringstream words(text);
            std::string key, rest;
            words >> key;
            std::getline(words, rest);
            rest = trim(rest);
            if (!rest.empty() && rest.back() == ';') rest.pop_back();
            std::string hint =
                key.find_first_of("{}") == std::string::npos && !rest.empty()
                    ? "; write '" + printable(key) + " = " + printable(trim(rest)) + "'"
                    : "; write 'key = value' lines and [section] headers";
            throw InputError(where + "'" + printable(text) +
                             "' is not 'key = value' (OpenFOAM syntax?)" + hint);
        }
        const std::string key = trim(text.substr(0, eq));
        std::string value = trim(text.substr(eq + 1));
        const std::string full = section.empty() ? key : section + "." + key;
        if (auto it = scan.keys.find(full); it != scan.keys.end())
            throw InputError(where + "duplicate key '" + printable(full) + "' (first set on line " +
                             std::to_string(it->second.line) + "); expected each key once");
        if (!value.empty() && value.back() == ';')
            throw InputError(where + "key '" + printable(full) + "' = '" + printable(value) +
                             "': a value ends at the line's end; remove the ';'");
        scan.keys[full] = {line, value};
    }
    return scan;
}

} // namespace

std::vector<std::string> Dictionary::sectionNames(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return {};
    std::ostringstream content;
    content << in.rdbuf();
    std::vector<std::string> names;
    for (const auto& [name, line] : scanLines(file.string(), content.str()).sections)
        names.push_back(name);
    return names;
}

Dictionary Dictionary::read(const std::filesystem::path& caseDir, const DictionarySchema& schema,
                            const Overrides& overrides, bool allowMissing) {
    Dictionary dict;
    dict.file_ = caseDir / schema.relativePath();
    dict.name_ = schema.name();
    const std::string file = dict.file_.string();

    std::vector<std::string> known, knownSections;
    for (const auto& k : schema.keys()) {
        known.push_back(k.key);
        const std::string sec = sectionOf(k.key);
        if (!sec.empty() &&
            std::find(knownSections.begin(), knownSections.end(), sec) == knownSections.end())
            knownSections.push_back(sec);
    }

    std::string content;
    bool present = std::filesystem::is_regular_file(dict.file_);
    if (present) {
        std::ifstream in(dict.file_, std::ios::binary);
        if (!in) throw InputError(file + ": cannot be read");
        std::ostringstream buf;
        buf << in.rdbuf();
        content = buf.str();
    } else if (!allowMissing || std::filesystem::exists(dict.file_)) {
        throw InputError(
            file + ": " +
            (std::filesystem::exists(dict.file_) ? "is not a regular file" : "not found") +
            "; expected the dictionary " + schema.name() + " (see -help)");
    }
    const FileScan scan = scanLines(file, content);
    for (const auto& [section, line] : scan.sections)
        if (std::find(knownSections.begin(), knownSections.end(), section) == knownSections.end())
            throw InputError(file + ":" + std::to_string(line) + ": unknown section [" +
                             printable(section) + "]" + suggestion(section, knownSections) +
                             (knownSections.empty() ? "; this dictionary has no sections"
                                                    : "; known sections: " + join(knownSections)));

    po::options_description desc(schema.name());
    for (const auto& k : schema.keys())
        desc.add_options()(k.key.c_str(), static_cast<po::value_semantic*>(k.makeSemantic()),
                           k.meaning.c_str());

    po::variables_map vm;
    // Command-line values first: Program_options keeps the first stored value of a key.
    for (const auto& [key, value] : overrides) {
        const std::string where =
            "command line: --" + schema.name() + "." + key + "=" + printable(value) + ": ";
        if (!schema.hasKey(key))
            throw InputError(where + file + " has no key '" + printable(key) + "'" +
                             suggestion(key, known) + "; known keys: " + join(known));
        std::istringstream line(key + " = " + value + "\n");
        try {
            po::store(po::parse_config_file(line, desc, false), vm);
        } catch (const po::error&) {
            // (clang 14 cannot capture a structured binding in a lambda: compare by name.)
            const std::string& name = key;
            const auto& spec = *std::find_if(schema.keys().begin(), schema.keys().end(),
                                             [&](const auto& k) { return k.key == name; });
            throw InputError(where + "expected " + spec.expected);
        }
        dict.origin_[key] = "command line";
        dict.text_[key] = value;
    }
    try {
        std::istringstream in(content);
        po::store(po::parse_config_file(in, desc, false), vm);
    } catch (const po::unknown_option& e) {
        std::string key = e.get_option_name();
        key.erase(0, key.find_first_not_of('-'));
        const auto located = scan.keys.find(key);
        const std::string line =
            located == scan.keys.end() ? "" : ":" + std::to_string(located->second.line);
        const std::string sec = sectionOf(key);
        std::vector<std::string> inSection;
        for (const auto& k : known)
            if (sectionOf(k) == sec) inSection.push_back(k);
        throw InputError(file + line + ": unknown key '" + printable(key) + "'" +
                         suggestion(key, known) + "; known keys" +
                         (sec.empty() ? "" : " in [" + sec + "]") + ": " + join(inSection));
    } catch (const po::error_with_option_name& e) {
        std::string key = e.get_option_name();
        key.erase(0, key.find_first_not_of('-'));
        const auto located = scan.keys.find(key);
        const auto spec = std::find_if(schema.keys().begin(), schema.keys().end(),
                                       [&](const auto& k) { return k.key == key; });
        const std::string line =
            located == scan.keys.end() ? "" : ":" + std::to_string(located->second.line);
        const std::string value =
            located == scan.keys.end() ? "" : " = '" + printable(located->second.value) + "'";
        throw InputError(
            file + line + ": key '" + printable(key) + "'" + value + ": expected " +
            (spec == schema.keys().end() ? std::string("a valid value") : spec->expected));
    } catch (const po::error& e) {
        throw InputError(file + ": " + printable(e.what()));
    }

    for (const auto& k : schema.keys()) {
        if (!dict.origin_.count(k.key)) {
            if (auto located = scan.keys.find(k.key); located != scan.keys.end()) {
                dict.origin_[k.key] = file + ":" + std::to_string(located->second.line);
                dict.text_[k.key] = located->second.value;
            }
        }
        if (vm.count(k.key)) {
            dict.values_[k.key] = k.convert(vm[k.key].value());
            if (auto bad = k.check(dict.values_[k.key])) throw dict.error(k.key, *bad);
        } else if (k.required) {
            throw InputError(file + ": missing required key '" + k.key + "' (" + k.meaning +
                             "); expected " + k.expected);
        } else if (k.defaultValue.has_value()) {
            dict.defaults_[k.key] = k.defaultValue;
        }
    }
    return dict;
}

bool Dictionary::isSet(const std::string& key) const { return values_.count(key) > 0; }

InputError Dictionary::error(const std::string& key, const std::string& expected) const {
    const auto origin = origin_.find(key);
    const auto text = text_.find(key);
    std::string where = origin == origin_.end() ? file_.string() : origin->second;
    if (where == "command line") where = "command line: --" + name_ + "." + key;
    std::string value = text == text_.end() ? "" : " = '" + printable(text->second) + "'";
    if (text == text_.end() && defaults_.count(key)) value = " (default)";
    return InputError(where + ": key '" + key + "'" + value + ": expected " + expected);
}

} // namespace fieldkit
