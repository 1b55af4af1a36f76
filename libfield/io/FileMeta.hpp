#pragma once
// What fields.h5 and particles.h5 record about the run besides the grid: no wall-clock values,
// so the same state always gives the same bytes.
#include <cstdint>
#include <string>

namespace fieldkit::io {

struct FileMeta {
    double time = 0;
    std::int64_t step = 0;
    std::string solver;
};

} // namespace fieldkit::io
