#pragma once
// vortex3d as a Solver of the one time loop (run/Solver.hpp): the vic or covector state, its
// step (libfield/vortex: METHODS §5) and what the loop asks of it. On one rank or on this rank's
// z slab of a -parallel run.
#include <memory>
#include <optional>

#include "VortexFiles.hpp"
#include "case/Case.hpp"
#include "diagnostics/Diagnostics.hpp"
#include "output/DiagnosticsCsv.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "run/Log.hpp"
#include "run/Solver.hpp"
#include "spectral/Spectral.hpp"
#include "vortex/VortexDiagnostics.hpp"
#include "vortex/VortexSettings.hpp"

namespace fieldkit::vortex3d {

class VortexSolver : public Solver {
public:
    // Reads the start time, starts the run's clock and logs the set-up; the first diagnostics
    // row is written unless the run is a restart. Collective with -parallel.
    VortexSolver(const Case& c, const vortex::Settings& settings,
                 const parallel::SlabDecomposition& slabs, SolverRun& run, Log& log);

    std::optional<double> maxDeltaT() override;
    void step(double dt) override;
    void sample() override;
    void flush() override;
    void write(const std::filesystem::path& dir, const io::FileMeta& meta) override;
    std::string summary(double dt) const override;
    int diagnosticsInterval() const override { return settings_.diagnosticsInterval; }
    const Field<double>* field(std::string_view name) const override;

private:
    Diagnostics diagnostics();
    // Adds the row of d_ (with −dE/dt and the centroid) to diagnostics.csv.
    void writeRow();

    const Case& case_;
    vortex::Settings settings_;
    const parallel::SlabDecomposition& slabs_; // serially the whole grid
    SolverRun& run_;
    const parallel::Communicator& comm_;
    double nu_, rho_;
    Spectral spectral_;
    SolverState s_;
    std::unique_ptr<DiagnosticsCsv> csv_; // rank 0's
    Diagnostics d_;                       // the last row
    double initialEnergy_ = 0;
    vortex::StepLimits limits_; // of the last step
};

} // namespace fieldkit::vortex3d
