#pragma once
// lbm3d's time directories. fields.h5 holds rho, U (physical units), stress (on request),
// solid (where obstacles exist) and the populations f (Q, nz, ny, nx) in storage precision with
// the attributes lattice and precision, so a restart from any written time continues
// bit-identically. The start time may instead give U, and rho or p (setFields' output).
#include <cstdint>
#include <filesystem>

#include "LbmSetup.hpp"
#include "io/FileMeta.hpp"
#include "io/TimeDirectories.hpp"

namespace fieldkit::lbm3d {

struct Start {
    double time = 0;
    std::int64_t step = 0;
    bool fromPopulations = false; // a restart: f was read
    double fastestSpeed = 0;      // the largest |U| of the start fields (physical)
};

std::filesystem::path fieldsFile(const io::TimeEntry& start);
// The obstacle mask of the start time (all zero when the file has no `solid`); true if any.
bool readSolid(const std::filesystem::path& fields, const Grid& g, Field<std::uint8_t>& solid);
Start readStart(const std::filesystem::path& fields, const Grid& g, const Setup& s,
                lbm::LatticeBoltzmann& lbm);

// The macroscopic fields in physical units (stress only when given).
void physicalFields(const lbm::LatticeBoltzmann& lbm, const lbm::Units& units, ScalarField& rho,
                    VectorField& U, Field<double>* stress);

void writeTimeFiles(const std::filesystem::path& dir, const io::FileMeta& meta, const Grid& g,
                    const Setup& s, const lbm::LatticeBoltzmann& lbm,
                    const Field<std::uint8_t>* solid);

} // namespace fieldkit::lbm3d
