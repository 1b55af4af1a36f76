// postProcess: controlDict's function objects on stored times (OpenFOAM's `postProcess -func`),
// by the code the solvers run them with in-run, so that the two agree at written times.
//
// Usage: postProcess [-case DIR] -func NAME [-func NAME ...] [-time RANGES | -latestTime]
//
// NAME is a [functions.NAME] section of system/controlDict, or one of the derived-field types
// (vorticity, Q, magU, lambda2) with its defaults. For each selected time (every time, 0
// included, without -time) the fields of its fields.h5 are what the objects read: U, p (for a
// lattice Boltzmann run's times without p, p = (rho − rho0) c_s² from rho and the tau it
// recorded), rho. probes merge their rows into postProcessing/NAME/FIELD.csv (rows of the
// selected times replaced, the others kept), lines rewrite postProcessing/NAME/<time>/, and
// derived fields are added to (or replaced in) the time's fields.h5 by an atomic rename of an
// amended copy, after which the XDMF index is rewritten.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "applications/Registry.hpp"
#include "case/Case.hpp"
#include "case/TimeSelection.hpp"
#include "core/Error.hpp"
#include "functions/FunctionObjects.hpp"
#include "io/FieldFile.hpp"
#include "io/Temporaries.hpp"
#include "lbm/Units.hpp"
#include "output/XdmfIndex.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "run/Main.hpp"

using namespace fieldkit;
namespace fs = std::filesystem;

namespace {

Application postProcessApplication() {
    Application app = caseApplication(
        "postProcess", "controlDict's function objects (probes, lines, derived fields) on stored "
                       "times, as the solvers run them.");
    addTimeSelectionOptions(app);
    namespace po = boost::program_options;
    app.options.add_options()(
        "func", po::value<std::vector<std::string>>()->composing(),
        "NAME of a [functions.NAME] section of controlDict, or a derived-field type (vorticity, "
        "Q, magU, lambda2); repeat for several");
    return app;
}

// The specifications asked for: controlDict's sections by name, else a derived-field type.
std::vector<FunctionSpec> chosenFunctions(const Case& c, const std::vector<std::string>& names) {
    std::vector<FunctionSpec> out;
    for (const auto& name : names) {
        const auto& all = c.functions();
        const auto it = std::find_if(all.begin(), all.end(),
                                     [&](const FunctionSpec& s) { return s.name == name; });
        if (it != all.end()) {
            out.push_back(*it);
            continue;
        }
        const auto& types = functionTypeNames();
        FunctionSpec s;
        s.name = s.typeName = name;
        for (FunctionType t :
             {FunctionType::vorticity, FunctionType::Q, FunctionType::magU, FunctionType::lambda2})
            if (derivedFieldName(t) != "" && types[std::size_t(t)] == name) s.type = t;
        if (derivedFieldName(s.type).empty()) {
            std::string known;
            for (const auto& f : all) known += " " + f.name;
            throw InputError("-func " + name + ": no [functions." + name + "] in " +
                             c.controlDict().file().string() +
                             " and not a derived-field type; expected one of the sections (" +
                             (known.empty() ? std::string(" none") : known) +
                             " ) or vorticity, Q, magU, lambda2");
        }
        out.push_back(s);
    }
    return out;
}

// The fields an object may read at one stored time.
class StoredFields {
public:
    explicit StoredFields(const Case& c) : case_(&c) {}

    void read(const io::TimeEntry& t) {
        const fs::path path = t.path / "fields.h5";
        if (!fs::exists(path))
            throw InputError(path.string() + ": not found; expected the grid fields of time " +
                             t.name);
        const io::FieldFileReader file(path, case_->grid());
        meta_ = file.meta();
        fields_.clear();
        const Grid& g = case_->grid();
        for (const auto& name : file.datasets()) {
            const io::DatasetInfo info = file.info(name);
            if (info.typeClass != io::DatasetInfo::Class::floating) continue;
            const int nc = info.dims.size() == 4 ? int(info.dims[3]) : 1;
            if (info.dims.size() != 3 && !(info.dims.size() == 4 && (nc == 3 || nc == 9)))
                continue; // e.g. populations, stored component-major
            Field<double> f(g, nc, 0, name);
            file.read(name, f);
            fields_.emplace(name, std::move(f));
        }
        // A lattice Boltzmann time records rho and tau: its pressure as the solver derives it.
        if (!fields_.count("p") && fields_.count("rho") && file.hasAttribute("tau") &&
            case_->physics().nu > 0) {
            const auto units =
                lbm::Units::fromTau(case_->physics().nu, g.spacing(0),
                                    file.attribute<double>("tau"), case_->physics().rho);
            Field<double> p(g, 1, 0, "p");
            const Field<double>& rho = fields_.at("rho");
            for (std::size_t n = 0; n < std::size_t(g.cellCount()); ++n)
                p.data()[n] = units.pressureFromDensity(rho.data()[n]);
            fields_.emplace("p", std::move(p));
        }
    }
    const Field<double>* find(std::string_view name) const {
        const auto it = fields_.find(std::string(name));
        return it == fields_.end() ? nullptr : &it->second;
    }
    const io::FileMeta& meta() const { return meta_; }

private:
    const Case* case_;
    io::FileMeta meta_;
    std::map<std::string, Field<double>> fields_;
};

bool writesFields(const std::vector<FunctionSpec>& specs) {
    return std::any_of(specs.begin(), specs.end(),
                       [](const FunctionSpec& s) { return !derivedFieldName(s.type).empty(); });
}

} // namespace

int main(int argc, char* argv[]) {
    return runMain("postProcess", [&] {
        const CommandLine commandLine = parseCommandLine(argc, argv, postProcessApplication());
        if (!commandLine.has("func"))
            throw InputError("postProcess: -func NAME is required (a [functions.NAME] section of "
                             "system/controlDict, or vorticity, Q, magU, lambda2)");
        const TimeSelection selection = timeSelectionFrom(commandLine);
        const Case c(commandLine);
        const auto specs =
            chosenFunctions(c, commandLine.options["func"].as<std::vector<std::string>>());
        for (const auto& s : specs)
            if (s.type == FunctionType::vorticity && applicationOf(c).vorticityIsState)
                throw InputError("-func " + s.name + ": " + c.control().application +
                                 " keeps omega as its state in fields.h5 (nothing to derive)");
        const auto times = selectTimes(c.dir(), selection, c.control().timePrecision);
        const parallel::Communicator serial = parallel::Communicator::serial();
        const parallel::SlabDecomposition slabs(c.grid(), serial);

        StoredFields stored(c);
        stored.read(times.front());
        // A derived field the time already holds is recomputed, not refused as the solver's own.
        std::vector<std::string> derived;
        for (const auto& s : specs) derived.push_back(derivedFieldName(s.type));
        auto lookup = [&](std::string_view name) -> const Field<double>* {
            if (std::find(derived.begin(), derived.end(), name) != derived.end()) return nullptr;
            return stored.find(name);
        };
        FunctionSource source;
        source.fields = lookup;
        FunctionObjects functions(c, specs, slabs, serial, source, times.front().value,
                                  times.front().path, true);
        for (const auto& line : functions.describe())
            std::cout << "Function object " << line << '\n';

        for (std::size_t n = 0; n < times.size(); ++n) {
            const io::TimeEntry& t = times[n];
            if (n > 0) stored.read(t);
            const FunctionState state{stored.meta().time, stored.meta().step, lookup, {}};
            functions.sample(state, true);
            if (!writesFields(specs)) {
                functions.write(t.path, t.name, state);
            } else {
                // Amend a copy, then rename it over fields.h5: the time is never half-written.
                const fs::path temp = io::temporaryFor(t.path);
                const io::LiveTemporary live(temp);
                fs::create_directories(temp);
                fs::copy_file(t.path / "fields.h5", temp / "fields.h5",
                              fs::copy_options::overwrite_existing);
                functions.write(temp, t.name, state);
                fs::rename(temp / "fields.h5", t.path / "fields.h5");
                fs::remove_all(temp);
            }
            std::cout << "Time = " << t.name << '\n';
        }
        functions.flush();
        if (writesFields(specs)) writeXdmfIndex(c.dir(), c.grid());
        std::cout << "End\n";
        return 0;
    });
}
