#include "io/TimeName.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace fieldkit::io {

std::string timeName(double t, int precision) {
    if (!std::isfinite(t)) throw std::invalid_argument("timeName: time is not finite");
    if (precision < 1) throw std::invalid_argument("timeName: precision must be >= 1");
    if (t == 0.0) t = 0.0; // -0 would be named "-0"
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", precision > 40 ? 40 : precision, t);
    return buf;
}

} // namespace fieldkit::io
