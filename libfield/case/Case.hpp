#pragma once
// A case directory in OpenFOAM's layout: system/controlDict, system/meshDict,
// constant/physicalProperties, time directories, postProcessing/ and VTK/.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "case/CommandLine.hpp"
#include "case/Dictionary.hpp"
#include "case/FunctionsDict.hpp"
#include "core/Grid.hpp"

namespace fieldkit {

struct ControlSettings {
    std::string application;
    bool startFromLatest = false;
    double startTime = 0;
    double endTime = 0;
    double deltaT = 0; // the step, or with maxCo the largest step allowed
    double writeInterval = 0;
    std::optional<double> maxCo;
    int timePrecision = 6;
    std::string fftwPlanner = "measure"; // measure | estimate
    // Wall-clock seconds between the log's progress lines when stdout is not a terminal.
    double progressInterval = 30;
};

struct PhysicalProperties {
    double nu = 0;
    double rho = 1;
    Vec3 g = Vec3::Zero();
};

// applications: the solvers controlDict.application may name (the registry's, applications/).
DictionarySchema controlDictSchema(const std::vector<std::string>& applications);
DictionarySchema meshDictSchema();
DictionarySchema physicalPropertiesSchema();

class Case {
public:
    // Reads controlDict, meshDict and physicalProperties with the command line's overrides;
    // controlDict.application is one of commandLine.applications.
    // application: the binary reading the case; a case set up for another solver is an error
    // (unless --controlDict.application says otherwise). Empty for utilities serving any solver.
    Case(const CommandLine& commandLine, const std::string& application = {});
    // The case reads its command line's overrides later (read()): it must outlive the case.
    Case(const CommandLine&& commandLine, const std::string& application = {}) = delete;

    const std::filesystem::path& dir() const { return dir_; }
    std::string name() const; // the case directory's name
    const ControlSettings& control() const { return control_; }
    const Grid& grid() const { return grid_; }
    const PhysicalProperties& physics() const { return physics_; }
    const Dictionary& controlDict() const { return controlDict_; }
    const Dictionary& meshDict() const { return meshDict_; }
    // controlDict's [functions.NAME] sections, in the file's order.
    const std::vector<FunctionSpec>& functions() const { return functions_; }

    // Reads another dictionary of the case with the command line's overrides.
    Dictionary read(const DictionarySchema& schema, bool allowMissing = false) const;

    std::filesystem::path postProcessing() const { return dir_ / "postProcessing"; }
    // constant/fftwWisdom (constant/ is created when missing): the FFTW plans of the case, kept so
    // that a restart plans the same transforms.
    std::filesystem::path fftwWisdomFile() const;
    bool fftwMeasure() const { return control_.fftwPlanner == "measure"; }

private:
    const CommandLine* commandLine_;
    std::filesystem::path dir_;
    Dictionary controlDict_;
    Dictionary meshDict_;
    ControlSettings control_;
    Grid grid_;
    PhysicalProperties physics_;
    std::vector<FunctionSpec> functions_;
};

} // namespace fieldkit
