#pragma once
// pic3d's time directories: fields.h5 (U, Uf, p; solid and solidDistance with obstacles) and
// particles.h5 (x, v, mass, and C for APIC), read by this rank's slab and written collectively
// under -parallel (serially the plain files).
#include <cstdint>
#include <filesystem>

#include "PicSettings.hpp"
#include "PicState.hpp"
#include "case/Case.hpp"
#include "io/FileMeta.hpp"
#include "io/TimeDirectories.hpp"
#include "parallel/Communicator.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "pressure/PressureDomain.hpp"

namespace fieldkit::pic3d {

struct Start {
    double time = 0;
    std::int64_t step = 0;
    bool seeded = false; // particles were seeded here (no particles.h5 in the start time)
};

// The obstacles of the start time's fields.h5 into s.solid and s.solidDistance (left empty when
// no cell is solid); on slabs the mask gets `ghosts` ghost planes, filled. Collective.
void readObstacles(const io::TimeEntry& start, State& s, const parallel::SlabDecomposition& slabs,
                   const parallel::Communicator& comm, int ghosts);

// Reads the start time: U, Uf (the faces; their means of U when absent: a start from
// setFields) and p of this rank's slab from fields.h5, the slab's particles from particles.h5
// when present (written by any number of ranks), otherwise seeded from U in the slab's cells
// (the serial seeding, split by slab; none in solid cells). APIC particles without C get it from
// one grid-to-particle of the faces. s lives on the domain's slab grid (the whole grid serially).
Start readStartTime(const Case& c, const Settings& settings, const io::TimeEntry& start, State& s,
                    const pressure::PressureDomain& domain);

// Collective: the same files as a serial run, whatever the rank count.
void writeTimeFiles(const std::filesystem::path& dir, const io::FileMeta& meta, const Case& c,
                    const State& s, const parallel::Communicator& comm);

} // namespace fieldkit::pic3d
