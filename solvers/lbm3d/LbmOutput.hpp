#pragma once
// lbm3d's postProcessing: diagnostics.csv (METHODS §6, from the physical rho and U) and
// forces.csv (momentum exchange on the obstacles, physical units, and Cd when lbm3dDict gives a
// reference velocity and area). With -parallel the rows are sums over the ranks' slabs (equal
// to the serial ones to round-off) and rank 0 writes the files.
#include <memory>

#include "LbmSetup.hpp"
#include "diagnostics/EnergyRate.hpp"
#include "functions/FunctionObject.hpp"
#include "io/Csv.hpp"
#include "output/DiagnosticsCsv.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "spectral/Spectral.hpp"

namespace fieldkit::lbm3d {

class Output {
public:
    // slabs: this rank's slab (serially the whole grid).
    Output(const Case& c, const Setup& s, bool obstacles, const parallel::SlabDecomposition& slabs,
           const parallel::Communicator& comm);
    // Samples the state: a diagnostics row, and a forces row when there are obstacles
    // (collective). Throws RunError naming the step, on every rank alike, when a value is not
    // finite, the mass is not positive or the mean speed exceeds the lattice speed of sound, or
    // a density is negative (a blow-up).
    Diagnostics sample(double time, std::int64_t step, const lbm::LatticeBoltzmann& lbm);
    // The physical rho, U and p of the state, without a row (for function objects between
    // samples).
    void updateFields(const lbm::LatticeBoltzmann& lbm);
    // On a restart: −dE/dt continues from the CSV's rows up to the start time (collective).
    void continueEnergyHistory();
    void flush();
    // What the last sample saw: the physical rho and U of the rank's slab, and the force on the
    // obstacles summed over the ranks (physical units).
    const ScalarField& rho() const { return rho_; }
    const VectorField& U() const { return U_; }
    const ScalarField& p() const { return p_; } // p = (rho − rho0) c_s², physical units
    const Vec3& obstacleForce() const { return force_; }
    // The force on the obstacles of the lattice's last step, summed over the ranks as sample()
    // sums it (the same bits), and its moment about `centre` (physical units; collective).
    ObstacleLoad obstacleLoad(const lbm::LatticeBoltzmann& lbm, const Vec3& centre) const;

private:
    Vec3 summedForce(const lbm::LatticeBoltzmann& lbm) const; // physical, over the ranks

    const Case* case_;
    const Setup* setup_;
    const parallel::SlabDecomposition* slabs_;
    parallel::Communicator comm_;
    std::unique_ptr<Spectral> spectral_;          // curl on a fully periodic box
    std::unique_ptr<DiagnosticsCsv> diagnostics_; // rank 0's
    std::unique_ptr<io::CsvWriter> forces_;       // rank 0's
    EnergyRate energyRate_;                       // dissipationFromEnergy, −dE/dt (METHODS §6)
    ScalarField rho_;
    VectorField U_;
    ScalarField p_;
    Vec3 force_ = Vec3::Zero();
};

} // namespace fieldkit::lbm3d
