#include "initial/SetFieldsDict.hpp"

#include "initial/SurfaceMesh.hpp"

#include <algorithm>
#include <map>

namespace fieldkit {

namespace {

const std::vector<std::string> typeNames{"uniform",       "taylorGreen2D",   "taylorGreen3D",
                                         "abc",           "shearLayer",      "vortexRing",
                                         "rigidRotation", "randomSolenoidal"};

// The [initial] keys each type reads (besides type and seedParticles).
const std::map<std::string, std::vector<std::string>> keysOfType{
    {"uniform", {"velocity"}},
    {"taylorGreen2D", {"U0", "velocity"}},
    {"taylorGreen3D", {"U0"}},
    {"abc", {"A", "B", "C", "k"}},
    {"shearLayer", {"U0", "thickness", "perturbation", "mode"}},
    {"vortexRing", {}},
    {"rigidRotation", {"angularVelocity", "centre"}},
    {"randomSolenoidal", {"k0", "energy", "seed"}},
};

const std::map<std::string, std::vector<std::string>> keysOfShape{
    {"box", {"min", "max"}},
    {"sphere", {"centre", "radius"}},
    {"cylinder", {"centre", "axis", "radius", "length"}},
    {"stl", {"file", "scale", "translate", "rotate"}},
};
const std::vector<std::string> shapeKeys{"min",    "max",  "centre", "radius",    "axis",
                                         "length", "file", "scale",  "translate", "rotate"};
// Keys a shape may leave out.
bool optionalShapeKey(const std::string& key) {
    return key == "length" || key == "scale" || key == "translate" || key == "rotate";
}

std::string joined(const std::vector<std::string>& words) {
    std::string out;
    for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
    return out.empty() ? "none" : out;
}

bool startsWith(const std::string& s, const std::string& prefix) {
    return s.size() > prefix.size() && s.compare(0, prefix.size(), prefix) == 0;
}

Vec3 unitAxis(const Dictionary& d, const std::string& key) {
    const Vec3 axis = d.get<Vec3>(key);
    if (!(axis.norm() > 0)) throw d.error(key, "a non-zero direction");
    return axis.normalized();
}

InitialCondition readInitial(const Dictionary& d, const Grid& grid) {
    InitialCondition ic;
    const std::string type = d.get<std::string>("initial.type");
    ic.type = *initialTypeFromName(type);
    const auto& own = keysOfType.at(type);
    for (const auto& [other, keys] : keysOfType)
        for (const auto& key : keys)
            if (d.isSet("initial." + key) && std::find(own.begin(), own.end(), key) == own.end())
                throw d.error("initial." + key, "only the keys of type = " + type + ": " +
                                                    joined(own) + " (" + key + " is for " + other +
                                                    ")");
    ic.velocity = d.get<Vec3>("initial.velocity");
    ic.U0 = d.get<double>("initial.U0");
    ic.A = d.get<double>("initial.A");
    ic.B = d.get<double>("initial.B");
    ic.C = d.get<double>("initial.C");
    ic.k = d.get<int>("initial.k");
    ic.thickness = d.get<double>("initial.thickness");
    ic.perturbation = d.get<double>("initial.perturbation");
    ic.mode = d.get<int>("initial.mode");
    ic.angularVelocity = d.get<Vec3>("initial.angularVelocity");
    ic.centre = d.find<Vec3>("initial.centre").value_or(grid.centre());
    ic.k0 = d.get<double>("initial.k0");
    ic.energy = d.get<double>("initial.energy");
    ic.seed = std::uint64_t(d.get<int>("initial.seed"));
    return ic;
}

VortexRingSpec readRing(const Dictionary& d, const std::string& name, const Grid& grid,
                        std::vector<std::string>& warnings) {
    const std::string s = "ring." + name + ".";
    VortexRingSpec r;
    r.radius = d.find<double>(s + "radius").value_or(grid.length().minCoeff() / 8);
    r.delta = d.find<double>(s + "delta").value_or(r.radius / 4);
    r.circulation = d.get<double>(s + "circulation");
    r.centre = d.find<Vec3>(s + "centre").value_or(grid.centre());
    r.axis = unitAxis(d, s + "axis");
    if (!(r.delta < r.radius))
        throw d.error(
            d.isSet(s + "delta") ? s + "delta" : s + "radius",
            "a core delta smaller than the radius (delta = " + detail::defaultText(r.delta) +
                ", radius = " + detail::defaultText(r.radius) + ")");
    if (r.delta < 2 * grid.spacing().maxCoeff())
        warnings.push_back("[ring." + name + "] delta = " + detail::defaultText(r.delta) +
                           " is under 2 cells: the Gaussian core is not resolved");
    if (2 * r.radius + 4 * r.delta > grid.length().minCoeff())
        warnings.push_back("[ring." + name +
                           "] does not fit in the box with its core: its periodic images overlap");
    return r;
}

// Whether any cell centre of the grid is inside the region (a cell is inside when its centre is).
bool marksACell(const Region& r, const Grid& g) {
    const Box all = g.global();
    for (int k = all.lo[2]; k <= all.hi[2]; ++k)
        for (int j = all.lo[1]; j <= all.hi[1]; ++j)
            for (int i = all.lo[0]; i <= all.hi[0]; ++i)
                if (r.contains(g.cellCentre(i, j, k))) return true;
    return false;
}

Region readRegion(const Dictionary& d, const std::string& name,
                  const std::filesystem::path& caseDir) {
    const std::string s = "region." + name + ".";
    Region r;
    r.name = name;
    const std::string shape = d.get<std::string>(s + "shape");
    r.shape = shape == "box"        ? RegionShape::box
              : shape == "sphere"   ? RegionShape::sphere
              : shape == "cylinder" ? RegionShape::cylinder
                                    : RegionShape::stl;
    const auto& own = keysOfShape.at(shape);
    for (const auto& key : shapeKeys) {
        const bool mine = std::find(own.begin(), own.end(), key) != own.end();
        if (d.isSet(s + key) && !mine)
            throw d.error(s + key, "only the keys of shape = " + shape + ": " + joined(own));
        if (!d.isSet(s + key) && mine && !optionalShapeKey(key))
            throw d.error(s + "shape", "the key '" + key + "' in [region." + name +
                                           "] as well (shape = " + shape + " needs " + joined(own) +
                                           ")");
    }
    if (r.shape == RegionShape::stl) {
        SurfaceMesh::Placement placement;
        placement.scale = d.get<double>(s + "scale");
        placement.translate = d.get<Vec3>(s + "translate");
        placement.rotateDegrees = d.get<Vec3>(s + "rotate");
        std::filesystem::path file = d.get<std::string>(s + "file");
        if (file.is_relative()) file = caseDir / file;
        try {
            r.surface = SurfaceMesh::read(file, placement);
        } catch (const std::invalid_argument& e) {
            throw d.error(s + "file", std::string("a closed surface in an STL file: ") + e.what());
        }
    } else if (r.shape == RegionShape::box) {
        r.min = d.get<Vec3>(s + "min");
        r.max = d.get<Vec3>(s + "max");
        if (!(r.min.array() <= r.max.array()).all())
            throw d.error(s + "max", "a corner no lower than min on every axis");
    } else {
        r.centre = d.get<Vec3>(s + "centre");
        r.radius = d.get<double>(s + "radius");
    }
    if (r.shape == RegionShape::cylinder) {
        r.axis = unitAxis(d, s + "axis");
        r.length = d.find<double>(s + "length");
    }
    r.U = d.find<Vec3>(s + "U");
    r.solid = d.find<bool>(s + "solid");
    r.seedParticles = d.find<bool>(s + "seedParticles");
    return r;
}

} // namespace

DictionarySchema setFieldsDictSchema(const std::vector<std::string>& rings,
                                     const std::vector<std::string>& regions) {
    DictionarySchema s("setFieldsDict", "system/setFieldsDict",
                       "the start state (see the setFields usage above)");
    s.choice("initial.type", typeNames, "", "the initial condition (METHODS 7)");
    s.optional<Vec3>("initial.velocity", Vec3::Zero(),
                     "uniform: the velocity; taylorGreen2D: a uniform velocity added (the vortex "
                     "translating with it)");
    s.optional<double>("initial.U0", 1.0, "taylorGreen2D/3D, shearLayer: the amplitude");
    s.optional<double>("initial.A", 1.0, "abc: coefficient of sin kz, cos kz");
    s.optional<double>("initial.B", 1.0, "abc: coefficient of sin kx, cos kx");
    s.optional<double>("initial.C", 1.0, "abc: coefficient of sin ky, cos ky");
    s.optional<int>("initial.k", 1, "abc: mode number, wavenumber 2 pi k / L", atLeast(1));
    s.optional<double>("initial.thickness", 1.0 / 30,
                       "shearLayer: tanh width as a fraction of the box height", positive());
    s.optional<double>("initial.perturbation", 0.05,
                       "shearLayer: cross-flow amplitude relative to U0");
    s.optional<int>("initial.mode", 1, "shearLayer: cross-flow mode number along x", atLeast(0));
    s.optional<Vec3>("initial.angularVelocity", Vec3::UnitZ(), "rigidRotation: Omega");
    s.optionalNoDefault<Vec3>("initial.centre", "rigidRotation: the centre (default: box centre)");
    s.optional<double>("initial.k0", 4.0,
                       "randomSolenoidal: peak of E(k) in units of 2 pi / L (largest edge)",
                       positive());
    s.optional<double>("initial.energy", 0.5, "randomSolenoidal: kinetic energy 1/2 <|u|^2>",
                       positive());
    s.optional<int>("initial.seed", 1, "randomSolenoidal: random seed", atLeast(0));
    s.optional<bool>("initial.seedParticles", true,
                     "particle solvers: seed particles everywhere unless a region says otherwise");
    for (const auto& name : rings) {
        const std::string r = "ring." + name + ".";
        s.optionalNoDefault<double>(r + "radius", "ring radius R (default: smallest edge / 8)",
                                    positive());
        s.optionalNoDefault<double>(
            r + "delta", "Gaussian core omega = G/(pi delta^2) exp(-r^2/delta^2) (default: R/4)",
            positive());
        s.optional<double>(r + "circulation", 1.0, "circulation Gamma");
        s.optionalNoDefault<Vec3>(r + "centre", "ring centre (default: box centre)");
        s.optional<Vec3>(r + "axis", Vec3::UnitZ(), "ring normal; it moves along it for Gamma > 0");
    }
    for (const auto& name : regions) {
        const std::string r = "region." + name + ".";
        s.choice(r + "shape", {"box", "sphere", "cylinder", "stl"}, "", "the region's shape");
        s.optionalNoDefault<Vec3>(r + "min", "box: lower corner");
        s.optionalNoDefault<Vec3>(r + "max", "box: upper corner");
        s.optionalNoDefault<Vec3>(r + "centre", "sphere, cylinder: centre (cylinder: mid-point)");
        s.optionalNoDefault<double>(r + "radius", "sphere, cylinder: radius", positive());
        s.optionalNoDefault<Vec3>(r + "axis", "cylinder: axis direction");
        s.optionalNoDefault<double>(r + "length", "cylinder: length (infinite when absent)",
                                    positive());
        s.optionalNoDefault<std::string>(
            r + "file", "stl: the surface (ASCII or binary STL, closed), relative to the case");
        s.optional<double>(r + "scale", 1.0, "stl: factor on the file's coordinates (first)",
                           positive());
        s.optional<Vec3>(r + "rotate", Vec3::Zero(),
                         "stl: rotations about x, y, z in degrees, in that order (second)");
        s.optional<Vec3>(r + "translate", Vec3::Zero(), "stl: shift (last)");
        s.optionalNoDefault<Vec3>(r + "U", "velocity inside the region");
        s.optionalNoDefault<bool>(r + "solid",
                                  "obstacle cells inside the region (solvers with obstacles)");
        s.optionalNoDefault<bool>(r + "seedParticles",
                                  "particle solvers: seed particles inside the region");
    }
    return s;
}

SetFieldsDict readSetFieldsDict(const Case& c) {
    const std::filesystem::path file = c.dir() / "system" / "setFieldsDict";
    std::vector<std::string> rings, regions;
    for (const auto& section : Dictionary::sectionNames(file)) {
        if (startsWith(section, "ring.")) rings.push_back(section.substr(5));
        if (startsWith(section, "region.")) regions.push_back(section.substr(7));
    }
    const Dictionary d = c.read(setFieldsDictSchema(rings, regions));
    const Grid& grid = c.grid();

    SetFieldsDict out;
    out.file = d.file();
    SetFieldsSpec& spec = out.spec;
    spec.initial = readInitial(d, grid);
    spec.seedParticles = d.get<bool>("initial.seedParticles");
    const std::string type = d.get<std::string>("initial.type");
    if (type == "vortexRing" && rings.empty())
        throw d.error("initial.type", "at least one [ring.NAME] section with type = vortexRing");
    if (type != "vortexRing" && !rings.empty())
        throw d.error("initial.type", "vortexRing, as the file has [ring." + rings.front() +
                                          "] (or remove the ring sections)");
    for (const auto& name : rings)
        spec.initial.rings.push_back(readRing(d, name, grid, out.warnings));
    for (const auto& name : regions) {
        spec.regions.push_back(readRegion(d, name, c.dir()));
        if (!marksACell(spec.regions.back(), grid))
            throw d.error("region." + name + ".shape",
                          "a region containing at least one cell centre: [region." + name +
                              "] marks no cell (it lies outside the box, or between the cell "
                              "centres: smaller than a cell)");
    }

    if (auto need = boxRequirement(spec.initial.type, grid)) {
        if (spec.initial.type == InitialType::vortexRing ||
            spec.initial.type == InitialType::randomSolenoidal)
            throw d.error("initial.type", *need + " in system/meshDict");
        throw c.meshDict().error("length", *need + " for setFieldsDict type = " + type);
    }
    return out;
}

} // namespace fieldkit
