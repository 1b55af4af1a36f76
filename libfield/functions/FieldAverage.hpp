#pragma once
// The fieldAverage function object (OpenFOAM's): running time averages of the named fields,
// written as FIELDMean (and with prime2Mean the variance FIELDPrime2Mean, a vector's as the
// symmetric tensor xx xy xz yy yz zz) into each written time's fields.h5. Each sample weighs
// the time since the previous one, as OpenFOAM's does: with T the averaging time before it and
// Δ the new span, α = T/(T + Δ), β = Δ/(T + Δ),
//     mean ← α mean + β x,      prime2Mean ← α (prime2Mean + mean_old²) + β x² − mean²,
// so the first sample after timeStart is the mean itself. The averaging time is the file
// attribute fieldAverage.NAME.averagingTime; a restart reads the means and it from its start
// time and continues bit for bit as the uninterrupted run.
#include <filesystem>
#include <optional>
#include <vector>

#include "functions/FunctionObject.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"

namespace fieldkit {

class FieldAverage final : public FunctionObject {
public:
    // fields: the state's (this rank's slab); startDir: the run's start time directory (its
    // fields.h5 holds the averages of a run being continued); startTime: the run's start.
    FieldAverage(FunctionSpec spec, const FieldLookup& fields,
                 const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm,
                 const std::filesystem::path& startDir, double startTime);
    bool samplesInTime() const override { return true; }
    void sample(const FunctionState& state) override;
    bool writesFields() const override { return true; }
    void write(const FunctionState& state, const std::string& timeName,
               io::FieldFileWriter* fields) override;
    std::string describe() const override;

    static std::string meanName(const std::string& field) { return field + "Mean"; }
    static std::string prime2MeanName(const std::string& field) { return field + "Prime2Mean"; }

private:
    struct Average {
        std::string field;
        Field<double> mean;
        std::optional<Field<double>> prime2Mean; // with the option
    };
    std::string timeAttribute() const { return "fieldAverage." + spec().name + ".averagingTime"; }

    std::vector<Average> averages_;
    double averagingTime_ = 0;
    double lastTime_ = 0;    // of the previous sample (or the start)
    bool continued_ = false; // the averages were read from the start time
};

} // namespace fieldkit
