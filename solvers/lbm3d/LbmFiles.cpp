#include "LbmFiles.hpp"

#include <cmath>

#include <limits>
#include <optional>
#include <variant>

#include "core/Loop.hpp"
#include "io/FieldFile.hpp"
#include "io/FiniteCheck.hpp"
#include "parallel/Halo.hpp"

namespace fieldkit::lbm3d {

namespace {

std::string latticeName(const Setup& s) {
    return std::string(lbm::latticeInfo(s.lattice.lattice).name);
}
// The attribute "fHolds" of fields.h5 says what dataset f holds: "f_q", or this for FP32
// (the slots' deviations from the rest state, libfield/lbm/Storage.hpp).
const std::string fHoldsDeviations = "f_q - w_q";

std::string precisionName(const Setup& s) {
    return s.lattice.precision == lbm::Precision::float32 ? "float" : "double";
}

// The first value of the slab failing `ok` (NaN: none), combined over the ranks as the smallest
// (largest: `largest`) one, so that every rank names the same value; nullopt when all pass.
template <class T, class Ok>
std::optional<double> firstFailing(const Field<T>& f, Ok ok, const parallel::Communicator& comm,
                                   bool largest) {
    double value = std::numeric_limits<double>::quiet_NaN();
    for (std::int64_t n = 0; n < f.size(); ++n)
        if (!ok(f.data()[n])) {
            value = double(f.data()[n]);
            break;
        }
    if (!comm.anyTrue(!std::isnan(value))) return std::nullopt;
    const double none = largest ? -std::numeric_limits<double>::infinity()
                                : std::numeric_limits<double>::infinity();
    const double mine = std::isnan(value) ? none : value;
    return largest ? comm.max(mine) : comm.min(mine);
}

// A restart must continue the run that wrote the populations.
void checkPopulationsMatch(const io::FieldFileReader& in, const Setup& s) {
    for (const auto& [attribute, expected] :
         {std::pair{std::string("lattice"), latticeName(s)},
          std::pair{std::string("precision"), precisionName(s)}}) {
        const std::string stored =
            in.hasAttribute(attribute) ? in.attribute<std::string>(attribute) : std::string("?");
        if (stored != expected)
            throw InputError(in.path().string() + ": populations 'f' were written with " +
                             attribute + " " + stored + "; expected " + expected +
                             " as system/lbm3dDict says (or start from fields without f)");
    }
}

// ∇u at the fluid nodes (9 components, 3 a + b = ∂u_a/∂x_b, per node spacing): central
// differences between fluid neighbours, one-sided where one neighbour is a solid node or beyond
// a wall, 0 along an axis with neither (or of one node).
Field<double> strainGradient(const lbm::LatticeBoltzmann& lbm, const VectorField& U,
                             const parallel::SlabDecomposition& slabs,
                             const parallel::Communicator& comm) {
    const Grid& g = slabs.localGrid();
    const VectorField u = parallel::withGhosts(U, 1, slabs, comm);
    Field<std::uint8_t> fluid(g, 1, 1, "fluid");
    loopSerial(g.local(), [&](int i, int j, int k) { fluid(i, j, k) = lbm.isFluid(i, j, k); });
    parallel::fillGhosts(fluid, slabs, comm);
    Field<double> grad(g, 9, 0, "gradU");
    parallelFor(g.local(), [&](int i, int j, int k) {
        if (!fluid(i, j, k)) return;
        for (int b = 0; b < 3; ++b) {
            Index3 lo{i, j, k}, hi{i, j, k};
            lo[b] -= 1;
            hi[b] += 1;
            const auto usable = [&](const Index3& n) {
                const bool inside = g.periodic(b) || (n[b] >= 0 && n[b] < g.cells(b));
                return g.cells(b) > 1 && inside && fluid(n[0], n[1], n[2]);
            };
            const bool l = usable(lo), h = usable(hi);
            for (int a = 0; a < 3; ++a) {
                double d = 0;
                if (l && h)
                    d = 0.5 * (u(hi[0], hi[1], hi[2], a) - u(lo[0], lo[1], lo[2], a));
                else if (h)
                    d = u(hi[0], hi[1], hi[2], a) - u(i, j, k, a);
                else if (l)
                    d = u(i, j, k, a) - u(lo[0], lo[1], lo[2], a);
                grad(i, j, k, 3 * a + b) = d;
            }
        }
    });
    return grad;
}

} // namespace

std::filesystem::path fieldsFile(const io::TimeEntry& start) {
    const auto path = start.path / "fields.h5";
    if (!std::filesystem::exists(path))
        throw InputError(path.string() +
                         ": not found; expected the start time's fields (run setFields)");
    return path;
}

Start readStart(const std::filesystem::path& fields, const parallel::SlabDecomposition& slabs,
                const Setup& s, lbm::LatticeBoltzmann& lbm, const parallel::Communicator& comm) {
    const Grid& g = slabs.localGrid();
    const io::FieldFileReader in(fields, g);
    Start start;
    start.time = in.meta().time;
    start.step = in.meta().step;
    if (in.has("f")) {
        checkPopulationsMatch(in, s);
        // Files without the attribute (before FP32 stored deviations) hold f_q.
        const bool deviations =
            in.hasAttribute("fHolds") && in.attribute<std::string>("fHolds") == fHoldsDeviations;
        lbm::PopulationField f = lbm.populations(); // of the lattice's storage precision
        std::visit([&](auto& field) { in.readComponentMajor("f", field); }, f);
        lbm.setPopulations(f, deviations);
        if (comm.anyTrue(!lbm.allFinite()))
            throw InputError(fields.string() + ": dataset 'f' holds a non-finite value");
        start.fromPopulations = true;
        ScalarField rho = makeScalarField(g);
        VectorField U = makeVectorField(g);
        physicalFields(lbm, s.units, rho, U, nullptr);
        start.fastestSpeed = comm.max(parallelMax(g.local(), [&](int i, int j, int k) {
            return std::sqrt(U(i, j, k, 0) * U(i, j, k, 0) + U(i, j, k, 1) * U(i, j, k, 1) +
                             U(i, j, k, 2) * U(i, j, k, 2));
        }));
        return start;
    }
    VectorField U = makeVectorField(g, "U");
    in.read("U", U);
    io::requireFinite(U, fields, "U", comm);
    ScalarField rho = makeScalarField(g, "rho");
    const bool hasRho = in.has("rho"), hasP = in.has("p");
    if (hasRho) {
        in.read("rho", rho);
        io::requireFinite(rho, fields, "rho", comm);
        if (const auto bad = firstFailing(
                rho, [](double v) { return v > 0; }, comm, false))
            throw InputError(fields.string() + ": dataset 'rho' holds " + std::to_string(*bad) +
                             "; expected densities > 0");
        for (std::int64_t n = 0; n < rho.size(); ++n)
            rho.data()[n] = s.units.densityToLattice(rho.data()[n]);
    } else if (hasP) {
        in.read("p", rho);
        io::requireFinite(rho, fields, "p", comm);
        for (std::int64_t n = 0; n < rho.size(); ++n)
            rho.data()[n] = s.units.densityFromPressure(rho.data()[n]);
    }
    start.fastestSpeed = comm.max(parallelMax(g.local(), [&](int i, int j, int k) {
        if (!lbm.isFluid(i, j, k)) return 0.0;
        return std::sqrt(U(i, j, k, 0) * U(i, j, k, 0) + U(i, j, k, 1) * U(i, j, k, 1) +
                         U(i, j, k, 2) * U(i, j, k, 2));
    }));
    for (std::int64_t n = 0; n < U.size(); ++n)
        U.data()[n] = s.units.velocityToLattice(U.data()[n]);
    const ScalarField* density = hasRho || hasP ? &rho : nullptr;
    if (s.consistentStart) {
        const Field<double> gradU = strainGradient(lbm, U, slabs, comm);
        lbm.initialise(density, U, &gradU);
    } else {
        lbm.initialiseEquilibrium(density, U);
    }
    return start;
}

void physicalFields(const lbm::LatticeBoltzmann& lbm, const lbm::Units& units, ScalarField& rho,
                    VectorField& U, Field<double>* stress) {
    lbm.moments(rho, U, stress);
    for (std::int64_t n = 0; n < rho.size(); ++n)
        rho.data()[n] = units.densityToPhysical(rho.data()[n]);
    for (std::int64_t n = 0; n < U.size(); ++n) U.data()[n] = units.velocityToPhysical(U.data()[n]);
    if (stress)
        for (std::int64_t n = 0; n < stress->size(); ++n)
            stress->data()[n] = units.stressToPhysical(stress->data()[n]);
}

void writeTimeFiles(const std::filesystem::path& dir, const io::FileMeta& meta, const Grid& g,
                    const Setup& s, const lbm::LatticeBoltzmann& lbm,
                    const Field<std::uint8_t>* solid, const ScalarField* solidDistance,
                    const parallel::Communicator& comm) {
    ScalarField rho = makeScalarField(g, "rho");
    VectorField U = makeVectorField(g, "U");
    Field<double> stress;
    if (s.writeStress) stress = Field<double>(g, 6, 0, "stress");
    physicalFields(lbm, s.units, rho, U, s.writeStress ? &stress : nullptr);
    io::FieldFileWriter out(dir / "fields.h5", g, meta, comm);
    out.writeAttribute("lattice", latticeName(s));
    out.writeAttribute("precision", precisionName(s));
    out.writeAttribute("fHolds", lbm.storesDeviations() ? fHoldsDeviations : std::string("f_q"));
    out.writeAttribute("tau", s.units.tau());
    out.write("rho", rho);
    out.write("U", U);
    if (s.writeStress) out.write("stress", stress);
    if (solid) out.write("solid", *solid);
    if (solidDistance) out.write("solidDistance", *solidDistance);
    std::visit([&](const auto& field) { out.writeComponentMajor("f", field); }, lbm.populations());
    out.close();
}

} // namespace fieldkit::lbm3d
