#pragma once
// Case dictionaries: INI files read with Boost.Program_options. This layer adds what a user
// needs from the messages (file, line, key, value and what was expected, in one line), vector
// values written as space-separated numbers, required and optional keys with defaults, checks
// of ranges and allowed words, and command-line overrides that win over the file.
#include <any>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <boost/any.hpp>

#include "core/Box.hpp"
#include "core/Error.hpp"
#include "core/Vec3.hpp"

namespace fieldkit {

// A check on a parsed value: returns what was expected when the value fails, nothing otherwise.
template <class T>
using Check = std::function<std::optional<std::string>(const T&)>;

Check<double> positive();
Check<double> nonNegative();
Check<double> inRange(double lo, double hi); // closed interval
Check<double> greaterThan(double lo);
Check<int> atLeast(int lo);
Check<Index3> allAtLeast(int lo);
Check<Vec3> allPositive();

// Command-line overrides of one dictionary: (key, value) pairs as the user typed them.
using Overrides = std::vector<std::pair<std::string, std::string>>;

class DictionarySchema {
public:
    // name: the dictionary's name on the command line (controlDict); path: relative to the case.
    DictionarySchema(std::string name, std::filesystem::path relativePath,
                     std::string purpose = {});

    template <class T>
    DictionarySchema& required(const std::string& key, const std::string& meaning,
                               Check<T> check = {});
    template <class T>
    DictionarySchema& optional(const std::string& key, T defaultValue, const std::string& meaning,
                               Check<T> check = {});
    // An optional key without a default: its absence means something (e.g. maxCo).
    template <class T>
    DictionarySchema& optionalNoDefault(const std::string& key, const std::string& meaning,
                                        Check<T> check = {});
    // A key whose value is one of a set of words; an empty default makes it required.
    DictionarySchema& choice(const std::string& key, std::vector<std::string> words,
                             const std::string& defaultWord, const std::string& meaning);

    const std::string& name() const { return name_; }
    const std::filesystem::path& relativePath() const { return path_; }
    const std::string& purpose() const { return purpose_; }
    bool hasKey(const std::string& key) const;
    // Every key, its default and meaning, as -help prints them.
    std::string usage() const;

    struct Key {
        std::string key;
        std::string meaning;
        std::string expected;    // "a number", "one of: pic | flip", ...
        std::string defaultText; // empty: no default
        bool required = false;
        std::any defaultValue;                              // empty: no default
        std::function<void*()> makeSemantic;                // a new po::value_semantic*
        std::function<std::any(const boost::any&)> convert; // parsed value -> user type
        std::function<std::optional<std::string>(const std::any&)> check; // on the stored value
    };
    const std::vector<Key>& keys() const { return keys_; }

private:
    template <class T>
    DictionarySchema& add(const std::string& key, const std::string& meaning, bool required,
                          std::optional<T> defaultValue, Check<T> check);

    std::string name_;
    std::filesystem::path path_;
    std::string purpose_;
    std::vector<Key> keys_;
};

class Dictionary {
public:
    // Reads caseDir/schema.relativePath(); overrides (from the command line) win over the file.
    // A missing file is an error unless every key is optional and allowMissing is set.
    static Dictionary read(const std::filesystem::path& caseDir, const DictionarySchema& schema,
                           const Overrides& overrides = {}, bool allowMissing = false);

    template <class T>
    T get(const std::string& key) const;
    template <class T>
    std::optional<T> find(const std::string& key) const; // optional keys without default
    bool isSet(const std::string& key) const;            // given in the file or command line
    // The [section] names a dictionary file uses, for dictionaries with user-named sections
    // ([region.NAME] in setFieldsDict): the schema is built for the names found.
    static std::vector<std::string> sectionNames(const std::filesystem::path& file);

    const std::filesystem::path& file() const { return file_; }
    // An InputError about a key in this dictionary, with its file, line and value.
    InputError error(const std::string& key, const std::string& expected) const;

private:
    std::filesystem::path file_;
    std::string name_;
    std::map<std::string, std::any> values_; // set by the user (file or command line)
    std::map<std::string, std::any> defaults_;
    std::map<std::string, std::string> origin_; // "file:line" or "command line"
    std::map<std::string, std::string> text_;   // the value as written
};

} // namespace fieldkit

#include "case/Dictionary.tpp"
