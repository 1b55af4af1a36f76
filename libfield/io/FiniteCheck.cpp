#include "io/FiniteCheck.hpp"

#include <cmath>

#include "core/Error.hpp"

namespace fieldkit::io {

void requireFinite(std::span<const double> values, const std::filesystem::path& file,
                   const std::string& dataset, const parallel::Communicator& comm) {
    bool bad = false;
    for (std::size_t n = 0; n < values.size() && !bad; ++n) bad = !std::isfinite(values[n]);
    if (comm.anyTrue(bad))
        throw InputError(file.string() + ": dataset '" + dataset +
                         "' holds a non-finite value; expected finite numbers");
}

} // namespace fieldkit::io
