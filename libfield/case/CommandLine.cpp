#include "case/CommandLine.hpp"

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace po = boost::program_options;

namespace fieldkit {

const Overrides& CommandLine::overridesOf(const std::string& dictionary) const {
    static const Overrides none;
    auto it = overrides.find(dictionary);
    return it == overrides.end() ? none : it->second;
}

std::string usage(const Application& app) {
    std::ostringstream out;
    out << "Usage: " << app.name << " [-case DIR] [options] [--FILE.KEY=VALUE ...]\n"
        << app.synopsis << "\n\n"
        << "  -case DIR              the case directory (default: the current directory)\n"
        << "  -help                  print this message\n";
    if (app.acceptsParallel)
        out << "  -parallel              run on the ranks of mpirun (z slabs, collective output)\n";
    std::ostringstream own;
    own << app.options;
    if (!app.options.options().empty()) out << own.str();
    out << "  --FILE.KEY=VALUE       override a dictionary key, e.g. --controlDict.endTime=0.5\n"
        << "                         or --meshDict.boundary.zmax=wall; the command line wins\n\n";
    if (!app.dictionaries.empty()) {
        out << "Dictionaries (key = default; meaning; expected):\n";
        for (const auto& d : app.dictionaries) out << d.usage() << "\n";
    }
    return out.str();
}

CommandLine parseCommandLine(int argc, const char* const argv[], const Application& app) {
    CommandLine cl;
    for (int a = 0; a < argc; ++a) {
        if (a > 0) cl.invocation += ' ';
        cl.invocation += argv[a];
    }

    po::options_description all;
    all.add_options()("case", po::value<std::string>(), "case directory")("help", "usage");
    if (app.acceptsParallel) all.add_options()("parallel", "run on the ranks of mpirun");
    all.add(app.options);

    // Single-dash long options as OpenFOAM writes them (-case), no guessing of abbreviations.
    const int style =
        (po::command_line_style::unix_style | po::command_line_style::allow_long_disguise) &
        ~po::command_line_style::allow_guessing;
    po::parsed_options parsed(&all);
    try {
        parsed = po::command_line_parser(argc, argv)
                     .options(all)
                     .style(style)
                     .allow_unregistered()
                     .run();
    } catch (const po::error& e) {
        throw InputError("command line: " + printable(e.what()) + "; see " + app.name + " -help");
    }

    std::vector<std::string> dictNames;
    for (const auto& d : app.dictionaries) dictNames.push_back(d.name());
    std::vector<po::option> known;
    for (const auto& opt : parsed.options) {
        const std::string token =
            opt.original_tokens.empty() ? opt.string_key : opt.original_tokens.front();
        if (opt.position_key >= 0)
            throw InputError("command line: unexpected argument '" + printable(token) + "'; see " +
                             app.name + " -help");
        if (!opt.unregistered) {
            known.push_back(opt);
            continue;
        }
        // The option's name as typed, without dashes or '=VALUE' (Program_options may have read
        // an unknown '-name' as a short option with a value).
        std::string name = token.substr(std::min(token.find_first_not_of('-'), token.size()));
        name = name.substr(0, name.find('='));
        const auto dot = name.find('.');
        const std::string dict = dot == std::string::npos ? "" : name.substr(0, dot);
        if (std::find(dictNames.begin(), dictNames.end(), dict) == dictNames.end()) {
            std::string hint;
            for (const auto& o : all.options())
                if (!name.empty() && o->long_name().rfind(name, 0) == 0)
                    hint = "; did you mean -" + o->long_name() + "? (options are not abbreviated)";
            if (dot != std::string::npos)
                hint = "; " + app.name + " reads no dictionary '" + printable(dict) + "'";
            throw InputError("command line: unknown option '" + printable(token) + "'" + hint +
                             "; see " + app.name + " -help");
        }
        const auto eq = token.find('=');
        if (eq == std::string::npos)
            throw InputError("command line: '" + printable(token) + "': expected --" +
                             printable(name) + "=VALUE");
        cl.overrides[dict].emplace_back(name.substr(dot + 1), token.substr(eq + 1));
    }
    parsed.options = known;
    try {
        po::store(parsed, cl.options);
        po::notify(cl.options);
    } catch (const po::error& e) {
        throw InputError("command line: " + printable(e.what()) + "; see " + app.name + " -help");
    }
    if (cl.options.count("help")) {
        std::cout << usage(app);
        std::exit(0);
    }
    cl.parallel = cl.options.count("parallel") > 0;
    cl.applications = app.applications;
    if (cl.options.count("case")) cl.caseDir = cl.options["case"].as<std::string>();
    return cl;
}

} // namespace fieldkit
