// plotDiagnostics: PNG plots of diagnostics CSV columns against time, drawn by gnuplot, as
// OpenFOAM's foamMonitor draws a postProcessing file.
//
// Usage: plotDiagnostics [-case DIR] [-columns "kineticEnergy dissipation"] [-csv FILE]
//                        [-reference FILE [-referenceColumn N]] [-logscale]
//
// -csv: the CSV (relative to DIR/postProcessing, or a path); default diagnostics.csv, else
// fieldDiagnostics.csv. Without -columns every column but time is plotted. One PNG per column,
// postProcessing/<csv name>_<column>.png; with -reference, column N (default 2) of a
// whitespace-separated file (time in column 1, as ../shared/reference/*.dat) is drawn under
// each. Prints the paths it wrote.
#include <iostream>
#include <optional>
#include <sstream>

#include "case/CommandLine.hpp"
#include "output/CsvTable.hpp"
#include "output/Gnuplot.hpp"
#include "run/Main.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace fieldkit;

namespace {

Application plotDiagnosticsApplication() {
    Application app;
    app.name = "plotDiagnostics";
    app.synopsis = "PNG plots of postProcessing diagnostics columns against time (gnuplot).";
    app.options.add_options()("columns", po::value<std::string>()->value_name("\"A B\""),
                              "the columns to plot (default: all but time)")(
        "csv", po::value<std::string>()->value_name("FILE"),
        "the CSV, in postProcessing/ or a path (default: diagnostics.csv, else "
        "fieldDiagnostics.csv)")("reference", po::value<std::string>()->value_name("FILE"),
                                 "a reference curve file: whitespace columns, time first")(
        "referenceColumn", po::value<int>()->value_name("N")->default_value(2),
        "the reference file's column drawn (1-based)")("logscale", "logarithmic value axis");
    return app;
}

fs::path csvFile(const CommandLine& cl) {
    const fs::path post = cl.caseDir / "postProcessing";
    if (cl.has("csv")) {
        const fs::path given = cl.options["csv"].as<std::string>();
        const fs::path inPost = post / given;
        if (given.is_relative() && fs::exists(inPost)) return inPost;
        if (fs::exists(given)) return given;
        throw InputError(inPost.string() + ": no such file (-csv)");
    }
    for (const char* name : {"diagnostics.csv", "fieldDiagnostics.csv"})
        if (fs::exists(post / name)) return post / name;
    throw InputError(post.string() +
                     ": no diagnostics.csv or fieldDiagnostics.csv; run a solver or "
                     "fieldDiagnostics first, or name the file with -csv");
}

std::vector<std::string> words(const std::string& text) {
    std::istringstream in(text);
    std::vector<std::string> out;
    for (std::string w; in >> w;) out.push_back(w);
    return out;
}

std::vector<std::vector<double>> twoColumns(const CsvTable& t, std::size_t x, std::size_t y) {
    std::vector<std::vector<double>> rows;
    for (const auto& r : t.rows) rows.push_back({r[x], r[y]});
    return rows;
}

} // namespace

int main(int argc, char* argv[]) {
    return runMain("plotDiagnostics", [&] {
        const CommandLine cl = parseCommandLine(argc, argv, plotDiagnosticsApplication());
        if (!fs::is_directory(cl.caseDir))
            throw InputError(cl.caseDir.string() + ": no such case directory");
        const CsvTable csv = readCsvTable(csvFile(cl));
        const std::size_t time = csv.column("time");
        std::vector<std::string> columns;
        if (cl.has("columns")) {
            columns = words(cl.options["columns"].as<std::string>());
            if (columns.empty())
                throw InputError("-columns: no column named; expected names such as "
                                 "\"kineticEnergy dissipation\"");
        } else {
            for (const auto& c : csv.columns)
                if (c != "time") columns.push_back(c);
        }
        for (const auto& c : columns) csv.column(c); // every name checked before any plot

        std::optional<CsvTable> reference;
        std::size_t referenceColumn = 0;
        if (cl.has("reference")) {
            reference = readColumnFile(cl.options["reference"].as<std::string>());
            const int n = cl.options["referenceColumn"].as<int>();
            if (n < 2 || std::size_t(n) > reference->columns.size())
                throw InputError("-referenceColumn " + std::to_string(n) + ": expected 2 to " +
                                 std::to_string(reference->columns.size()) + " (the columns of " +
                                 reference->file.string() + ")");
            referenceColumn = std::size_t(n - 1);
        }

        GnuplotScript script(900, 600);
        script << "set grid\nset xlabel 'time'\nset key top right\n";
        if (cl.has("logscale")) script << "set logscale y\n";
        if (reference) script.datablock("reference", twoColumns(*reference, 0, referenceColumn));
        const std::string stem = csv.file.stem().string();
        std::vector<fs::path> outputs;
        for (const auto& c : columns) {
            const std::string block = "c" + std::to_string(outputs.size());
            script.datablock(block, twoColumns(csv, time, csv.column(c)));
            outputs.push_back(csv.file.parent_path() / (stem + "_" + c + ".png"));
            script.output(outputs.back());
            script << "set title " + gnuplotQuote(csv.file.string() + ": " + c) +
                          " noenhanced\nset ylabel " + gnuplotQuote(c) + " noenhanced\n";
            std::string plot = "plot ";
            if (reference)
                plot += "$reference using 1:2 with lines lw 2 lc rgb 'gray50' title " +
                        gnuplotQuote("reference: " + reference->file.filename().string() +
                                     " column " + std::to_string(referenceColumn + 1)) +
                        " noenhanced, ";
            plot += "$" + block +
                    " using 1:2 with linespoints pt 7 ps 0.5 lc rgb '#1f77b4' "
                    "title " +
                    gnuplotQuote(c) + " noenhanced\n";
            script << plot;
        }
        script.run();
        for (const auto& p : outputs) std::cout << p.string() << "\n";
        return 0;
    });
}
