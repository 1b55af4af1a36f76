#pragma once
// lbm3d's postProcessing: diagnostics.csv (METHODS §6, from the physical rho and U) and
// forces.csv (momentum exchange on the obstacles, physical units, and Cd when lbm3dDict gives a
// reference velocity and area).
#include <memory>

#include "LbmSetup.hpp"
#include "diagnostics/DiagnosticsCsv.hpp"
#include "io/Csv.hpp"
#include "spectral/Spectral.hpp"

namespace fieldkit::lbm3d {

class Output {
public:
    Output(const Case& c, const Setup& s, bool obstacles);
    // Samples the state: a diagnostics row, and a forces row when there are obstacles.
    // Throws RunError naming the step when a value is not finite, the mass is not positive or the
    // mean speed exceeds the lattice speed of sound, or a density is negative (a blow-up).
    Diagnostics sample(double time, std::int64_t step, const lbm::LatticeBoltzmann& lbm);
    void flush();

private:
    const Case* case_;
    const Setup* setup_;
    std::unique_ptr<Spectral> spectral_; // curl on a fully periodic box
    DiagnosticsCsv diagnostics_;
    std::unique_ptr<io::CsvWriter> forces_;
    ScalarField rho_;
    VectorField U_;
};

} // namespace fieldkit::lbm3d
