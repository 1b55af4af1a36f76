#pragma once
// The command line every fieldkit binary shares: -case DIR (or --case DIR), -help, utility
// options, and --FILE.KEY=VALUE overrides of any dictionary key (sections as dotted names).
// Abbreviated options are not guessed: an unknown option is an error.
#include <boost/program_options.hpp>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "case/Dictionary.hpp"

namespace fieldkit {

struct Application {
    std::string name;     // pic3d, setFields, ...
    std::string synopsis; // one line: what it does
    std::vector<DictionarySchema>
        dictionaries; // the dictionaries it reads, for -help and overrides
    boost::program_options::options_description options{"Options"}; // its own flags
    bool acceptsParallel = false; // -parallel: a run on the ranks of mpirun (solvers only)
    // The solvers controlDict.application may name (applications/Registry.hpp's list).
    std::vector<std::string> applications;
};

struct CommandLine {
    std::filesystem::path caseDir = ".";
    std::map<std::string, Overrides> overrides; // by dictionary name
    boost::program_options::variables_map options;
    std::string invocation; // the command as typed, for the log header
    bool parallel = false;  // -parallel given (only where Application::acceptsParallel)
    std::vector<std::string> applications; // Application::applications

    const Overrides& overridesOf(const std::string& dictionary) const;
    bool has(const std::string& option) const { return options.count(option) > 0; }
};

// Parses argv. Prints the usage and exits 0 on -help; throws InputError on a bad command line.
CommandLine parseCommandLine(int argc, const char* const argv[], const Application& app);

std::string usage(const Application& app);

} // namespace fieldkit
