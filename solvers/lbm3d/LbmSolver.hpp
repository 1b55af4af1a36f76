#pragma once
// lbm3d as a Solver of the one time loop (run/Solver.hpp): the lattice, its step (libfield/lbm:
// METHODS §4) and what the loop asks of it. On one rank or on this rank's z slab of a -parallel
// run. The lattice's time step is fixed by the units (LbmSetup), so maxDeltaT has no limit and
// the clock runs on the setup's controlDict settings.
#include <memory>
#include <optional>

#include "LbmOutput.hpp"
#include "LbmSetup.hpp"
#include "case/Case.hpp"
#include "lbm/LatticeBoltzmann.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "run/Log.hpp"
#include "run/Solver.hpp"

namespace fieldkit::lbm3d {

class LbmSolver : public Solver {
public:
    // Reads the start time, starts the run's clock and logs the set-up; the first diagnostics
    // row is written unless the run is a restart. Collective with -parallel.
    LbmSolver(const Case& c, const Setup& setup, const parallel::SlabDecomposition& slabs,
              SolverRun& run, Log& log);

    std::optional<double> maxDeltaT() override { return std::nullopt; }
    void step(double dt) override;
    void sample() override;
    void flush() override { output_->flush(); }
    void write(const std::filesystem::path& dir, const io::FileMeta& meta) override;
    std::string summary(double dt) const override;
    int diagnosticsInterval() const override { return setup_.diagnosticsInterval; }
    std::string closing(std::int64_t steps, double seconds) const override;
    const Field<double>* field(std::string_view name) const override;
    std::optional<ObstacleLoad> obstacleLoad(const Vec3& centre) override;
    bool hasObstacles() const override { return obstacles_; }
    ForceReference forceReference() const override;
    void updateFields() override;

private:
    void warnOnceAboveMach(double limit);

    const Case& case_;
    const Setup& setup_;
    const parallel::SlabDecomposition& slabs_; // serially the whole grid
    SolverRun& run_;
    const parallel::Communicator& comm_;
    Field<std::uint8_t> solid_;
    bool obstacles_ = false;
    std::optional<ScalarField> solidDistance_; // interpolated bounce-back's wall distances
    std::unique_ptr<lbm::LatticeBoltzmann> lbm_;
    std::unique_ptr<Output> output_;
    Diagnostics d_; // the last row
    Log& log_;
    bool machWarned_ = false; // the lattice Mach number above 0.1 was said (once per run)
};

} // namespace fieldkit::lbm3d
