#pragma once
// Function objects, OpenFOAM's: work beside the solve that controlDict's [functions.NAME]
// sections ask for (case/FunctionsDict.hpp), evaluated in-run by every solver's loop and offline
// on stored times by the postProcess utility, with the same code. An object reads the state's
// fields by their fields.h5 names (this rank's slab) and writes either rows in time
// (postProcessing/NAME/FIELD.csv), a sampled set per written time
// (postProcessing/NAME/<time>/FIELD.csv) or a derived field into the time's fields.h5.
#include <cstdint>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "case/FunctionsDict.hpp"
#include "core/Field.hpp"
#include "core/Vec3.hpp"
#include "io/FieldFile.hpp"

namespace fieldkit {

// A field of the state by its fields.h5 name, on this rank's slab; null when there is none.
using FieldLookup = std::function<const Field<double>*(std::string_view name)>;

// The force on the obstacles (summed over the ranks, physical units) and its moment about a
// point, from the solver's last step.
struct ObstacleLoad {
    Vec3 force = Vec3::Zero();
    Vec3 moment = Vec3::Zero();
};
// The load about `centre`, collective; nothing when the solver has no obstacles.
using ObstacleLoadAbout = std::function<std::optional<ObstacleLoad>(const Vec3& centre)>;

// What a solver offers forceCoefficients as defaults (each key of the section wins over it).
struct ForceReference {
    std::optional<double> velocity, area, length;
    std::optional<Vec3> centre;
    Vec3 dragDir = Vec3::UnitX();
    std::string areaSource; // where the default area comes from, for the log
    std::string velocitySource;
};

// The state a function object sees at one evaluation.
struct FunctionState {
    double time = 0;
    std::int64_t step = 0;
    FieldLookup fields;
    ObstacleLoadAbout load; // null: no obstacles
};

// "every 10 steps", "every 0.5 time units": when a sampling object samples.
inline std::string sampleSchedule(const FunctionSpec& s) {
    if (s.timeInterval) {
        std::ostringstream o;
        o << "every " << *s.timeInterval << " time units";
        return o.str();
    }
    return "every " + std::to_string(s.interval) + (s.interval == 1 ? " step" : " steps");
}

class FunctionObject {
public:
    explicit FunctionObject(FunctionSpec spec) : spec_(std::move(spec)) {}
    virtual ~FunctionObject() = default;
    const FunctionSpec& spec() const { return spec_; }

    // Whether it records rows in time (sample() at its interval); else it acts at writes.
    virtual bool samplesInTime() const { return false; }
    // Whether sample() reads the state's fields (so a solver that derives them at its own
    // samples only, lbm3d, must bring them up to date first); forceCoefficients does not.
    virtual bool samplesFields() const { return samplesInTime(); }
    // One row per time series (collective; rank 0 writes).
    virtual void sample(const FunctionState& state) { (void)state; }
    // At a written time named timeName: its derived fields into fields (the time's fields.h5,
    // open for adding) and its sets into postProcessing/NAME/<timeName>/ (collective).
    virtual void write(const FunctionState& state, const std::string& timeName,
                       io::FieldFileWriter* fields) {
        (void)state;
        (void)timeName;
        (void)fields;
    }
    // Whether write() adds datasets to the time's fields.h5 (derived fields, averages).
    virtual bool writesFields() const { return false; }
    // Makes the rows durable (at write times).
    virtual void flush() {}
    // Its line in the log's start-up.
    virtual std::string describe() const = 0;
    // A line for the end of the log (rank 0's; empty: none).
    virtual std::string closing() const { return {}; }

private:
    FunctionSpec spec_;
};

} // namespace fieldkit
