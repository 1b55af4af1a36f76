// Template part of Dictionary.hpp: how each value type is stored, parsed and described.
#pragma once
#include <boost/program_options.hpp>

namespace fieldkit {
namespace detail {

// Program_options validates into these; Vec3 and Index3 are stored as three-number values.
template <class T, int N>
struct NumberList {
    std::array<T, N> values{};
};
using DoubleTriple = NumberList<double, 3>;
using IntTriple = NumberList<int, 3>;
// A boolean is the word true or false, as -help says (Program_options' own bool also takes
// yes, on, 1, ...: a `solid = yes` would pass where the help promised an error).
struct TrueOrFalse {
    bool value = false;
};

void validate(boost::any& out, const std::vector<std::string>& tokens, DoubleTriple*, int);
void validate(boost::any& out, const std::vector<std::string>& tokens, IntTriple*, int);
void validate(boost::any& out, const std::vector<std::string>& tokens, TrueOrFalse*, int);

template <class T>
struct Stored {
    using type = T;
    static T fromUser(const T& v) { return v; }
};
template <>
struct Stored<Vec3> {
    using type = DoubleTriple;
    static Vec3 fromUser(const DoubleTriple& v) { return {v.values[0], v.values[1], v.values[2]}; }
};
template <>
struct Stored<bool> {
    using type = TrueOrFalse;
    static bool fromUser(const TrueOrFalse& v) { return v.value; }
};
template <>
struct Stored<Index3> {
    using type = IntTriple;
    static Index3 fromUser(const IntTriple& v) { return v.values; }
};

template <class T>
std::string expectedText() {
    if constexpr (std::is_same_v<T, double>)
        return "a number";
    else if constexpr (std::is_same_v<T, int>)
        return "an integer";
    else if constexpr (std::is_same_v<T, bool>)
        return "true or false";
    else if constexpr (std::is_same_v<T, std::string>)
        return "a word";
    else if constexpr (std::is_same_v<T, Vec3>)
        return "three numbers such as '1 0 0'";
    else if constexpr (std::is_same_v<T, Index3>)
        return "three integers such as '64 64 64'";
    else
        static_assert(sizeof(T) == 0, "unsupported dictionary value type");
}

std::string defaultText(double v);
std::string defaultText(int v);
std::string defaultText(bool v);
std::string defaultText(const std::string& v);
std::string defaultText(const Vec3& v);
std::string defaultText(const Index3& v);

// Non-finite numbers are never valid input.
inline std::optional<std::string> finiteCheck(const double& v) {
    if (!std::isfinite(v)) return std::string("a finite number");
    return std::nullopt;
}
inline std::optional<std::string> finiteCheck(const Vec3& v) {
    if (!v.allFinite()) return std::string("three finite numbers");
    return std::nullopt;
}
template <class T>
std::optional<std::string> finiteCheck(const T&) {
    return std::nullopt;
}

} // namespace detail

template <class T>
DictionarySchema& DictionarySchema::add(const std::string& key, const std::string& meaning,
                                        bool isRequired, std::optional<T> defaultValue,
                                        Check<T> check) {
    using S = typename detail::Stored<T>::type;
    Key k;
    k.key = key;
    k.meaning = meaning;
    k.expected = detail::expectedText<T>();
    k.required = isRequired;
    if (defaultValue) {
        k.defaultValue = *defaultValue;
        k.defaultText = detail::defaultText(*defaultValue);
    }
    k.makeSemantic = [] { return static_cast<void*>(boost::program_options::value<S>()); };
    k.convert = [](const boost::any& parsed) -> std::any {
        return detail::Stored<T>::fromUser(boost::any_cast<const S&>(parsed));
    };
    k.check = [check](const std::any& stored) -> std::optional<std::string> {
        const T& v = std::any_cast<const T&>(stored);
        if (auto bad = detail::finiteCheck(v)) return bad;
        if (check) return check(v);
        return std::nullopt;
    };
    keys_.push_back(std::move(k));
    return *this;
}

template <class T>
DictionarySchema& DictionarySchema::required(const std::string& key, const std::string& meaning,
                                             Check<T> check) {
    return add<T>(key, meaning, true, std::nullopt, std::move(check));
}

template <class T>
DictionarySchema& DictionarySchema::optional(const std::string& key, T defaultValue,
                                             const std::string& meaning, Check<T> check) {
    return add<T>(key, meaning, false, std::move(defaultValue), std::move(check));
}

template <class T>
DictionarySchema& DictionarySchema::optionalNoDefault(const std::string& key,
                                                      const std::string& meaning, Check<T> check) {
    return add<T>(key, meaning, false, std::nullopt, std::move(check));
}

template <class T>
std::optional<T> Dictionary::find(const std::string& key) const {
    if (auto it = values_.find(key); it != values_.end()) return std::any_cast<T>(it->second);
    if (auto it = defaults_.find(key); it != defaults_.end()) return std::any_cast<T>(it->second);
    return std::nullopt;
}

template <class T>
T Dictionary::get(const std::string& key) const {
    if (auto v = find<T>(key)) return *v;
    throw std::logic_error("Dictionary::get: key '" + key + "' of " + file_.string() +
                           " has no value and no default");
}

} // namespace fieldkit
