#include "LbmSolver.hpp"

#include <cmath>
#include <sstream>

#include "LbmFiles.hpp"
#include "core/Loop.hpp"
#include "initial/SetFieldsDict.hpp"
#include "io/SolidFields.hpp"

namespace fieldkit::lbm3d {

namespace {

std::string describe(const Setup& s, double mach) {
    std::ostringstream o;
    o << lbm::latticeInfo(s.lattice.lattice).name << ", collision "
      << lbm::toString(s.lattice.collision) << ", "
      << (s.lattice.precision == lbm::Precision::float32 ? "float" : "double") << " populations, "
      << (s.lattice.streaming == lbm::Streaming::inPlace ? "in-place (AA) streaming"
                                                         : "two lattices")
      << "; tau = " << s.units.tau() << ", lattice viscosity " << s.units.nuLattice()
      << ", lattice Mach number " << mach << ", deltaT " << s.units.dt();
    return o.str();
}

} // namespace

LbmSolver::LbmSolver(const Case& c, const Setup& setup, const parallel::SlabDecomposition& slabs,
                     SolverRun& run, Log& log)
    : case_(c), setup_(setup), slabs_(slabs), run_(run), comm_(run.communicator()), log_(log) {
    const Grid& slab = slabs.localGrid();
    const auto fields = fieldsFile(run.start());
    obstacles_ = io::readSolid(fields, slab, solid_, comm_);
    if (obstacles_ && setup.interpolatedObstacles)
        solidDistance_ =
            io::readSolidDistance(fields, slab, "system/lbm3dDict obstacleBoundary bouzidi", comm_);
    const ScalarField* distance = solidDistance_ ? &*solidDistance_ : nullptr;
    lbm_ = lbm::LatticeBoltzmann::create(slabs, comm_, setup.faces, obstacles_ ? &solid_ : nullptr,
                                         setup.lattice, distance);
    const Start start = readStart(fields, slabs, setup, *lbm_, comm_);
    const MachCheck mach = checkMach(c, setup, start.fastestSpeed);

    run.startClock(start.time, start.step, setup.control); // deltaT from the units
    log.info("Starting from time " + run.start().name +
             (start.fromPopulations   ? " (populations)"
              : setup.consistentStart ? " (U and rho with the strain's non-equilibrium part)"
                                      : " (equilibrium of U and rho)"));
    log.info(describe(setup, mach.mach));
    if (obstacles_)
        log.info(distance ? "Obstacles: interpolated bounce-back (Bouzidi, linear) on solidDistance"
                          : "Obstacles: half-way bounce-back on the solid mask");
    std::ostringstream memory;
    memory << "Populations take " << double(lbm_->populationBytes()) / (1 << 20) << " MiB";
    if (comm_.isParallel())
        memory << " on rank 0; population halo " << lbm_->haloBytesPerStep()
               << " bytes sent per step by rank 0";
    log.info(memory.str());
    if (setup.tauGiven) log.info("tau from lbm3dDict fixes deltaT; controlDict deltaT is not used");
    if (setup.streamingByDefault)
        log.info("Note: streaming = inPlace is now the default (it was twoLattice: the results "
                 "are the same bit for bit, in half the memory); lbm3dDict streaming = twoLattice "
                 "keeps two lattices");
    if (mach.warning) log.warning(*mach.warning);
    machWarned_ = mach.warning.has_value();
    log.info("");

    output_ = std::make_unique<Output>(c, setup, obstacles_, slabs, comm_);
    if (!run.restarted())
        d_ = output_->sample(run.clock().time(), run.clock().step(), *lbm_);
    else
        output_->continueEnergyHistory();
}

void LbmSolver::step(double) {
    lbm_->step(
        [&](const char* stage, const std::function<void()>& work) { stages().time(stage, work); });
}

void LbmSolver::sample() {
    d_ = output_->sample(run_.clock().time(), run_.clock().step(), *lbm_);
    if (!machWarned_) warnOnceAboveMach(0.1);
}

// The flow may speed up past what the start and the faces promised (a body force, a start at
// rest): the first sample whose fastest fluid node exceeds the limit says so, once, on a fresh
// start as on a restart.
void LbmSolver::warnOnceAboveMach(double limit) {
    const VectorField& U = output_->U();
    const double fastest = comm_.max(parallelMax(U.interior(), [&](int i, int j, int k) {
        if (!lbm_->isFluid(i, j, k)) return 0.0;
        return std::sqrt(U(i, j, k, 0) * U(i, j, k, 0) + U(i, j, k, 1) * U(i, j, k, 1) +
                         U(i, j, k, 2) * U(i, j, k, 2));
    }));
    const double mach = setup_.units.mach(fastest);
    if (!(mach > limit)) return;
    std::ostringstream o;
    o << "lattice Mach number " << mach << " of the flow at time " << run_.clock().time()
      << " (step " << run_.clock().step() << ") is above " << limit
      << ": compressibility errors of order Ma^2; a smaller deltaT (or tau) lowers it";
    log_.warning(o.str());
    machWarned_ = true;
}

void LbmSolver::write(const std::filesystem::path& dir, const io::FileMeta& meta) {
    writeTimeFiles(dir, meta, slabs_.localGrid(), setup_, *lbm_, obstacles_ ? &solid_ : nullptr,
                   solidDistance_ ? &*solidDistance_ : nullptr, comm_);
}

std::string LbmSolver::summary(double) const {
    std::ostringstream o;
    o << "mass = " << d_.mass << "  kineticEnergy = " << d_.kineticEnergy
      << "  maxDivergence = " << d_.maxDivergence;
    return o.str();
}

// The physical fields of the last sample.
const Field<double>* LbmSolver::field(std::string_view name) const {
    if (name == "U") return &output_->U();
    if (name == "rho") return &output_->rho();
    if (name == "p") return &output_->p();
    return nullptr;
}

void LbmSolver::updateFields() { output_->updateFields(*lbm_); }

std::optional<ObstacleLoad> LbmSolver::obstacleLoad(const Vec3& centre) {
    if (!obstacles_) return std::nullopt;
    return output_->obstacleLoad(*lbm_, centre);
}

// lbm3dDict's referenceVelocity and referenceArea (forces.csv's), else the inlet's speed and the
// solid regions' frontal area from their setFields shapes (not the staircase mask).
ForceReference LbmSolver::forceReference() const {
    ForceReference r;
    r.dragDir = setup_.dragDirection;
    if (setup_.referenceVelocity) {
        r.velocity = setup_.referenceVelocity;
        r.area = setup_.referenceArea;
        r.velocitySource = "from lbm3dDict referenceVelocity";
        r.areaSource = "from lbm3dDict referenceArea";
    } else {
        for (const auto& face : case_.grid().faces())
            if (face.kind == BoundaryKind::inlet && face.velocity.norm() > 0) {
                r.velocity = face.velocity.norm();
                r.velocitySource = "from the inlet's speed";
                break;
            }
    }
    const SetFieldsDict dict = readSetFieldsDict(case_);
    const ObstacleReference body = obstacleReference(dict.spec.regions, r.dragDir, case_.grid());
    r.centre = body.centre;
    r.length = body.length;
    if (!r.area && body.area) {
        r.area = body.area;
        r.areaSource = "from " + body.description;
    }
    return r;
}

std::string LbmSolver::closing(std::int64_t steps, double seconds) const {
    const std::int64_t cells = case_.grid().cellCount();
    std::ostringstream o;
    o << "Throughput: " << steps << " steps of " << cells << " cells in " << seconds
      << " s = " << (seconds > 0 ? double(steps) * double(cells) / seconds / 1e6 : 0.0)
      << " MLUPS (writes and diagnostics included";
    if (comm_.isParallel()) o << "; all cells of " << comm_.size() << " ranks";
    o << ")";
    return o.str();
}

} // namespace fieldkit::lbm3d
