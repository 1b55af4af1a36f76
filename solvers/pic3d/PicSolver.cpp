#include "PicSolver.hpp"

#include <sstream>

#include "PicFiles.hpp"
#include "PicSteps.hpp"
#include "core/Error.hpp"
#include "initial/SetFieldsDict.hpp"
#include "particles/FaceTransfer.hpp"
#include "particles/Kernels.hpp"
#include "pressure/ObstacleForce.hpp"
#include "pressure/StaggeredFields.hpp"
#include "run/Health.hpp"

namespace fieldkit::pic3d {

namespace {

std::unique_ptr<Spectral> makeSpectral(const Case& c, const parallel::SlabDecomposition& slabs,
                                       const parallel::Communicator& comm) {
    const FftPlanner planner = c.fftwMeasure() ? FftPlanner::measure : FftPlanner::estimate;
    if (c.grid().fullyPeriodic())
        return std::make_unique<Spectral>(slabs, comm, planner, c.fftwWisdomFile());
    return nullptr;
}

} // namespace

PicSolver::PicSolver(const Case& c, const Settings& settings,
                     const parallel::SlabDecomposition& slabs, SolverRun& run, Log& log)
    : case_(c), settings_(settings), run_(run), comm_(run.communicator()), slabs_(slabs),
      spectral_(makeSpectral(c, slabs_, comm_)), domain_(slabs_, comm_),
      s_(slabs_.localGrid(), comm_.isParallel() ? transferGhostPlanes : 0) {
    const Grid& grid = c.grid();
    // Obstacles (setFields' solid regions) are cells of the pressure domain, and with viscosity
    // they need the explicit viscous step the walls use.
    readObstacles(run.start(), s_, slabs_, comm_, advectionGhostPlanes);
    if (s_.solid) {
        domain_ = pressure::PressureDomain(slabs_, comm_, *s_.solid);
        if (c.physics().nu > 0 && !settings_.viscousLimit) {
            settings_.viscousLimit = pressure::explicitViscousLimit(grid, c.physics().nu);
            if (!c.control().maxCo && c.control().deltaT > *settings_.viscousLimit)
                throw c.controlDict().error(
                    "deltaT", "a step within the explicit viscous limit dx^2 / (2 d nu) = " +
                                  std::to_string(*settings_.viscousLimit) +
                                  " (pic3d's viscosity with obstacles is explicit)");
        }
    }
    if (settings_.projection != Projection::none) {
        const pressure::PoissonMethod method =
            settings_.pressureSolver.value_or(pressure::automaticMethod(domain_));
        if (const auto why = pressure::cannotApply(method, domain_))
            throw c.read(pic3dDictSchema(), true)
                .error("pressureSolver", "a solver that applies to this case: " + *why);
        poisson_ = pressure::makePoissonSolver(method, domain_, settings_.pressureControls);
        projection_ = std::make_unique<pressure::FaceProjection>(domain_, *poisson_);
    }
    const Start start = readStartTime(c, settings_, run.start(), s_, domain_);
    updateFields();
    run.startClock(start.time, start.step);
    const std::int64_t particles = comm_.sum(std::int64_t(s_.particles.size()));
    log.info("Starting from time " + run.start().name + " with " + std::to_string(particles) +
             " particles" + (start.seeded ? " seeded from U" : "") + "; transfer " +
             std::string(toString(settings_.transfer)) + ", kernel " +
             std::string(toString(settings_.kernel)) + " on the staggered grid" +
             (settings_.splitting == Splitting::reflection
                  ? "; advection-reflection (METHODS 2a, two projections per step)"
                  : ""));
    if (poisson_) {
        const bool multigrid = poisson_->method() == pressure::PoissonMethod::multigrid;
        std::ostringstream o;
        o << "Pressure: " << pressure::toString(poisson_->method());
        if (multigrid)
            o << " (hypre PCG + PFMG to relative residual " << settings_.pressureControls.tolerance
              << ", at most " << settings_.pressureControls.maxIterations
              << " iterations; each step's in postProcessing/solverInfo.csv)";
        else
            o << " (direct, FFTW)";
        if (!grid.fullyPeriodic())
            o << (c.physics().nu > 0 ? "; walls no-slip" : "; walls free-slip (nu = 0)");
        log.info(o.str());
        if (s_.solid)
            log.info("Obstacles: " + std::to_string(grid.cellCount() - domain_.fluidCells()) +
                     " solid cells (no slip on their faces; particles carried into them are "
                     "moved back to the nearest fluid cell)");
        // OpenFOAM's solverInfo: the solve of every step, one row each.
        if (multigrid && comm_.isRoot())
            solverInfo_ = std::make_unique<io::CsvWriter>(
                c.postProcessing() / "solverInfo.csv",
                std::vector<std::string>{"time", "pressureIterations", "pressureResidual"},
                std::vector<std::string>{
                    "the multigrid pressure solve of each step (with splitting = reflection "
                    "the one of its two solves with more iterations): iterations and final "
                    "relative residual |b - L p| / |b|"});
    }
    if (c.physics().g.squaredNorm() > 0 && settings_.projection != Projection::none &&
        grid.fullyPeriodic() && !s_.solid)
        log.info("Note: on the periodic box the body force g only accelerates the mean flow "
                 "(METHODS 3)");
    if (settings_.viscousLimit)
        log.info(std::string("Viscosity: explicit with ") +
                 (grid.fullyPeriodic() ? "obstacles (no slip" : "walls (no slip; lids move") +
                 "), deltaT <= " + std::to_string(*settings_.viscousLimit) +
                 (c.control().maxCo ? ", with maxCo's" : ""));
    if (!c.control().maxCo) {
        const double co = courantNumber(s_, grid, c.control().deltaT, comm_);
        if (co > 1)
            throw c.controlDict().error("deltaT", "a step with Courant number <= 1; it gives " +
                                                      std::to_string(co) +
                                                      " on the fastest particle");
        log.info("Fixed deltaT: writes happen at the step nearest each write time");
    }
    log.info("");

    const auto csvPath = c.postProcessing() / "diagnostics.csv";
    if (comm_.isRoot())
        csv_ = std::make_unique<DiagnosticsCsv>(csvPath, grid, false,
                                                std::vector<std::string>{"dissipationFromEnergy"},
                                                staggeredDivergence);
    if (run.restarted()) energyRate_.restoreFromCsv(csvPath, comm_);
    d_ = diagnostics();
    initialEnergy_ = d_.kineticEnergy;
    if (!run.restarted()) writeRow(d_);
}

std::optional<double> PicSolver::maxDeltaT() {
    const std::optional<double> courant =
        courantDeltaT(s_, case_.grid(), case_.control().maxCo, comm_);
    if (settings_.viscousLimit && case_.control().maxCo)
        return courant ? std::min(*courant, *settings_.viscousLimit) : *settings_.viscousLimit;
    return courant;
}

void PicSolver::step(double dt) {
    pressure_.reset();
    courant_ = courantNumber(s_, case_.grid(), dt, comm_);
    // On slabs the ghost planes serve a Courant number up to 1 (advectionGhostPlanes).
    if (comm_.isParallel() && courant_ > 1)
        throw case_.controlDict().error(
            case_.control().maxCo ? "maxCo" : "deltaT",
            "a step with Courant number <= 1 with -parallel (the ghost planes of a slab "
            "serve particles moving up to one cell per step); it gives " +
                std::to_string(courant_));
    if (settings_.splitting == Splitting::reflection)
        stepWithReflection(dt);
    else
        stepFirstOrder(dt);
    if (solverInfo_ && pressure_)
        solverInfo_->writeRow({run_.clock().time() + dt, double(pressure_->iterations),
                               *pressure_->relativeResidual});
}

// METHODS §2, in the order of the notes.
// Keeps the step's pressure solve for the log (the largest iteration count of its solves) and
// stops the run at one that did not reach the tolerance.
void PicSolver::checkPressure(const pressure::PoissonReport& report) {
    if (!report.relativeResidual) return; // a direct solve, or no projection
    if (!pressure_ || report.iterations >= pressure_->iterations) pressure_ = report;
    if (report.converged) return;
    std::ostringstream o;
    o << "step " << run_.clock().step() + 1 << ": the multigrid pressure solve stopped at "
      << "relative residual " << *report.relativeResidual << " after " << report.iterations
      << " iterations, short of pressureTolerance = " << settings_.pressureControls.tolerance
      << "; raise pressureMaxIterations or pressureTolerance in system/pic3dDict, or reduce "
         "deltaT or maxCo";
    throw RunError(o.str());
}

void PicSolver::stepFirstOrder(double dt) {
    const PhysicalProperties& physics = case_.physics();
    StageTimes& t = stages();
    t.time("advect", [&] { advectParticles(s_, settings_, dt, s_.faceVelocity, slabs_, comm_); });
    t.time("particlesToGrid", [&] { transferToGrid(s_, settings_, slabs_, comm_); });
    t.time("forces", [&] { applyForces(s_, physics, spectral_.get(), &domain_, dt); });
    t.time("projection", [&] {
        keepFaceRuleLoad(dt);
        checkPressure(projectVelocity(s_, settings_, projection_.get(), physics.rho, dt));
    });
    t.time("gridToParticles", [&] { transferToParticles(s_, settings_, slabs_, comm_); });
}

// With obstacles, before the projection that sets their faces: what it takes off them.
void PicSolver::keepFaceRuleLoad(double dt) {
    if (s_.solid && projection_)
        faceRuleLoad_ = pressure::obstacleFaceLoad(domain_, s_.faceMass, s_.faceVelocity, dt);
}

// METHODS §2a: half a step to the projection, the particles reflected across it, and the second
// half advected with the extrapolated velocity and projected.
void PicSolver::stepWithReflection(double dt) {
    const PhysicalProperties& physics = case_.physics();
    const double half = dt / 2;
    StageTimes& t = stages();
    t.time("advect", [&] {
        keepStartOfStep(s_);
        advectParticles(s_, settings_, half, s_.faceVelocity, slabs_, comm_);
    });
    t.time("particlesToGrid", [&] { transferToGrid(s_, settings_, slabs_, comm_); });
    t.time("forces", [&] {
        applyForces(s_, physics, spectral_.get(), &domain_, half);
        keepUnprojectedVelocity(s_);
    });
    t.time("projection", [&] {
        checkPressure(projectVelocity(s_, settings_, projection_.get(), physics.rho, half));
    });
    t.time("reflection", [&] { reflectToParticles(s_, settings_, slabs_, comm_); });
    t.time("advect", [&] { advectSecondHalf(s_, settings_, half, slabs_, comm_); });
    t.time("particlesToGrid", [&] { transferToGrid(s_, settings_, slabs_, comm_); });
    t.time("forces", [&] { applyForces(s_, physics, spectral_.get(), &domain_, half); });
    t.time("projection", [&] {
        keepFaceRuleLoad(half);
        checkPressure(projectVelocity(s_, settings_, projection_.get(), physics.rho, half));
    });
    t.time("gridToParticles", [&] { transferToParticles(s_, settings_, slabs_, comm_); });
}

// METHODS §6 from the particles (the ranks' partial sums combined under -parallel).
Diagnostics PicSolver::diagnostics() const {
    DiagnosticsInput in;
    in.grid = &case_.grid();
    in.U = &s_.cellVelocity;
    in.maxDivergence = pressure::maxFaceDivergence(domain_, s_.faceVelocity);
    in.rho0 = case_.physics().rho;
    in.nu = case_.physics().nu;
    in.particles = &s_.particles;
    in.spectral = spectral_.get();
    const KernelType kernel = settings_.kernel;
    if (settings_.transfer == TransferScheme::apic) {
        const std::array<Grid, 3> faces{faceGrid(case_.grid(), 0), faceGrid(case_.grid(), 1),
                                        faceGrid(case_.grid(), 2)};
        in.inertia = [kernel, faces](const Vec3& x, int a) {
            return kernelInertia(kernel, faces[std::size_t(a)], x);
        };
    }
    return computeDiagnostics(in, slabs_, comm_);
}

void PicSolver::writeRow(const Diagnostics& row) {
    const double rate = energyRate_.add(run_.clock().time(), row.kineticEnergy);
    if (csv_) csv_->write(run_.clock().time(), row, {rate});
}

void PicSolver::sample() {
    updateFields();
    d_ = diagnostics();
    HealthRules rules;
    if (initialEnergy_ > 0) {
        rules.maxKineticEnergy = 100 * initialEnergy_;
        rules.energyLimit = "100 times its initial " + std::to_string(initialEnergy_);
    }
    checkHealthy(d_, rules,
                 "step " + std::to_string(run_.clock().step()) + " (Courant number " +
                     std::to_string(courant_) + ")",
                 "; the time step is likely too large: reduce deltaT or maxCo");
    writeRow(d_);
}

void PicSolver::flush() {
    if (csv_) csv_->flush();
    if (solverInfo_) solverInfo_->flush();
}

void PicSolver::updateFields() {
    pressure::cellsFromFaces(domain_, s_.faceVelocity, s_.cellVelocity);
}

void PicSolver::write(const std::filesystem::path& dir, const io::FileMeta& meta) {
    updateFields();
    writeTimeFiles(dir, meta, case_, s_, comm_);
}

std::string PicSolver::summary(double dt) const {
    std::ostringstream o;
    o << "deltaT = " << dt << "  Courant max = " << courant_
      << "  kineticEnergy = " << d_.kineticEnergy << "  maxDivergence = " << d_.maxDivergence;
    if (pressure_)
        o << "  pressure: " << pressure_->iterations << " iterations, residual "
          << *pressure_->relativeResidual;
    return o.str();
}

// The surface balance on the staircase (pressure/ObstacleForce.hpp) of the state the step
// ended with, and what its last projection took off the obstacles' faces.
std::optional<ObstacleLoad> PicSolver::obstacleLoad(const Vec3& centre) {
    if (!s_.solid) return std::nullopt;
    const pressure::Load l = pressure::obstacleLoad(
        domain_, s_.faceVelocity, s_.pressure, case_.physics().rho, case_.physics().nu, centre);
    const pressure::Load& r = faceRuleLoad_;
    ObstacleLoad load;
    load.force = l.force + r.force;
    load.moment = l.moment + r.moment - centre.cross(r.force);
    return load;
}

// forceCoefficients' defaults: the solid regions' frontal area, centre and size from their
// setFields shapes (the velocity is the section's referenceVelocity: pic3d has no inlet yet).
ForceReference PicSolver::forceReference() const {
    ForceReference r;
    const SetFieldsDict dict = readSetFieldsDict(case_);
    const ObstacleReference body = obstacleReference(dict.spec.regions, r.dragDir, case_.grid());
    r.centre = body.centre;
    r.length = body.length;
    if (body.area) {
        r.area = body.area;
        r.areaSource = "from " + body.description;
    }
    return r;
}

const Field<double>* PicSolver::field(std::string_view name) const {
    if (name == "U") return &s_.cellVelocity;
    if (name == "p") return &s_.pressure;
    return nullptr;
}

} // namespace fieldkit::pic3d
