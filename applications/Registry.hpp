#pragma once
// The solvers of fieldkit, in one explicit list (Registry.cpp; no static initialisers): what a
// binary that reads a case asks of the application the case names (controlDict.application).
#include <string>
#include <vector>

#include "case/Case.hpp"
#include "case/CommandLine.hpp"
#include "initial/SolverApplication.hpp"

namespace fieldkit {

// pic3d, lbm3d, vortex3d, in that order (the order -help and the errors list them in).
const std::vector<SolverApplication>& solverApplications();
std::vector<std::string> applicationNames();

// The application a case is set up for.
const SolverApplication& applicationOf(const Case& c);

// An Application (usage, dictionaries, options) of a binary that reads a case: the registered
// solvers as controlDict.application's choices, and the case's controlDict, meshDict and
// physicalProperties among its dictionaries.
Application caseApplication(const std::string& name, const std::string& synopsis);

// The log's warnings on setFieldsDict's regions for a case set up for app: keys that only
// other solvers read, and regions that set nothing.
std::vector<std::string> regionWarnings(const SolverApplication& app, const SetFieldsSpec& spec);

} // namespace fieldkit
