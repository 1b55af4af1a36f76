#include "LbmOutput.hpp"

#include <cmath>

#include "LbmFiles.hpp"
#include "core/Loop.hpp"
#include "run/Health.hpp"

namespace fieldkit::lbm3d {

namespace {

std::vector<std::string> forceColumns(const Setup& s) {
    std::vector<std::string> c{"time", "Fx", "Fy", "Fz"};
    if (s.referenceVelocity) c.push_back("Cd");
    return c;
}

} // namespace

Output::Output(const Case& c, const Setup& s, bool obstacles,
               const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm)
    : case_(&c), setup_(&s), slabs_(&slabs), comm_(comm),
      rho_(makeScalarField(slabs.localGrid(), "rho")), U_(makeVectorField(slabs.localGrid(), "U")),
      p_(makeScalarField(slabs.localGrid(), "p")) {
    const FftPlanner planner = c.fftwMeasure() ? FftPlanner::measure : FftPlanner::estimate;
    if (c.grid().fullyPeriodic())
        spectral_ = std::make_unique<Spectral>(slabs, comm, planner, c.fftwWisdomFile());
    if (!comm.isRoot()) return;
    diagnostics_ =
        std::make_unique<DiagnosticsCsv>(c.postProcessing() / "diagnostics.csv", c.grid(), false,
                                         std::vector<std::string>{"dissipationFromEnergy"});
    if (obstacles)
        forces_ = std::make_unique<io::CsvWriter>(
            c.postProcessing() / "forces.csv", forceColumns(s),
            std::vector<std::string>{
                "force on the obstacles by momentum exchange, physical units; Cd = 2 F.e/(rho "
                "U^2 A) with e the drag direction (inlet velocity, else g, else x)"});
}

void Output::continueEnergyHistory() {
    energyRate_.restoreFromCsv(case_->postProcessing() / "diagnostics.csv", comm_);
}

Vec3 Output::summedForce(const lbm::LatticeBoltzmann& lbm) const {
    const Vec3 lattice = lbm.obstacleForce();
    double summed[3] = {lattice[0], lattice[1], lattice[2]};
    if (comm_.isParallel()) comm_.sum(std::span<double>(summed));
    return setup_->units.forceToPhysical(Vec3(summed[0], summed[1], summed[2]));
}

ObstacleLoad Output::obstacleLoad(const lbm::LatticeBoltzmann& lbm, const Vec3& centre) const {
    ObstacleLoad load;
    load.force = summedForce(lbm);
    const Vec3 lattice = lbm.obstacleMoment();
    double summed[3] = {lattice[0], lattice[1], lattice[2]};
    if (comm_.isParallel()) comm_.sum(std::span<double>(summed));
    // The links' wall points x = origin + dx (p + 1/2) from cell-index coordinates p:
    // Σ (x − c) × F = dx Σ p × F + (origin + dx/2 − c) × Σ F.
    const Grid& g = case_->grid();
    const double dx = setup_->units.dx();
    const Vec3 offset = g.origin() + Vec3::Constant(0.5 * dx) - centre;
    load.moment = dx * setup_->units.forceToPhysical(Vec3(summed[0], summed[1], summed[2])) +
                  offset.cross(load.force);
    return load;
}

void Output::updateFields(const lbm::LatticeBoltzmann& lbm) {
    physicalFields(lbm, setup_->units, rho_, U_, nullptr);
    // The units as fields.h5 records them (tau), so that postProcess derives the same p from a
    // written time bit for bit.
    const lbm::Units& u = setup_->units;
    const lbm::Units recorded = lbm::Units::fromTau(case_->physics().nu, u.dx(), u.tau(), u.rho0());
    const auto rho = rho_.view();
    auto p = p_.view();
    parallelFor(rho_.interior(), [&](int i, int j, int k) {
        p(i, j, k) = recorded.pressureFromDensity(rho(i, j, k));
    });
}

Diagnostics Output::sample(double time, std::int64_t step, const lbm::LatticeBoltzmann& lbm) {
    updateFields(lbm);
    DiagnosticsInput in;
    in.grid = &case_->grid();
    in.U = &U_;
    in.rho = &rho_;
    in.rho0 = case_->physics().rho;
    in.nu = case_->physics().nu;
    in.spectral = spectral_.get();
    const Diagnostics d = computeDiagnostics(in, *slabs_, comm_);
    const Vec3 force = summedForce(lbm);
    force_ = force;
    const std::string when =
        "step " + std::to_string(step) + " (time " + std::to_string(time) + ")";
    const std::string hint = "; the run is unstable (raise tau or lower the lattice velocity, i.e. "
                             "the Mach number); the last written time is kept";
    // A stable run stays far below the lattice speed of sound c_s = dx/(dt sqrt 3) (the input is
    // held to Mach 0.3): a non-positive mass, a negative density or an rms speed above c_s is a
    // blow-up in progress.
    const double cs2 = std::pow(setup_->units.dx() / setup_->units.dt(), 2) / 3;
    HealthRules rules;
    rules.nonFinite = "density or velocity";
    rules.positiveMass = true;
    rules.maxKineticEnergy = 0.5 * cs2;
    rules.energyLimit = "c_s^2/2 = " + std::to_string(0.5 * cs2);
    checkHealthy(d, rules, when, hint, force.allFinite());
    const auto rho = rho_.view(); // 0 on solid nodes, never negative on fluid ones
    const double lowest = comm_.min(
        -parallelMax(rho_.interior(), [&](int i, int j, int k) { return -rho(i, j, k); }));
    if (lowest < 0) throw RunError(when + ": negative density " + std::to_string(lowest) + hint);
    const double rate = energyRate_.add(time, d.kineticEnergy); // on every rank alike
    if (diagnostics_) diagnostics_->write(time, d, {rate});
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
    if (diagnostics_) diagnostics_->flush();
    if (forces_) forces_->flush();
}

} // namespace fieldkit::lbm3d
