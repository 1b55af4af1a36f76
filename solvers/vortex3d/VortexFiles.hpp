#pragma once
// vortex3d's time directories. fields.h5: U and omega (nz, ny, nx, 3); for covector also
// Uprevious (the previous step's velocity, for the midpoint velocity); attributes method,
// energyHistory (the last two (time, kineticEnergy) samples), centroid (the last unwrapped
// |omega| centroid), timeSinceRemesh (vic) and previousDeltaT (covector). particles.h5 (vic):
// x, v, mass, alpha. A restart from them continues bit-identically.
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "case/Case.hpp"
#include "io/FileMeta.hpp"
#include "io/TimeDirectories.hpp"
#include "parallel/Communicator.hpp"
#include "spectral/Spectral.hpp"
#include "vortex/CovectorStep.hpp"
#include "vortex/VicStep.hpp"
#include "vortex/VortexDiagnostics.hpp"

namespace fieldkit::vortex3d {

struct Start {
    double time = 0;
    std::int64_t step = 0;
    std::string_view from; // what the state was built from, for the log
};

// The solver's state: one of the two methods' states, and the diagnostics' memory.
struct SolverState {
    std::unique_ptr<vortex::VicState> vic;
    std::unique_ptr<vortex::CovectorState> covector;
    vortex::EnergyRate energyRate;
    vortex::CentroidTracker centroid;

    const VectorField& U() const { return vic ? vic->U : covector->U; }
    const VectorField& omega() const { return vic ? vic->omega : covector->omega; }
    const GradientField& gradU() const { return vic ? vic->gradU : covector->gradU; }
};

Start readStartTime(const Case& c, const vortex::Settings& settings, const io::TimeEntry& start,
                    Spectral& spectral, SolverState& s);

// Collective: fields.h5 written by every rank of comm (the serial writer with the stand-in).
void writeTimeFiles(const std::filesystem::path& dir, const io::FileMeta& meta, const Case& c,
                    const vortex::Settings& settings, const SolverState& s,
                    const parallel::Communicator& comm);

} // namespace fieldkit::vortex3d
