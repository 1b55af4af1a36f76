#pragma once
// The forceCoefficients function object (OpenFOAM's): the force and moment on the obstacles as
// coefficients, with q = ½ ρ U², drag, lift and side directions e_d, e_l, e_s = e_d × e_l:
//     Cd = F·e_d / (q A),  Cl = F·e_l / (q A),  Cs = F·e_s / (q A),
//     CmRoll = M·e_d / (q A L),  CmPitch = M·e_s / (q A L),  CmYaw = M·e_l / (q A L),
// M the moment about `centre` (the solver's per-link Σ r × F). Rows in
// postProcessing/NAME/coefficients.csv every `interval` steps; at each write and at the end the
// Strouhal number St = f L / U from the lift over the last strouhalWindow: f from the
// interpolated up-crossings of Cl − mean(Cl) (at least 6 crossings, i.e. 5 periods; sheddingOf), in
// postProcessing/NAME/strouhal.csv and the log. In-run only (it needs every step).
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "case/Dictionary.hpp"
#include "functions/FunctionObject.hpp"
#include "io/Csv.hpp"
#include "parallel/Communicator.hpp"

namespace fieldkit {

struct Shedding {
    double frequency = 0;
    int periods = 0;
    double meanCd = 0, liftAmplitude = 0; // over the window
};
// The shedding frequency of the lift Cl(t) over t ≥ t_last − window (all samples without a
// window): the mean-removed lift's up-crossings, each interpolated linearly between its two
// samples and counted once the lift has been a tenth of its amplitude below zero since the last
// (noise about zero counts once); nothing with fewer than 6 crossings, or a lift whose amplitude
// is below 1e-6 max(1, |mean Cd|) (round-off, not shedding).
std::optional<Shedding> sheddingOf(const std::vector<double>& time, const std::vector<double>& cd,
                                   const std::vector<double>& cl, std::optional<double> window);

class ForceCoefficients final : public FunctionObject {
public:
    // defaults: the solver's reference values (every key of the section wins); rho: the
    // fluid's density. An InputError naming controlDict's key where a value is missing and the
    // solver gives none, or liftDir is not normal to dragDir. Rank 0 appends to the files (a
    // restart has cut them) and reads the lift history back from coefficients.csv.
    ForceCoefficients(FunctionSpec spec, const ForceReference& defaults, double rho,
                      const std::filesystem::path& postProcessing, const Dictionary& controlDict,
                      const parallel::Communicator& comm);
    bool samplesInTime() const override { return true; }
    bool samplesFields() const override { return false; } // the load, not the fields
    void sample(const FunctionState& state) override;
    void write(const FunctionState& state, const std::string& timeName,
               io::FieldFileWriter* fields) override;
    void flush() override;
    std::string describe() const override;
    std::string closing() const override;

private:
    std::optional<Shedding> shedding() const;

    Vec3 drag_, lift_, side_, centre_;
    double velocity_ = 0, area_ = 0, length_ = 0, rho_ = 0, q_ = 0;
    std::string sources_; // of the defaults taken, for the log
    parallel::Communicator comm_;
    std::unique_ptr<io::CsvWriter> coefficients_, strouhal_; // rank 0's
    std::vector<double> time_, cd_, cl_;                     // rank 0's history
};

} // namespace fieldkit
