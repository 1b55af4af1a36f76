#pragma once
// The case's function objects (controlDict's [functions.NAME] sections), made once and run by
// the solver loop (run/TimeLoop.cpp) or by postProcess on stored times: probes at their
// interval, lines and derived fields at every written time.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "case/Case.hpp"
#include "functions/FunctionObject.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "spectral/Spectral.hpp"

namespace fieldkit {

// What the objects read of a solver: its fields, the load on its obstacles (null: none) and
// its reference values for forceCoefficients (asked only when one is configured).
struct FunctionSource {
    FieldLookup fields;
    ObstacleLoadAbout load;
    std::function<ForceReference()> reference;
};

class FunctionObjects {
public:
    // specs: the case's (or those postProcess selected); source.fields: the state's fields,
    // checked against the names the objects sample (an unknown name, or a derived field the
    // state already has, is an InputError naming controlDict's key). startTime, startDir: the run's
    // start (timeInterval counts from it; a fieldAverage continues from its files). offline:
    // postProcess (probes merge their rows into the files; fieldAverage is refused). Collective
    // when comm is parallel.
    FunctionObjects(const Case& c, const std::vector<FunctionSpec>& specs,
                    const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm,
                    const FunctionSource& source, double startTime,
                    const std::filesystem::path& startDir, bool offline = false);
    ~FunctionObjects();
    FunctionObjects(const FunctionObjects&) = delete;
    FunctionObjects& operator=(const FunctionObjects&) = delete;

    bool empty() const { return objects_.empty(); }
    // The log's start-up lines, one per object.
    std::vector<std::string> describe() const;
    // Whether a sampling object is due after the step that reached (step, time).
    bool sampleDue(std::int64_t step, double time) const;
    // Whether one of those due reads the fields (not only the obstacles' load).
    bool fieldsDue(std::int64_t step, double time) const;
    // Samples the objects due (all of them when `all`, e.g. at the start time); collective.
    void sample(const FunctionState& state, bool all = false);
    // The written time dir (its hidden temporary while it is being written) named timeName:
    // derived fields into dir/fields.h5, sets into postProcessing; collective.
    void write(const std::filesystem::path& dir, const std::string& timeName,
               const FunctionState& state);
    void flush();
    // The objects' lines for the end of the log (St of forceCoefficients).
    std::vector<std::string> closing() const;

private:
    bool due(std::size_t n, std::int64_t step, double time) const;
    std::int64_t intervalIndex(std::size_t n, double time) const;

    const parallel::SlabDecomposition* slabs_;
    parallel::Communicator comm_;
    std::unique_ptr<Spectral> spectral_; // for derived fields on a fully periodic grid
    std::vector<std::unique_ptr<FunctionObject>> objects_;
    std::vector<std::int64_t> lastIndex_; // of timeInterval objects: the interval last sampled
};

} // namespace fieldkit
