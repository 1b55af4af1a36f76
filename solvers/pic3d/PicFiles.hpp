#pragma once
// pic3d's time directories: fields.h5 (U, p) and particles.h5 (x, v, mass, and C for APIC).
#include <cstdint>
#include <filesystem>

#include "PicSettings.hpp"
#include "PicState.hpp"
#include "case/Case.hpp"
#include "io/FileMeta.hpp"
#include "io/TimeDirectories.hpp"

namespace fieldkit::pic3d {

struct Start {
    double time = 0;
    std::int64_t step = 0;
    bool seeded = false; // particles were seeded here (no particles.h5 in the start time)
};

// Reads the start time: U (and p) from fields.h5, particles from particles.h5 when present,
// otherwise seeded from U. APIC particles without C get it from one grid-to-particle of U.
Start readStartTime(const Case& c, const Settings& settings, const io::TimeEntry& start, State& s);

void writeTimeFiles(const std::filesystem::path& dir, const io::FileMeta& meta, const Case& c,
                    const Settings& settings, const State& s);

} // namespace fieldkit::pic3d
