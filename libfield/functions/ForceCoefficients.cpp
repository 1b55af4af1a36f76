#include "functions/ForceCoefficients.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/Error.hpp"

namespace fieldkit {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// "x y z", as the dictionaries write a vector.
std::string words(const Vec3& v) {
    std::ostringstream o;
    o << v[0] << ' ' << v[1] << ' ' << v[2];
    return o.str();
}

// The default lift direction: y, or z when the drag is along y, made normal to the drag.
Vec3 defaultLift(const Vec3& drag) {
    const Vec3 e =
        std::abs(drag.normalized().dot(Vec3::UnitY())) > 0.9 ? Vec3::UnitZ() : Vec3::UnitY();
    return (e - e.dot(drag) * drag).normalized();
}

// The rows (time, Cd, Cl) of an earlier coefficients.csv (a restart's, already cut).
void readHistory(const std::filesystem::path& file, std::vector<double>& t, std::vector<double>& cd,
                 std::vector<double>& cl) {
    std::ifstream in(file);
    bool header = false;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') continue;
        if (!header) {
            header = true;
            continue;
        }
        std::istringstream row(line);
        std::string a, b, c;
        std::getline(row, a, ',');
        std::getline(row, b, ',');
        std::getline(row, c, ',');
        t.push_back(std::stod(a));
        cd.push_back(std::stod(b));
        cl.push_back(std::stod(c));
    }
}

} // namespace

std::optional<Shedding> sheddingOf(const std::vector<double>& time, const std::vector<double>& cd,
                                   const std::vector<double>& cl, std::optional<double> window) {
    if (time.size() < 2) return std::nullopt;
    std::size_t first = 0;
    if (window)
        while (first < time.size() && time[first] < time.back() - *window) ++first;
    const std::size_t n = time.size() - first;
    if (n < 2) return std::nullopt;
    double mean = 0, meanCd = 0, lo = cl[first], hi = cl[first];
    for (std::size_t i = first; i < time.size(); ++i) {
        mean += cl[i];
        meanCd += cd[i];
        lo = std::min(lo, cl[i]);
        hi = std::max(hi, cl[i]);
    }
    mean /= double(n);
    meanCd /= double(n);
    // A lift that does not oscillate (round-off around zero) has no frequency.
    const double amplitude = 0.5 * (hi - lo);
    if (!(amplitude > 1e-6 * std::max(1.0, std::abs(meanCd)))) return std::nullopt;
    // An up-crossing counts once the lift has been below −h since the last one (h a tenth of
    // the amplitude), so that noise about zero does not count twice.
    const double h = 0.1 * amplitude;
    std::vector<double> crossings;
    bool armed = false;
    for (std::size_t i = first + 1; i < time.size(); ++i) {
        const double a = cl[i - 1] - mean, b = cl[i] - mean;
        if (a < -h) armed = true;
        if (armed && a < 0 && b >= 0) {
            crossings.push_back(time[i - 1] + (time[i] - time[i - 1]) * (-a / (b - a)));
            armed = false;
        }
    }
    if (crossings.size() < 6) return std::nullopt;
    Shedding s;
    s.periods = int(crossings.size()) - 1;
    s.frequency = double(s.periods) / (crossings.back() - crossings.front());
    s.meanCd = meanCd;
    s.liftAmplitude = amplitude;
    return s;
}

ForceCoefficients::ForceCoefficients(FunctionSpec spec, const ForceReference& defaults, double rho,
                                     const std::filesystem::path& postProcessing,
                                     const Dictionary& d, const parallel::Communicator& comm)
    : FunctionObject(std::move(spec)), comm_(comm) {
    const FunctionSpec& s = this->spec();
    const std::string key = "functions." + s.name + ".";
    std::vector<std::string> sources;
    auto value = [&](const std::optional<double>& given, const std::optional<double>& fallback,
                     const std::string& name, const std::string& from) {
        if (given) return *given;
        if (!fallback)
            throw d.error(key + "type", "forceCoefficients with '" + name + "' in [functions." +
                                            s.name + "] (the solver has no default for it)");
        if (!from.empty()) sources.push_back(name + " " + from);
        return *fallback;
    };
    velocity_ =
        value(s.referenceVelocity, defaults.velocity, "referenceVelocity", defaults.velocitySource);
    area_ = value(s.referenceArea, defaults.area, "referenceArea", defaults.areaSource);
    length_ = value(s.referenceLength, defaults.length, "referenceLength", "");
    if (s.centre)
        centre_ = *s.centre;
    else if (defaults.centre)
        centre_ = *defaults.centre;
    else
        throw d.error(key + "type", "forceCoefficients with 'centre' in [functions." + s.name +
                                        "] (the solver has no default for it)");
    // The solver's direction as it is (forces.csv uses it so), a given one made unit.
    drag_ = s.dragDir ? s.dragDir->normalized() : defaults.dragDir;
    lift_ = s.liftDir ? s.liftDir->normalized() : defaultLift(drag_);
    if (std::abs(lift_.dot(drag_)) > 1e-9)
        throw d.error(key + "liftDir", "a direction normal to dragDir");
    side_ = drag_.cross(lift_);
    rho_ = rho;
    q_ = 0.5 * rho * velocity_ * velocity_;
    for (const auto& src : sources) sources_ += "; " + src;
    if (!comm.isRoot()) return;
    const auto folder = postProcessing / s.name;
    std::ostringstream refs;
    refs << "q = rho U^2 / 2 with rho " << rho << ", U " << velocity_ << "; A " << area_ << "; L "
         << length_ << "; moments about (" << words(centre_) << ")";
    const std::vector<std::string> comments{
        "forceCoefficients " + s.name +
            ": Cd = F.e_d/(q A), Cl = F.e_l/(q A), Cs = F.e_s/(q A), e_s = e_d x e_l; CmRoll = "
            "M.e_d/(q A L), CmPitch = M.e_s/(q A L), CmYaw = M.e_l/(q A L)",
        refs.str()};
    readHistory(folder / "coefficients.csv", time_, cd_, cl_);
    coefficients_ = std::make_unique<io::CsvWriter>(
        folder / "coefficients.csv",
        std::vector<std::string>{"time", "Cd", "Cl", "Cs", "CmRoll", "CmPitch", "CmYaw"}, comments);
    strouhal_ = std::make_unique<io::CsvWriter>(
        folder / "strouhal.csv",
        std::vector<std::string>{"time", "St", "periods", "frequency", "CdMean", "ClAmplitude"},
        std::vector<std::string>{
            "St = f L / U, f from the up-crossings of Cl - mean(Cl) over the window, each "
            "interpolated linearly between its two samples; nan before 5 periods"});
}

void ForceCoefficients::sample(const FunctionState& state) {
    const std::optional<ObstacleLoad> load = state.load ? state.load(centre_) : std::nullopt;
    if (!load) return;
    if (!comm_.isRoot()) return;
    const double qa = q_ * area_, qal = q_ * area_ * length_;
    const Vec3& F = load->force;
    const Vec3& M = load->moment;
    // Cd as lbm3d's forces.csv computes it, 2 F.e / (rho U^2 A), so that the two agree bit for bit.
    const double cd = 2 * F.dot(drag_) / (rho_ * velocity_ * velocity_ * area_);
    const double cl = F.dot(lift_) / qa;
    coefficients_->writeRow({state.time, cd, cl, F.dot(side_) / qa, M.dot(drag_) / qal,
                             M.dot(side_) / qal, M.dot(lift_) / qal});
    time_.push_back(state.time);
    cd_.push_back(cd);
    cl_.push_back(cl);
}

std::optional<Shedding> ForceCoefficients::shedding() const {
    return sheddingOf(time_, cd_, cl_, spec().strouhalWindow);
}

void ForceCoefficients::write(const FunctionState& state, const std::string&,
                              io::FieldFileWriter*) {
    if (!comm_.isRoot()) return;
    const auto s = shedding();
    strouhal_->writeRow({state.time, s ? s->frequency * length_ / velocity_ : nan,
                         s ? double(s->periods) : 0.0, s ? s->frequency : nan, s ? s->meanCd : nan,
                         s ? s->liftAmplitude : nan});
}

void ForceCoefficients::flush() {
    if (coefficients_) coefficients_->flush();
    if (strouhal_) strouhal_->flush();
}

std::string ForceCoefficients::describe() const {
    std::ostringstream o;
    o << "forceCoefficients " << spec().name << ": " << sampleSchedule(spec()) << ", U "
      << velocity_ << ", A " << area_ << ", L " << length_ << ", drag (" << words(drag_)
      << "), lift (" << words(lift_) << "), moments about (" << words(centre_) << ")" << sources_;
    return o.str();
}

std::string ForceCoefficients::closing() const {
    if (!comm_.isRoot()) return {};
    const auto s = shedding();
    std::ostringstream o;
    o << "forceCoefficients " << spec().name << ": ";
    if (!s) {
        o << "St not found (fewer than 5 periods of the lift";
        if (spec().strouhalWindow) o << " in the last " << *spec().strouhalWindow << " time units";
        o << ")";
        if (!cd_.empty()) o << "; last Cd " << cd_.back();
        return o.str();
    }
    o << "St = " << s->frequency * length_ / velocity_ << " (" << s->periods
      << " periods of the lift";
    if (spec().strouhalWindow) o << " in the last " << *spec().strouhalWindow << " time units";
    o << "), mean Cd = " << s->meanCd << ", Cl amplitude " << s->liftAmplitude;
    return o.str();
}

} // namespace fieldkit
