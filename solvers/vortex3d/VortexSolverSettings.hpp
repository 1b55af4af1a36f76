#pragma once
// system/vortex3dDict read into vortex::Settings, with the checks the schema cannot express.
#include "case/Case.hpp"
#include "vortex/VortexSettings.hpp"

namespace fieldkit::vortex3d {

// The same on every rank of a parallel run (every method and diffusion runs with -parallel).
vortex::Settings readSettings(const Case& c);

} // namespace fieldkit::vortex3d
