#include "Registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "applications/lbm3d/Lbm3dCase.hpp"
#include "applications/pic3d/Pic3dCase.hpp"
#include "applications/vortex3d/Vortex3dCase.hpp"

namespace fieldkit {

const std::vector<SolverApplication>& solverApplications() {
    static const std::vector<SolverApplication> list = {describePic3d(), describeLbm3d(),
                                                        describeVortex3d()};
    return list;
}

std::vector<std::string> applicationNames() {
    std::vector<std::string> names;
    for (const auto& a : solverApplications()) names.push_back(a.name);
    return names;
}

const SolverApplication& applicationOf(const Case& c) {
    for (const auto& a : solverApplications())
        if (a.name == c.control().application) return a;
    // Case checked controlDict.application against the same list.
    throw std::logic_error("no registered solver '" + c.control().application + "'");
}

Application caseApplication(const std::string& name, const std::string& synopsis) {
    Application app;
    app.name = name;
    app.synopsis = synopsis;
    app.applications = applicationNames();
    app.dictionaries = {controlDictSchema(app.applications), meshDictSchema(),
                        physicalPropertiesSchema()};
    return app;
}

namespace {

bool reads(const SolverApplication& a, const std::string& key) {
    return std::find(a.regionKeys.begin(), a.regionKeys.end(), key) != a.regionKeys.end();
}

// "lbm3d", or "pic3d and lbm3d": the solvers that read a region key.
std::string readersOf(const std::string& key) {
    std::vector<std::string> names;
    for (const auto& a : solverApplications())
        if (reads(a, key)) names.push_back(a.name);
    std::string text;
    for (std::size_t n = 0; n < names.size(); ++n)
        text += (n == 0 ? "" : n + 1 == names.size() ? " and " : ", ") + names[n];
    return text;
}

} // namespace

std::vector<std::string> regionWarnings(const SolverApplication& app, const SetFieldsSpec& spec) {
    std::vector<std::string> out;
    for (const auto& r : spec.regions) {
        // A key given at all (true or false) is one this solver may not read.
        const std::pair<const char*, bool> keys[] = {
            {"solid", r.solid.has_value()}, {"seedParticles", r.seedParticles.has_value()}};
        for (const auto& [key, set] : keys)
            if (set && !reads(app, key))
                out.push_back("[region." + r.name + "] " + key + " is for " + readersOf(key) +
                              "; ignored for " + app.name);
        if (!r.U && !r.solid && !r.seedParticles)
            out.push_back("[region." + r.name + "] sets neither U, solid nor seedParticles");
    }
    return out;
}

} // namespace fieldkit
