#include "functions/FunctionObjects.hpp"

#include <cmath>

#include "functions/DerivedFields.hpp"
#include "functions/FieldAverage.hpp"
#include "functions/ForceCoefficients.hpp"
#include "functions/SampledFields.hpp"

namespace fieldkit {

FunctionObjects::FunctionObjects(const Case& c, const std::vector<FunctionSpec>& specs,
                                 const parallel::SlabDecomposition& slabs,
                                 const parallel::Communicator& comm, const FunctionSource& source,
                                 double startTime, const std::filesystem::path& startDir,
                                 bool offline)
    : slabs_(&slabs), comm_(comm) {
    const Dictionary& d = c.controlDict();
    const FieldLookup& fields = source.fields;
    bool derived = false;
    for (const auto& s : specs) {
        const std::string key = "functions." + s.name + ".";
        const std::string derivedName = derivedFieldName(s.type);
        if (!derivedName.empty()) {
            derived = true;
            if (fields(derivedName))
                throw d.error(key + "type", "a field the solver does not write itself (it writes " +
                                                derivedName + "; remove [functions." + s.name +
                                                "])");
            if (!fields("U")) throw d.error(key + "type", "a solver with a velocity field U");
        } else if (s.type == FunctionType::forceCoefficients) {
            if (offline)
                throw InputError("postProcess -func " + s.name +
                                 ": forceCoefficients runs in the solver only (it needs the "
                                 "force of every step, not the stored times)");
            if (!source.load)
                throw d.error(key + "type", "a solver with obstacles ([region.NAME] solid = true "
                                            "in setFieldsDict) for forceCoefficients");
        } else {
            if (s.type == FunctionType::fieldAverage && offline)
                throw InputError("postProcess -func " + s.name +
                                 ": fieldAverage runs in the solver only (it needs every step, "
                                 "not the stored times)");
            for (const auto& f : s.fields)
                if (!fields(f)) {
                    std::string has;
                    for (const char* name : {"U", "p", "rho", "omega"})
                        if (fields(name)) has += std::string(has.empty() ? "" : " ") + name;
                    throw d.error(key + "fields", "fields the solver has: " + has + " ('" + f +
                                                      "' is not one of them)");
                }
        }
    }
    if (derived && c.grid().fullyPeriodic())
        spectral_ = std::make_unique<Spectral>(slabs, comm, FftPlanner::estimate);
    for (const auto& s : specs) {
        if (s.type == FunctionType::probes)
            objects_.push_back(std::make_unique<Probes>(s, c.grid(), c.postProcessing(), fields,
                                                        slabs, comm, offline));
        else if (s.type == FunctionType::forceCoefficients)
            objects_.push_back(std::make_unique<ForceCoefficients>(
                s, source.reference(), c.physics().rho, c.postProcessing(), d, comm));
        else if (s.type == FunctionType::fieldAverage)
            objects_.push_back(
                std::make_unique<FieldAverage>(s, fields, slabs, comm, startDir, startTime));
        else if (s.type == FunctionType::lines)
            objects_.push_back(
                std::make_unique<Lines>(s, c.grid(), c.postProcessing(), slabs, comm));
        else
            objects_.push_back(std::make_unique<DerivedField>(s, spectral_.get(), slabs, comm));
        lastIndex_.push_back(0);
        lastIndex_.back() = intervalIndex(objects_.size() - 1, startTime);
    }
}

FunctionObjects::~FunctionObjects() = default;

std::vector<std::string> FunctionObjects::describe() const {
    std::vector<std::string> lines;
    for (const auto& f : objects_) lines.push_back(f->describe());
    return lines;
}

// The index of the timeInterval period that `time` lies in (a sample is due when it changes).
std::int64_t FunctionObjects::intervalIndex(std::size_t n, double time) const {
    const auto& dt = objects_[n]->spec().timeInterval;
    if (!dt) return 0;
    // A time a hair below a multiple of the interval (accumulated steps) counts as reaching it.
    return std::int64_t(std::floor(time / *dt + 1e-9));
}

bool FunctionObjects::due(std::size_t n, std::int64_t step, double time) const {
    const FunctionObject& f = *objects_[n];
    if (!f.samplesInTime()) return false;
    if (f.spec().timeInterval) return intervalIndex(n, time) > lastIndex_[n];
    return step % f.spec().interval == 0;
}

bool FunctionObjects::sampleDue(std::int64_t step, double time) const {
    for (std::size_t n = 0; n < objects_.size(); ++n)
        if (due(n, step, time)) return true;
    return false;
}

bool FunctionObjects::fieldsDue(std::int64_t step, double time) const {
    for (std::size_t n = 0; n < objects_.size(); ++n)
        if (objects_[n]->samplesFields() && due(n, step, time)) return true;
    return false;
}

void FunctionObjects::sample(const FunctionState& state, bool all) {
    for (std::size_t n = 0; n < objects_.size(); ++n) {
        if (!objects_[n]->samplesInTime() || !(all || due(n, state.step, state.time))) continue;
        objects_[n]->sample(state);
        lastIndex_[n] = intervalIndex(n, state.time);
    }
}

void FunctionObjects::write(const std::filesystem::path& dir, const std::string& timeName,
                            const FunctionState& state) {
    std::unique_ptr<io::FieldFileWriter> fields;
    for (const auto& f : objects_)
        if (f->writesFields() && !fields)
            fields = std::make_unique<io::FieldFileWriter>(
                io::FieldFileWriter::append(dir / "fields.h5", slabs_->localGrid(), comm_));
    for (const auto& f : objects_) f->write(state, timeName, fields.get());
    if (fields) fields->close();
}

std::vector<std::string> FunctionObjects::closing() const {
    std::vector<std::string> lines;
    for (const auto& f : objects_) lines.push_back(f->closing());
    return lines;
}

void FunctionObjects::flush() {
    for (const auto& f : objects_) f->flush();
}

} // namespace fieldkit
