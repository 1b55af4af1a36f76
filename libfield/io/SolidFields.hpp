#pragma once
// The obstacles of a time directory, as setFields writes them from the regions with
// solid = true (initial/Regions.hpp) and the solvers write them back each time: the mask `solid`
// (1 in obstacle cells) and its signed distance `solidDistance` (negative in solids). lbm3d
// and pic3d read the same datasets, so one setFieldsDict gives both the same solid cells.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/Field.hpp"
#include "core/Grid.hpp"
#include "parallel/Communicator.hpp"

namespace fieldkit::io {

// The mask on g (this rank's slab; all zero when the file has no `solid`), and whether any cell
// of any rank is solid. InputError naming the file for a value other than 0 or 1. Collective.
bool readSolid(const std::filesystem::path& fields, const Grid& g, Field<std::uint8_t>& solid,
               const parallel::Communicator& comm = parallel::Communicator::serial());

// The signed distance on g; an InputError naming the file and what needs it (`neededFor`, e.g.
// "system/lbm3dDict obstacleBoundary bouzidi") when the file has none. Collective.
ScalarField
readSolidDistance(const std::filesystem::path& fields, const Grid& g, const std::string& neededFor,
                  const parallel::Communicator& comm = parallel::Communicator::serial());

} // namespace fieldkit::io
