#include "VortexSolver.hpp"

#include <algorithm>
#include <sstream>

#include "run/Health.hpp"
#include "vortex/VortexTransfer.hpp"

namespace fieldkit::vortex3d {

using namespace fieldkit::vortex;

namespace {

const std::vector<std::string> extraColumns{"dissipationFromEnergy", "centroid_x", "centroid_y",
                                            "centroid_z"};

// The largest step allowed by maxCo (velocity CFL) and by Δt ‖∇u‖∞ ≤ lagrangianCfl.
std::optional<double> stableDeltaT(const StepLimits& limits, std::optional<double> maxCo,
                                   double lagrangianCfl) {
    std::optional<double> dt;
    auto lower = [&](double v) { dt = dt ? std::min(*dt, v) : v; };
    if (maxCo && limits.maxSpeedOverDx > 0) lower(*maxCo / limits.maxSpeedOverDx);
    if (limits.maxGradient > 0) lower(lagrangianCfl / limits.maxGradient);
    return dt;
}

} // namespace

VortexSolver::VortexSolver(const Case& c, const Settings& settings,
                           const parallel::SlabDecomposition& slabs, SolverRun& run, Log& log)
    : case_(c), settings_(settings), slabs_(slabs), run_(run), comm_(run.communicator()),
      nu_(settings.diffusion == Diffusion::none ? 0.0 : c.physics().nu), rho_(c.physics().rho),
      spectral_(slabs, comm_, c.fftwMeasure() ? FftPlanner::measure : FftPlanner::estimate,
                c.fftwWisdomFile()) {
    const Start start = readStartTime(c, settings_, run.start(), spectral_, s_);
    run.startClock(start.time, start.step);
    const bool vic = settings_.method == Method::vic;
    log.info("Starting from time " + run.start().name + " with " + std::string(start.from) +
             "; method " + (vic ? "vic" : "covector") + ", " +
             (settings_.dealias ? "2/3-rule dealiasing" : "no dealiasing"));
    if (c.physics().nu > 0 && settings_.diffusion == Diffusion::none)
        log.warning("diffusion = none: the run is inviscid although nu > 0");
    const StepLimits initial = stepLimits(s_.U(), s_.gradU(), comm_);
    if (!c.control().maxCo) {
        const double dt = c.control().deltaT;
        if (dt * initial.maxSpeedOverDx > 1)
            throw c.controlDict().error("deltaT", "a step with Courant number <= 1; it gives " +
                                                      std::to_string(dt * initial.maxSpeedOverDx));
        if (dt * initial.maxGradient > settings_.lagrangianCfl)
            throw c.controlDict().error(
                "deltaT",
                "deltaT max|grad u| <= lagrangianCfl = " + std::to_string(settings_.lagrangianCfl) +
                    "; it gives " + std::to_string(dt * initial.maxGradient));
    }
    log.info("");

    if (comm_.isRoot())
        csv_ = std::make_unique<DiagnosticsCsv>(c.postProcessing() / "diagnostics.csv", c.grid(),
                                                true, extraColumns);
    if (!run.restarted()) {
        d_ = diagnostics();
        writeRow();
        initialEnergy_ = d_.kineticEnergy;
    } else {
        initialEnergy_ = diagnostics().kineticEnergy;
    }
}

std::optional<double> VortexSolver::maxDeltaT() {
    limits_ = stepLimits(s_.U(), s_.gradU(), comm_);
    return stableDeltaT(limits_, case_.control().maxCo, settings_.lagrangianCfl);
}

void VortexSolver::step(double dt) {
    const bool vic = settings_.method == Method::vic;
    if (comm_.isParallel() && dt * limits_.maxSpeedOverDx > 1)
        throw case_.controlDict().error(
            case_.control().maxCo ? "maxCo" : "deltaT",
            std::string("a step with Courant number <= 1 with -parallel (the ") +
                (vic ? "particle stencils read " : "back-trace reads ") +
                std::to_string(vic ? vicGhostPlanes() : slabGhostPlanes(settings_.interpolation)) +
                " ghost planes across a slab face); it gives " +
                std::to_string(dt * limits_.maxSpeedOverDx));
    const std::int64_t step = run_.clock().step() + 1;
    if (vic)
        stages().time("vicStep", [&] {
            vicStep(*s_.vic, spectral_, settings_, nu_, rho_, dt,
                    step % settings_.remeshInterval == 0);
        });
    else
        stages().time("covectorStep",
                      [&] { covectorStep(*s_.covector, spectral_, settings_, nu_, dt); });
}

// METHODS §6 of the solver's U and omega (collective).
Diagnostics VortexSolver::diagnostics() {
    DiagnosticsInput in;
    in.grid = &case_.grid();
    in.U = &s_.U();
    in.omega = &s_.omega();
    in.rho0 = case_.physics().rho;
    in.nu = case_.physics().nu;
    return computeDiagnostics(in, slabs_, comm_);
}

// One row: METHODS §6, −dE/dt and the centroid. The CSV is rank 0's.
void VortexSolver::writeRow() {
    const double time = run_.clock().time();
    const double rate = s_.energyRate.add(time, d_.kineticEnergy);
    const Vec3 centre = s_.centroid.update(s_.omega(), comm_);
    if (csv_) csv_->write(time, d_, {rate, centre[0], centre[1], centre[2]});
}

// Without forcing, kinetic energy cannot grow (dE/dt = -2 nu enstrophy, METHODS 6): remeshing,
// interpolation and dealiasing change it by discretisation error only, far below the factor 2
// that marks an unstable step.
void VortexSolver::sample() {
    d_ = diagnostics();
    writeRow();
    HealthRules rules;
    if (initialEnergy_ > 0) {
        rules.maxKineticEnergy = 2 * initialEnergy_;
        rules.energyLimit = "twice its initial " + std::to_string(initialEnergy_);
    }
    checkHealthy(d_, rules,
                 "step " + std::to_string(run_.clock().step()) + " (time " +
                     std::to_string(run_.clock().time()) + ")",
                 "; the time step is likely too large: reduce deltaT, maxCo or lagrangianCfl; "
                 "the last written time is kept");
}

void VortexSolver::flush() {
    if (csv_) csv_->flush();
}

void VortexSolver::write(const std::filesystem::path& dir, const io::FileMeta& meta) {
    writeTimeFiles(dir, meta, case_, settings_, s_, comm_);
}

std::string VortexSolver::summary(double dt) const {
    std::ostringstream o;
    o << "deltaT = " << dt << "  Courant = " << dt * limits_.maxSpeedOverDx
      << "  deltaT |grad u| = " << dt * limits_.maxGradient
      << "  kineticEnergy = " << d_.kineticEnergy << "  enstrophy = " << d_.enstrophy;
    return o.str();
}

const Field<double>* VortexSolver::field(std::string_view name) const {
    if (name == "U") return &s_.U();
    if (name == "omega") return &s_.omega();
    return nullptr;
}

} // namespace fieldkit::vortex3d
