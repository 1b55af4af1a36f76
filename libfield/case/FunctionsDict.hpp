#pragma once
// controlDict's function objects (OpenFOAM's `functions`): one `[functions.NAME]` section per
// object, `type = ...` and the keys of its type. This file is the schema and the reading of the
// sections into plain specifications; libfield/functions/ makes and runs the objects.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "case/Dictionary.hpp"
#include "core/Grid.hpp"
#include "core/Vec3.hpp"

namespace fieldkit {

enum class FunctionType {
    probes,
    lines,
    vorticity,
    Q,
    magU,
    lambda2,
    fieldAverage,
    forceCoefficients
};

struct FunctionSpec {
    std::string name; // NAME of [functions.NAME]: the postProcessing/NAME folder
    FunctionType type = FunctionType::probes;
    std::string typeName;
    int interval = 1;                   // steps between evaluations
    std::optional<double> timeInterval; // simulated time between evaluations (wins over interval)
    std::vector<std::string> fields;    // probes, lines: the fields sampled
    std::vector<Vec3> points;           // probes
    Vec3 start = Vec3::Zero(), end = Vec3::Zero();  // lines
    int nPoints = 0;                                // lines
    std::optional<std::filesystem::path> reference; // lines: a file overlaid on the picture
    bool prime2Mean = false;                        // fieldAverage: also the variance
    std::optional<double> timeStart;                // fieldAverage: averaging begins (else start)
    // forceCoefficients (absent: the solver's defaults)
    std::optional<Vec3> liftDir, dragDir, centre;
    std::optional<double> referenceVelocity, referenceArea, referenceLength;
    std::optional<double> strouhalWindow;
};

// The type names, as `type =` takes them.
const std::vector<std::string>& functionTypeNames();
// The field a derived-field type writes into fields.h5 (omega, Q, magU, lambda2); empty for the
// sampling types.
std::string derivedFieldName(FunctionType type);

// Adds the keys of [functions.NAME] for each name to controlDict's schema.
void addFunctionKeys(DictionarySchema& schema, const std::vector<std::string>& names);
// Reads them (after the schema's own checks): a key another type owns, a missing key of the
// type, or a malformed point list is an InputError naming the file, the key and what was
// expected, as is a point outside the box.
std::vector<FunctionSpec> readFunctionSpecs(const Dictionary& controlDict,
                                            const std::vector<std::string>& names,
                                            const std::filesystem::path& caseDir, const Grid& grid);
// The NAMEs of the [functions.NAME] sections of a controlDict file.
std::vector<std::string> functionNames(const std::filesystem::path& controlDictFile);

} // namespace fieldkit
