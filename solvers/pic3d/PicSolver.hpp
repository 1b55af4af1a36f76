#pragma once
// pic3d as a Solver of the one time loop (run/Solver.hpp): its state, its step (METHODS §2's
// five stages, PicSteps.hpp) and what the loop asks of it. On one rank or on this rank's z slab
// of a -parallel run.
#include <memory>
#include <optional>

#include "PicSettings.hpp"
#include "PicState.hpp"
#include "case/Case.hpp"
#include "diagnostics/Diagnostics.hpp"
#include "diagnostics/EnergyRate.hpp"
#include "io/Csv.hpp"
#include "output/DiagnosticsCsv.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "pressure/FaceProjection.hpp"
#include "pressure/ObstacleForce.hpp"
#include "pressure/PoissonSolver.hpp"
#include "pressure/PressureDomain.hpp"
#include "run/Log.hpp"
#include "run/Solver.hpp"
#include "spectral/Spectral.hpp"

namespace fieldkit::pic3d {

class PicSolver : public Solver {
public:
    // Reads the start time, starts the run's clock and logs the set-up; the first diagnostics
    // row is written unless the run is a restart. Collective with -parallel.
    PicSolver(const Case& c, const Settings& settings, const parallel::SlabDecomposition& slabs,
              SolverRun& run, Log& log);

    std::optional<double> maxDeltaT() override;
    void step(double dt) override;
    void sample() override;
    void flush() override;
    void write(const std::filesystem::path& dir, const io::FileMeta& meta) override;
    std::string summary(double dt) const override;
    int diagnosticsInterval() const override { return settings_.diagnosticsInterval; }
    const Field<double>* field(std::string_view name) const override;
    std::optional<ObstacleLoad> obstacleLoad(const Vec3& centre) override;
    bool hasObstacles() const override { return bool(s_.solid); }
    ForceReference forceReference() const override;
    void updateFields() override;

private:
    void stepFirstOrder(double dt);
    void checkPressure(const pressure::PoissonReport& report);
    void keepFaceRuleLoad(double dt);
    void stepWithReflection(double dt);
    Diagnostics diagnostics() const;
    void writeRow(const Diagnostics& row);

    const Case& case_;
    Settings settings_;
    SolverRun& run_;
    const parallel::Communicator& comm_;
    const parallel::SlabDecomposition& slabs_; // serially the whole grid
    std::unique_ptr<Spectral> spectral_;       // on a periodic box; null with walls
    pressure::PressureDomain domain_;          // the cells and face rules of the staggered grid
    std::unique_ptr<pressure::PoissonSolver> poisson_;     // null with projection = none
    std::unique_ptr<pressure::FaceProjection> projection_; // likewise
    State s_;
    std::unique_ptr<DiagnosticsCsv> csv_; // rank 0's
    EnergyRate energyRate_;               // −dE/dt from the rows so far (METHODS §6)
    Diagnostics d_;                       // the last row
    double initialEnergy_ = 0;
    double courant_ = 0;                              // of the last step
    std::optional<pressure::PoissonReport> pressure_; // the last step's multigrid solve
    std::unique_ptr<io::CsvWriter> solverInfo_;       // rank 0's, with multigrid: a row a step
    // With obstacles: the momentum the step's last projection took off their faces, a rate,
    // its moment about the origin (pressure/ObstacleForce.hpp's obstacleFaceLoad).
    pressure::Load faceRuleLoad_;
};

} // namespace fieldkit::pic3d
