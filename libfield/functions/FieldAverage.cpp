#include "functions/FieldAverage.hpp"

#include <sstream>

#include "core/Loop.hpp"
#include "io/FieldFile.hpp"

namespace fieldkit {

namespace {

// The symmetric tensor's components (xx xy xz yy yz zz) as pairs of vector components.
constexpr int pairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};

int prime2Components(int nc) { return nc == 3 ? 6 : nc; }

} // namespace

FieldAverage::FieldAverage(FunctionSpec spec, const FieldLookup& fields,
                           const parallel::SlabDecomposition& slabs,
                           const parallel::Communicator& comm,
                           const std::filesystem::path& startDir, double startTime)
    : FunctionObject(std::move(spec)), lastTime_(startTime) {
    (void)comm;
    const Grid& slab = slabs.localGrid();
    for (const auto& name : this->spec().fields) {
        const int nc = fields(name)->components();
        Average a{name, Field<double>(slab, nc, 0, meanName(name)), std::nullopt};
        if (this->spec().prime2Mean)
            a.prime2Mean.emplace(slab, prime2Components(nc), 0, prime2MeanName(name));
        averages_.push_back(std::move(a));
    }
    // A run continuing an average: the start time holds it (every mean, and its time).
    const auto file = startDir / "fields.h5";
    if (!std::filesystem::exists(file)) return;
    const io::FieldFileReader start(file, slabs.localGrid());
    if (!start.hasAttribute(timeAttribute())) return;
    for (const auto& a : averages_) {
        if (!start.has(a.mean.name())) return;
        if (a.prime2Mean && !start.has(a.prime2Mean->name())) return;
    }
    for (auto& a : averages_) {
        start.read(a.mean.name(), a.mean);
        if (a.prime2Mean) start.read(a.prime2Mean->name(), *a.prime2Mean);
    }
    averagingTime_ = start.attribute<double>(timeAttribute());
    continued_ = true;
}

void FieldAverage::sample(const FunctionState& state) {
    const double span = state.time - lastTime_;
    lastTime_ = state.time;
    if (spec().timeStart && !(state.time > *spec().timeStart)) return; // not begun yet
    if (!(span > 0)) return;                                           // the start's own row
    // Begun between the previous sample and this one: count from timeStart.
    const double delta = spec().timeStart && averagingTime_ == 0
                             ? std::min(span, state.time - *spec().timeStart)
                             : span;
    const double total = averagingTime_ + delta;
    const double alpha = averagingTime_ / total, beta = delta / total;
    averagingTime_ = total;
    for (auto& a : averages_) {
        const auto x = state.fields(a.field)->view();
        auto mean = a.mean.view();
        const int nc = a.mean.components();
        if (!a.prime2Mean) {
            parallelFor(a.mean.interior(), [&](int i, int j, int k) {
                for (int c = 0; c < nc; ++c)
                    mean(i, j, k, c) = alpha * mean(i, j, k, c) + beta * x(i, j, k, c);
            });
            continue;
        }
        auto p2 = a.prime2Mean->view();
        const int n2 = a.prime2Mean->components();
        parallelFor(a.mean.interior(), [&](int i, int j, int k) {
            double old[3] = {}, now[3] = {};
            for (int c = 0; c < nc; ++c) {
                old[c] = mean(i, j, k, c);
                now[c] = alpha * old[c] + beta * x(i, j, k, c);
                mean(i, j, k, c) = now[c];
            }
            for (int t = 0; t < n2; ++t) {
                const int p = nc == 3 ? pairs[t][0] : t, q = nc == 3 ? pairs[t][1] : t;
                p2(i, j, k, t) = alpha * (p2(i, j, k, t) + old[p] * old[q]) +
                                 beta * x(i, j, k, p) * x(i, j, k, q) - now[p] * now[q];
            }
        });
    }
}

void FieldAverage::write(const FunctionState&, const std::string&, io::FieldFileWriter* fields) {
    for (const auto& a : averages_) {
        fields->write(a.mean.name(), a.mean);
        if (a.prime2Mean) fields->write(a.prime2Mean->name(), *a.prime2Mean);
    }
    fields->writeAttribute(timeAttribute(), averagingTime_);
}

std::string FieldAverage::describe() const {
    std::ostringstream o;
    o << "fieldAverage " << spec().name << ":";
    for (const auto& a : averages_)
        o << " " << a.mean.name() << (a.prime2Mean ? " " + a.prime2Mean->name() : "");
    o << " " << sampleSchedule(spec());
    if (spec().timeStart) o << " from time " << *spec().timeStart;
    if (continued_)
        o << ", continued from the start time (averaging time " << averagingTime_ << ")";
    return o.str();
}

} // namespace fieldkit
