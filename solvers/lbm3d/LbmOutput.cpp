#include "LbmOutput.hpp"

#include <cmath>

#include "LbmFiles.hpp"

namespace fieldkit::lbm3d {

namespace {

std::vector<std::string> forceColumns(const Setup& s) {
    std::vector<std::string> c{"time", "Fx", "Fy", "Fz"};
    if (s.referenceVelocity) c.push_back("Cd");
    return c;
}

} // namespace

Output::Output(const Case& c, const Setup& s, bool obstacles)
    : case_(&c), setup_(&s), diagnostics_(c.postProcessing() / "diagnostics.csv", c.grid(), false),
      rho_(makeScalarField(c.grid(), "rho")), U_(makeVectorField(c.grid(), "U")) {
    if (c.grid().fullyPeriodic())
        spectral_ = std::make_unique<Spectral>(
            c.grid(), c.fftwMeasure() ? FftPlanner::measure : FftPlanner::estimate,
            c.fftwWisdomFile());
    if (obstacles)
        forces_ = std::make_unique<io::CsvWriter>(
            c.postProcessing() / "forces.csv", forceColumns(s),
            std::vector<std::string>{
                "force on the obstacles by momentum exchange, physical units; Cd = 2 F.e/(rho "
                "U^2 A) with e the drag direction (inlet velocity, else g, else x)"});
}

Diagnostics Output::sample(double time, std::int64_t step, const lbm::LatticeBoltzmann& lbm) {
    physicalFields(lbm, setup_->units, rho_, U_, nullptr);
    DiagnosticsInput in;
    in.grid = &case_->grid();
    in.U = &U_;
    in.rho = &rho_;
    in.rho0 = case_->physics().rho;
    in.nu = case_->physics().nu;
    in.spectral = spectral_.get();
    const Diagnostics d = computeDiagnostics(in);
    const Vec3 force = setup_->units.forceToPhysical(lbm.obstacleForce());
    if (!std::isfinite(d.mass) || !std::isfinite(d.kineticEnergy) || !force.allFinite())
        throw RunError("step " + std::to_string(step) + " (time " + std::to_string(time) +
                       "): non-finite density or velocity; the run is unstable (raise tau or lower "
                       "the lattice velocity); the last written time is kept");
    diagnostics_.write(time, d);
    if (forces_) {
        std::vector<double> row{time, force[0], force[1], force[2]};
        if (setup_->referenceVelocity) {
            const double U = *setup_->referenceVelocity;
            row.push_back(2 * force.dot(setup_->dragDirection) /
                          (case_->physics().rho * U * U * *setup_->referenceArea));
        }
        forces_->writeRow(row);
    }
    return d;
}

void Output::flush() {
    diagnostics_.flush();
    if (forces_) forces_->flush();
}

} // namespace fieldkit::lbm3d
