// listTimes: the case's stored times, one name per line (OpenFOAM's foamListTimes), and with -rm
// their removal.
//
// Usage: listTimes [-case DIR] [-time RANGES | -latestTime] [-withZero] [-rm]
//
// Without -withZero the start directory `0` is left out, as foamListTimes does (it holds the
// initial state, not a result). With -rm each listed time directory is first renamed to a hidden
// temporary (`.<time>.tmp.<pid>`, one atomic rename) and then deleted, so a kill midway never
// leaves a half-removed time that a restart or a reader would take for a written one: at most a
// hidden temporary, which the next solver run removes. postProcessing/ is left as it is.
#include <filesystem>
#include <iostream>
#include <system_error>

#include "applications/Registry.hpp"
#include "case/Case.hpp"
#include "case/TimeSelection.hpp"
#include "core/Error.hpp"
#include "io/Temporaries.hpp"
#include "run/Main.hpp"

using namespace fieldkit;

namespace {

Application listTimesApplication() {
    Application app = caseApplication(
        "listTimes", "The case's time directories, one per line (without 0 unless -withZero); "
                     "with -rm, removes them.");
    addTimeSelectionOptions(app);
    app.options.add_options()("withZero",
                              "list the time 0 too")("rm", "remove the listed time directories");
    return app;
}

// The selected times; every time (possibly none) when nothing is selected.
std::vector<io::TimeEntry> chosenTimes(const Case& c, const TimeSelection& selection,
                                       bool withZero) {
    std::vector<io::TimeEntry> times =
        selection.all() ? io::listTimes(c.dir())
                        : selectTimes(c.dir(), selection, c.control().timePrecision);
    if (!withZero) std::erase_if(times, [](const io::TimeEntry& t) { return t.value == 0.0; });
    return times;
}

void removeTime(const io::TimeEntry& t) {
    const auto hidden = io::temporaryFor(t.path);
    const io::LiveTemporary live(hidden);
    std::error_code ec;
    std::filesystem::rename(t.path, hidden, ec);
    if (ec)
        throw RunError(t.path.string() + ": could not remove the time directory (" + ec.message() +
                       ")");
    std::filesystem::remove_all(hidden, ec);
    if (ec) throw RunError(hidden.string() + ": could not delete (" + ec.message() + ")");
}

} // namespace

int main(int argc, char* argv[]) {
    return runMain("listTimes", [&] {
        const CommandLine commandLine = parseCommandLine(argc, argv, listTimesApplication());
        const TimeSelection selection = timeSelectionFrom(commandLine);
        const Case c(commandLine);
        const auto times = chosenTimes(c, selection, commandLine.has("withZero"));
        for (const auto& t : times) std::cout << t.name << '\n';
        std::cout.flush();
        if (commandLine.has("rm"))
            for (const auto& t : times) removeTime(t);
        return 0;
    });
}
