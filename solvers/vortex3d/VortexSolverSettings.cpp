#include "VortexSolverSettings.hpp"

#include "applications/vortex3d/Vortex3dCase.hpp"

namespace fieldkit::vortex3d {

using namespace fieldkit::vortex;

Settings readSettings(const Case& c) {
    const Dictionary d = c.read(vortex3dDictSchema(), true);
    Settings s;
    s.method = d.get<std::string>("method") == "vic" ? Method::vic : Method::covector;
    const std::string diffusion = d.get<std::string>("diffusion");
    s.diffusion = diffusion == "spectral" ? Diffusion::spectral
                  : diffusion == "pse"    ? Diffusion::pse
                                          : Diffusion::none;
    const std::string scheme = d.get<std::string>("timeScheme");
    s.timeScheme = scheme == "rk2"   ? TimeScheme::rk2
                   : scheme == "rk3" ? TimeScheme::rk3
                                     : TimeScheme::rk4;
    s.remeshInterval = d.get<int>("remeshInterval");
    s.lagrangianCfl = d.get<double>("lagrangianCfl");
    s.interpolation = *interpolationKernelFromName(d.get<std::string>("interpolation"));
    s.dealias = d.get<std::string>("dealiasing") == "twoThirds";
    s.meanVelocity = d.get<Vec3>("meanVelocity");
    s.diagnosticsInterval = d.get<int>("diagnosticsInterval");
    if (s.method == Method::covector && s.diffusion == Diffusion::pse)
        throw d.error("diffusion", "spectral or none with method = covector (PSE needs particles)");
    if (!c.grid().fullyPeriodic())
        throw InputError((c.dir() / "system/meshDict").string() +
                         ": expected every face periodic (vortex3d solves for the velocity by "
                         "FFT on a periodic box)");
    return s;
}

} // namespace fieldkit::vortex3d
