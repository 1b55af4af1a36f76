#pragma once
// system/vortex3dDict read into vortex::Settings, with the checks the schema cannot express.
#include "case/Case.hpp"
#include "parallel/Communicator.hpp"
#include "vortex/VortexSettings.hpp"

namespace fieldkit::vortex3d {

// With a parallel communicator also what -parallel supports (checked alike on every rank).
vortex::Settings
readSettings(const Case& c, const parallel::Communicator& comm = parallel::Communicator::serial());

} // namespace fieldkit::vortex3d
