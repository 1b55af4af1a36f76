#pragma once
// lbm3d's time directories. fields.h5 holds rho, U (physical units), stress (on request),
// solid (where obstacles exist), solidDistance (with interpolated bounce-back) and the populations
// f (Q, nz, ny, nx) in storage precision with the attributes lattice and precision, so a restart
// from any written time continues bit-identically. The start time may instead give U, and rho or p
// (setFields' output). With -parallel each rank reads and writes its slab (g is
// SlabDecomposition::localGrid()): the checks of the data are combined over the ranks, so every
// rank throws the same InputError, and fields.h5 is written collectively with the serial run's
// datasets.
#include <cstdint>
#include <filesystem>
#include <optional>

#include "LbmSetup.hpp"
#include "io/FileMeta.hpp"
#include "io/TimeDirectories.hpp"
#include "parallel/Communicator.hpp"

namespace fieldkit::lbm3d {

struct Start {
    double time = 0;
    std::int64_t step = 0;
    bool fromPopulations = false; // a restart: f was read
    double fastestSpeed = 0;      // the largest |U| of the start fields (physical)
};

std::filesystem::path fieldsFile(const io::TimeEntry& start);
// The start state from fields.h5: the populations f when it holds them, else f from U and ρ
// (from rho, or p) with the strain rate's non-equilibrium part unless lbm3dDict says
// initialisation = equilibrium. slabs: the grid's decomposition (g is its local grid).
Start readStart(const std::filesystem::path& fields, const parallel::SlabDecomposition& slabs,
                const Setup& s, lbm::LatticeBoltzmann& lbm, const parallel::Communicator& comm);

// The macroscopic fields in physical units (stress only when given).
void physicalFields(const lbm::LatticeBoltzmann& lbm, const lbm::Units& units, ScalarField& rho,
                    VectorField& U, Field<double>* stress);

void writeTimeFiles(const std::filesystem::path& dir, const io::FileMeta& meta, const Grid& g,
                    const Setup& s, const lbm::LatticeBoltzmann& lbm,
                    const Field<std::uint8_t>* solid, const ScalarField* solidDistance,
                    const parallel::Communicator& comm = parallel::Communicator::serial());

} // namespace fieldkit::lbm3d
