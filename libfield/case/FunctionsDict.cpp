#include "case/FunctionsDict.hpp"

#include <algorithm>
#include <map>
#include <sstream>

namespace fieldkit {

namespace {

const std::map<std::string, FunctionType> types{
    {"probes", FunctionType::probes},
    {"lines", FunctionType::lines},
    {"vorticity", FunctionType::vorticity},
    {"Q", FunctionType::Q},
    {"magU", FunctionType::magU},
    {"lambda2", FunctionType::lambda2},
    {"fieldAverage", FunctionType::fieldAverage},
    {"forceCoefficients", FunctionType::forceCoefficients}};

// The keys each type reads besides `type`; every other key of the section is an error.
const std::vector<std::string> allKeys{
    "interval", "timeInterval",      "fields",        "points",          "start",         "end",
    "nPoints",  "reference",         "prime2Mean",    "timeStart",       "liftDir",       "dragDir",
    "centre",   "referenceVelocity", "referenceArea", "referenceLength", "strouhalWindow"};
const std::map<FunctionType, std::vector<std::string>> keysOfType{
    {FunctionType::probes, {"interval", "timeInterval", "fields", "points"}},
    {FunctionType::lines, {"fields", "start", "end", "nPoints", "reference"}},
    {FunctionType::vorticity, {}},
    {FunctionType::Q, {}},
    {FunctionType::magU, {}},
    {FunctionType::lambda2, {}},
    {FunctionType::fieldAverage, {"interval", "timeInterval", "fields", "prime2Mean", "timeStart"}},
    {FunctionType::forceCoefficients,
     {"interval", "timeInterval", "liftDir", "dragDir", "centre", "referenceVelocity",
      "referenceArea", "referenceLength", "strouhalWindow"}}};
const std::map<FunctionType, std::vector<std::string>> requiredOfType{
    {FunctionType::probes, {"points"}}, {FunctionType::lines, {"start", "end", "nPoints"}}};

std::string joined(const std::vector<std::string>& words, const std::string& empty) {
    if (words.empty()) return empty;
    std::string out;
    for (const auto& w : words) {
        if (!out.empty()) out += ", ";
        out += w;
    }
    return out;
}

std::vector<std::string> words(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

// "(x y z) (x y z) ..." (the parentheses optional): groups of three finite numbers.
std::optional<std::vector<Vec3>> pointList(std::string text) {
    std::replace(text.begin(), text.end(), '(', ' ');
    std::replace(text.begin(), text.end(), ')', ' ');
    std::vector<double> numbers;
    for (const auto& w : words(text)) {
        std::size_t used = 0;
        double v = 0;
        try {
            v = std::stod(w, &used);
        } catch (const std::exception&) {
            return std::nullopt;
        }
        if (used != w.size() || !std::isfinite(v)) return std::nullopt;
        numbers.push_back(v);
    }
    if (numbers.empty() || numbers.size() % 3 != 0) return std::nullopt;
    std::vector<Vec3> points;
    for (std::size_t n = 0; n < numbers.size(); n += 3)
        points.emplace_back(numbers[n], numbers[n + 1], numbers[n + 2]);
    return points;
}

bool inBox(const Grid& g, const Vec3& x) {
    const Vec3 lo = g.origin(), hi = g.origin() + g.length();
    return (x.array() >= lo.array()).all() && (x.array() <= hi.array()).all();
}

} // namespace

const std::vector<std::string>& functionTypeNames() {
    static const std::vector<std::string> names{
        "probes", "lines",   "vorticity",    "Q",
        "magU",   "lambda2", "fieldAverage", "forceCoefficients"};
    return names;
}

std::string derivedFieldName(FunctionType type) {
    switch (type) {
    case FunctionType::vorticity: return "omega";
    case FunctionType::Q: return "Q";
    case FunctionType::magU: return "magU";
    case FunctionType::lambda2: return "lambda2";
    default: return {};
    }
}

void addFunctionKeys(DictionarySchema& s, const std::vector<std::string>& names) {
    for (const auto& name : names) {
        const std::string f = "functions." + name + ".";
        s.choice(f + "type", functionTypeNames(), "",
                 "the function object: probes, lines (sampled fields in postProcessing/" + name +
                     "/), a derived field or fieldAverage (written into each time's fields.h5)");
        s.optional<int>(f + "interval", 1,
                        "probes, fieldAverage, forceCoefficients: steps between samples",
                        atLeast(1));
        s.optionalNoDefault<double>(
            f + "timeInterval",
            "probes, fieldAverage, forceCoefficients: simulated time between "
            "samples (instead of interval)",
            positive());
        s.optional<std::string>(f + "fields", "U",
                                "probes, lines, fieldAverage: the fields sampled (U p ...)");
        s.optionalNoDefault<std::string>(f + "points", "probes: the points, (x y z) (x y z) ...");
        s.optionalNoDefault<Vec3>(f + "start", "lines: the line's first point");
        s.optionalNoDefault<Vec3>(f + "end", "lines: the line's last point");
        s.optionalNoDefault<int>(f + "nPoints", "lines: points on the line, ends included",
                                 atLeast(2));
        s.optionalNoDefault<std::string>(
            f + "reference",
            "lines: a file of reference values (two columns: position along the line as a "
            "fraction of its length, value) drawn on the picture, relative to the case");
        s.optional<bool>(f + "prime2Mean", false,
                         "fieldAverage: also the running variance FIELDPrime2Mean (a vector's as "
                         "the symmetric tensor xx xy xz yy yz zz)");
        s.optionalNoDefault<double>(f + "timeStart",
                                    "fieldAverage: the time the averaging begins (default: the "
                                    "run's start)");
        s.optionalNoDefault<Vec3>(f + "dragDir",
                                  "forceCoefficients: the drag direction (default: the solver's: "
                                  "the inlet velocity, else g, else x)");
        s.optionalNoDefault<Vec3>(f + "liftDir",
                                  "forceCoefficients: the lift direction, normal to dragDir "
                                  "(default: y, or z when the drag is along y)");
        s.optionalNoDefault<Vec3>(f + "centre",
                                  "forceCoefficients: the point the moments are taken about "
                                  "(default: the first solid region's centre)");
        s.optionalNoDefault<double>(f + "referenceVelocity",
                                    "forceCoefficients: U of q = rho U^2 / 2 (default: the "
                                    "solver dictionary's referenceVelocity, else the inlet speed)",
                                    positive());
        s.optionalNoDefault<double>(
            f + "referenceArea",
            "forceCoefficients: A (default: the solver dictionary's referenceArea, else "
            "the solid regions' frontal area from their shapes)",
            positive());
        s.optionalNoDefault<double>(f + "referenceLength",
                                    "forceCoefficients: L of the moments and of St = f L / U "
                                    "(default: the first solid region's diameter)",
                                    positive());
        s.optionalNoDefault<double>(f + "strouhalWindow",
                                    "forceCoefficients: the trailing time over which St is taken "
                                    "from the lift's zero up-crossings (default: the whole run)",
                                    positive());
    }
}

std::vector<FunctionSpec> readFunctionSpecs(const Dictionary& d,
                                            const std::vector<std::string>& names,
                                            const std::filesystem::path& caseDir,
                                            const Grid& grid) {
    std::vector<FunctionSpec> specs;
    for (const auto& name : names) {
        const std::string f = "functions." + name + ".";
        FunctionSpec s;
        s.name = name;
        s.typeName = d.get<std::string>(f + "type");
        s.type = types.at(s.typeName);
        const auto& own = keysOfType.at(s.type);
        for (const auto& key : allKeys) {
            const bool mine = std::find(own.begin(), own.end(), key) != own.end();
            if (d.isSet(f + key) && !mine)
                throw d.error(f + key, "only the keys of type = " + s.typeName + " (" +
                                           joined(own, "none besides type") + ")");
        }
        if (auto it = requiredOfType.find(s.type); it != requiredOfType.end())
            for (const auto& key : it->second)
                if (!d.isSet(f + key))
                    throw d.error(f + "type", "the key '" + key + "' in [functions." + name +
                                                  "] as well (type = " + s.typeName + " needs " +
                                                  joined(it->second, "") + ")");
        s.interval = d.get<int>(f + "interval");
        s.prime2Mean = d.get<bool>(f + "prime2Mean");
        s.timeStart = d.find<double>(f + "timeStart");
        s.liftDir = d.find<Vec3>(f + "liftDir");
        s.dragDir = d.find<Vec3>(f + "dragDir");
        s.centre = d.find<Vec3>(f + "centre");
        s.referenceVelocity = d.find<double>(f + "referenceVelocity");
        s.referenceArea = d.find<double>(f + "referenceArea");
        s.referenceLength = d.find<double>(f + "referenceLength");
        s.strouhalWindow = d.find<double>(f + "strouhalWindow");
        for (const char* key : {"liftDir", "dragDir"}) {
            const auto v = d.find<Vec3>(f + key);
            if (v && !(v->norm() > 0)) throw d.error(f + key, "a direction (not zero)");
        }
        s.timeInterval = d.find<double>(f + "timeInterval");
        s.fields = words(d.get<std::string>(f + "fields"));
        if (s.fields.empty()) throw d.error(f + "fields", "one or more field names such as 'U p'");
        if (s.type == FunctionType::probes) {
            const auto points = pointList(*d.find<std::string>(f + "points"));
            if (!points)
                throw d.error(f + "points", "points as groups of three numbers, (x y z) (x y z)");
            s.points = *points;
            for (const auto& x : s.points)
                if (!inBox(grid, x))
                    throw d.error(f + "points", "points inside the box (system/meshDict)");
        }
        if (s.type == FunctionType::lines) {
            s.start = *d.find<Vec3>(f + "start");
            s.end = *d.find<Vec3>(f + "end");
            s.nPoints = *d.find<int>(f + "nPoints");
            if (!inBox(grid, s.start)) throw d.error(f + "start", "a point inside the box");
            if (!inBox(grid, s.end)) throw d.error(f + "end", "a point inside the box");
            if (s.start == s.end) throw d.error(f + "end", "a point other than start");
            if (auto ref = d.find<std::string>(f + "reference")) {
                std::filesystem::path file = *ref;
                if (file.is_relative()) file = caseDir / file;
                if (!std::filesystem::is_regular_file(file))
                    throw d.error(f + "reference",
                                  "an existing file (" + file.string() + " is not one)");
                s.reference = file;
            }
        }
        specs.push_back(std::move(s));
    }
    return specs;
}

std::vector<std::string> functionNames(const std::filesystem::path& controlDictFile) {
    std::vector<std::string> names;
    for (const auto& section : Dictionary::sectionNames(controlDictFile))
        if (section.rfind("functions.", 0) == 0) names.push_back(section.substr(10));
    return names;
}

} // namespace fieldkit
