#include "io/SolidFields.hpp"

#include "core/Error.hpp"
#include "io/FieldFile.hpp"
#include "io/FiniteCheck.hpp"

namespace fieldkit::io {

bool readSolid(const std::filesystem::path& fields, const Grid& g, Field<std::uint8_t>& solid,
               const parallel::Communicator& comm) {
    solid = Field<std::uint8_t>(g, 1, 0, "solid");
    const FieldFileReader in(fields, g);
    if (!in.has("solid")) return false;
    in.read("solid", solid);
    // The largest bad value over the ranks, so that every rank names the same one.
    std::int64_t bad = -1;
    bool any = false;
    for (std::int64_t n = 0; n < solid.size(); ++n) {
        const std::uint8_t v = solid.data()[n];
        if (v > 1) bad = std::max(bad, std::int64_t(v));
        any = any || v == 1;
    }
    bad = comm.max(bad);
    if (bad >= 0)
        throw InputError(fields.string() + ": dataset 'solid' holds " + std::to_string(bad) +
                         "; expected 0 (fluid) or 1 (solid)");
    return comm.anyTrue(any);
}

ScalarField readSolidDistance(const std::filesystem::path& fields, const Grid& g,
                              const std::string& neededFor, const parallel::Communicator& comm) {
    const FieldFileReader in(fields, g);
    if (!in.has("solidDistance"))
        throw InputError(fields.string() +
                         ": no dataset 'solidDistance'; expected the obstacles' signed distance "
                         "for " +
                         neededFor + " (setFields writes it beside the solid mask)");
    ScalarField d = makeScalarField(g, "solidDistance");
    in.read("solidDistance", d);
    requireFinite(d, fields, "solidDistance", comm);
    return d;
}

} // namespace fieldkit::io
