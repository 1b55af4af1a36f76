#include "functions/SampledFields.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "output/Gnuplot.hpp"

namespace fieldkit {

namespace {

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
}

std::string point(const Vec3& x) {
    std::ostringstream o;
    o << '(' << number(x[0]) << ' ' << number(x[1]) << ' ' << number(x[2]) << ')';
    return o.str();
}

const Field<double>& lookUp(const FunctionState& state, const FunctionSpec& spec,
                            const std::string& name) {
    const Field<double>* f = state.fields(name);
    if (!f)
        throw std::logic_error("function object " + spec.name + ": no field " + name +
                               " (checked at the start)");
    return *f;
}

std::vector<Vec3> linePoints(const FunctionSpec& s) {
    std::vector<Vec3> points;
    for (int n = 0; n < s.nPoints; ++n)
        points.push_back(s.start + (s.end - s.start) * (double(n) / double(s.nPoints - 1)));
    return points;
}

} // namespace

std::vector<std::string> componentColumns(const std::string& field, int nc,
                                          const std::string& suffix) {
    static const char* xyz[] = {"x", "y", "z"};
    std::vector<std::string> out;
    for (int c = 0; c < nc; ++c)
        out.push_back(nc == 1   ? field + suffix
                      : nc == 3 ? field + "_" + xyz[c] + suffix
                                : field + "_" + std::to_string(c) + suffix);
    return out;
}

Probes::Probes(FunctionSpec spec, const Grid& grid, const std::filesystem::path& postProcessing,
               const FieldLookup& fields, const parallel::SlabDecomposition& slabs,
               const parallel::Communicator& comm, bool offline)
    : FunctionObject(std::move(spec)), sampler_(grid, this->spec().points), slabs_(&slabs),
      comm_(comm), offline_(offline) {
    if (!comm.isRoot()) return;
    const auto& s = this->spec();
    for (const auto& name : s.fields) {
        Series& out = series_[name];
        out.file = postProcessing / s.name / (name + ".csv");
        const int nc = fields(name)->components();
        out.columns = {"time"};
        for (std::size_t n = 0; n < s.points.size(); ++n)
            for (auto& c : componentColumns(name, nc, std::string("_") += std::to_string(n)))
                out.columns.push_back(c);
        out.comments = {"probes " + s.name + ": " + name +
                        " interpolated trilinearly between the cell centres (held constant "
                        "between a non-periodic face and the centres next to it)"};
        for (std::size_t n = 0; n < s.points.size(); ++n)
            out.comments.push_back("point " + std::to_string(n) + " " + point(s.points[n]));
        if (!offline)
            out.writer = std::make_unique<io::CsvWriter>(out.file, out.columns, out.comments);
    }
}

void Probes::sample(const FunctionState& state) {
    for (const auto& name : spec().fields) {
        const std::vector<double> values =
            sampler_.sample(lookUp(state, spec(), name), *slabs_, comm_);
        if (!comm_.isRoot()) continue;
        std::vector<double> row{state.time};
        row.insert(row.end(), values.begin(), values.end());
        Series& out = series_.at(name);
        if (out.writer)
            out.writer->writeRow(row);
        else
            out.rows.push_back(std::move(row));
    }
}

void Probes::flush() {
    for (auto& [name, out] : series_) {
        if (out.writer) out.writer->flush();
        if (offline_ && !out.rows.empty()) {
            io::mergeCsvRows(out.file, out.columns, out.comments, out.rows);
            out.rows.clear();
        }
    }
}

std::string Probes::describe() const {
    std::ostringstream o;
    o << "probes " << spec().name << ": " << spec().points.size() << " points, "
      << sampleSchedule(spec()) << ", into postProcessing/" << spec().name << "/";
    return o.str();
}

std::vector<std::pair<double, double>> readReferenceCurve(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw InputError(file.string() + ": cannot open (expected a reference curve)");
    std::vector<std::pair<double, double>> curve;
    int lineNumber = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
        std::istringstream row(line);
        double x = 0, y = 0;
        if (!(row >> x >> y))
            throw InputError(file.string() + ":" + std::to_string(lineNumber) +
                             ": expected two numbers (the position along the line as a fraction "
                             "of its length, the value), found '" +
                             line + "'");
        curve.emplace_back(x, y);
    }
    if (curve.empty()) throw InputError(file.string() + ": no values (expected a reference curve)");
    return curve;
}

Lines::Lines(FunctionSpec spec, const Grid& grid, const std::filesystem::path& postProcessing,
             const parallel::SlabDecomposition& slabs, const parallel::Communicator& comm)
    : FunctionObject(std::move(spec)), sampler_(grid, linePoints(this->spec())),
      folder_(postProcessing / this->spec().name), slabs_(&slabs), comm_(comm) {
    if (this->spec().reference) reference_ = readReferenceCurve(*this->spec().reference);
}

void Lines::plot(const std::string& field, int nc, const std::vector<double>& values,
                 const std::filesystem::path& png, const std::string& timeName) const {
    const auto& s = spec();
    const auto& points = sampler_.points();
    const double length = (s.end - s.start).norm();
    std::vector<std::vector<double>> rows;
    for (std::size_t n = 0; n < points.size(); ++n) {
        std::vector<double> row{(points[n] - s.start).norm()};
        for (int c = 0; c < nc; ++c) row.push_back(values[n * std::size_t(nc) + std::size_t(c)]);
        rows.push_back(std::move(row));
    }
    GnuplotScript script(900, 600);
    script << "set grid\nset key top left box opaque\nset xlabel 'distance along the line'\n";
    script.datablock("line", rows);
    const bool withReference = !reference_.empty() && field == s.fields.front();
    if (withReference) {
        std::vector<std::vector<double>> ref;
        for (const auto& [x, y] : reference_) ref.push_back({x * length, y});
        script.datablock("reference", ref);
    }
    script.output(png);
    script << "set title " + gnuplotQuote(s.name + ": " + field + " at time " + timeName) +
                  " noenhanced\nset ylabel " + gnuplotQuote(field) + " noenhanced\n";
    const auto names = componentColumns(field, nc, "");
    std::string plot = "plot ";
    for (int c = 0; c < nc; ++c)
        plot += std::string(c ? ", " : "") + "$line using 1:" + std::to_string(c + 2) +
                " with linespoints pt 7 ps 0.4 title " + gnuplotQuote(names[std::size_t(c)]) +
                " noenhanced";
    if (withReference)
        plot += ", $reference using 1:2 with points pt 6 ps 1.2 lc rgb 'black' title " +
                gnuplotQuote("reference: " + s.reference->filename().string()) + " noenhanced";
    script << plot + "\n";
    script.run();
}

void Lines::write(const FunctionState& state, const std::string& timeName, io::FieldFileWriter*) {
    const auto& s = spec();
    const auto& points = sampler_.points();
    for (const auto& name : s.fields) {
        const Field<double>& f = lookUp(state, s, name);
        const std::vector<double> values = sampler_.sample(f, *slabs_, comm_);
        if (!comm_.isRoot()) continue;
        const int nc = f.components();
        std::ostringstream o;
        o << "# lines " << s.name << ": " << name << " at " << s.nPoints << " points from "
          << point(s.start) << " to " << point(s.end) << ", time " << number(state.time)
          << " (step " << state.step << "), trilinear between the cell centres\n";
        o << "distance,x,y,z";
        for (const auto& c : componentColumns(name, nc, "")) o << "," << c;
        o << "\n";
        for (std::size_t n = 0; n < points.size(); ++n) {
            o << number((points[n] - s.start).norm());
            for (int a = 0; a < 3; ++a) o << "," << number(points[n][a]);
            for (int c = 0; c < nc; ++c) o << "," << number(values[n * std::size_t(nc) + c]);
            o << "\n";
        }
        std::filesystem::create_directories(folder_ / timeName);
        io::atomicWriteFile(folder_ / timeName / (name + ".csv"), o.str());
        plot(name, nc, values, folder_ / timeName / (name + ".png"), timeName);
    }
}

std::string Lines::describe() const {
    return "lines " + spec().name + ": " + std::to_string(spec().nPoints) + " points from " +
           point(spec().start) + " to " + point(spec().end) +
           " at each write, into postProcessing/" + spec().name + "/<time>/";
}

} // namespace fieldkit
