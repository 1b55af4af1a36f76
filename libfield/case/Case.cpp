#include "case/Case.hpp"

#include <stdexcept>

namespace fieldkit {

DictionarySchema controlDictSchema(const std::vector<std::string>& applications) {
    if (applications.empty())
        throw std::logic_error("controlDictSchema: no solvers (applications/Registry.hpp)");
    DictionarySchema s("controlDict", "system/controlDict", "time control");
    s.choice("application", applications, "", "the solver the case is set up for");
    s.choice("startFrom", {"startTime", "latestTime"}, "startTime", "where a run starts");
    s.optional<double>("startTime", 0.0, "the start time (its directory holds the initial state)");
    s.required<double>("endTime", "the time the run stops");
    s.required<double>("deltaT", "the time step, or with maxCo the largest step allowed",
                       positive());
    s.required<double>("writeInterval", "simulated time between writes", positive());
    s.optionalNoDefault<double>("maxCo", "adaptive time step: the largest Courant number",
                                inRange(0, 1));
    s.optional<int>("timePrecision", 6, "significant digits of time directory names", atLeast(1));
    s.optional<double>("progressInterval", 30.0,
                       "wall-clock seconds between the log's progress lines (step, time, "
                       "seconds per step, time left) when stdout is not a terminal",
                       positive());
    s.choice("fftwPlanner", {"measure", "estimate"}, "measure",
             "FFTW planning (estimate is fast to plan, for tests)");
    return s;
}

DictionarySchema meshDictSchema() {
    DictionarySchema s("meshDict", "system/meshDict", "the uniform grid and its boundaries");
    s.required<Index3>("cells", "cell counts nx ny nz (cells = N N 1 is 2D)", allAtLeast(1));
    s.optional<Vec3>("origin", Vec3::Zero(), "the lower corner of the box");
    s.required<Vec3>("length", "the box's edge lengths", allPositive());
    for (const char* face : faceNames)
        s.choice(std::string("boundary.") + face,
                 {"periodic", "wall", "movingWall", "inlet", "outlet"}, "periodic",
                 std::string("boundary kind of face ") + face);
    for (const char* face : faceNames) {
        const std::string sec = std::string("boundary.") + face;
        s.optional<Vec3>(sec + ".velocity", Vec3::Zero(), "velocity of a movingWall or inlet face");
        s.optional<double>(sec + ".pressure", 0.0, "pressure of an outlet face");
    }
    return s;
}

DictionarySchema physicalPropertiesSchema() {
    DictionarySchema s("physicalProperties", "constant/physicalProperties", "the fluid");
    s.optional<double>("nu", 0.0, "kinematic viscosity (0: inviscid)", nonNegative());
    s.optional<double>("rho", 1.0, "density", positive());
    s.optional<Vec3>("g", Vec3::Zero(), "body acceleration");
    return s;
}

namespace {

BoundaryKind boundaryKind(const std::string& word) {
    if (word == "wall") return BoundaryKind::wall;
    if (word == "movingWall") return BoundaryKind::movingWall;
    if (word == "inlet") return BoundaryKind::inlet;
    if (word == "outlet") return BoundaryKind::outlet;
    return BoundaryKind::periodic;
}

} // namespace

Case::Case(const CommandLine& commandLine, const std::string& application)
    : commandLine_(&commandLine), dir_(commandLine.caseDir) {
    if (!std::filesystem::is_directory(dir_))
        throw InputError(dir_.string() +
                         ": no such case directory; expected a directory with system/controlDict");
    const std::vector<std::string> functionSections =
        functionNames(dir_ / "system" / "controlDict");
    DictionarySchema control = controlDictSchema(commandLine.applications);
    addFunctionKeys(control, functionSections);
    controlDict_ = read(control);
    meshDict_ = read(meshDictSchema());
    const Dictionary physical = read(physicalPropertiesSchema(), true);

    ControlSettings& c = control_;
    c.application = controlDict_.get<std::string>("application");
    c.startFromLatest = controlDict_.get<std::string>("startFrom") == "latestTime";
    c.startTime = controlDict_.get<double>("startTime");
    c.endTime = controlDict_.get<double>("endTime");
    c.deltaT = controlDict_.get<double>("deltaT");
    c.writeInterval = controlDict_.get<double>("writeInterval");
    c.maxCo = controlDict_.find<double>("maxCo");
    c.timePrecision = controlDict_.get<int>("timePrecision");
    c.fftwPlanner = controlDict_.get<std::string>("fftwPlanner");
    c.progressInterval = controlDict_.get<double>("progressInterval");
    if (!(c.endTime > c.startTime))
        throw controlDict_.error("endTime",
                                 "a time after startTime = " + detail::defaultText(c.startTime));
    if (!application.empty() && c.application != application)
        throw controlDict_.error("application",
                                 "'" + application + "': this case is set up for " + c.application +
                                     "; run " + c.application +
                                     " or pass --controlDict.application=" + application);

    std::array<FaceCondition, 6> faces{};
    for (int f = 0; f < 6; ++f) {
        const std::string key = std::string("boundary.") + faceNames[f];
        faces[f].kind = boundaryKind(meshDict_.get<std::string>(key));
        faces[f].velocity = meshDict_.get<Vec3>(key + ".velocity");
        faces[f].pressure = meshDict_.get<double>(key + ".pressure");
    }
    for (int a = 0; a < 3; ++a) {
        const bool lower = faces[2 * a].kind == BoundaryKind::periodic;
        const bool upper = faces[2 * a + 1].kind == BoundaryKind::periodic;
        if (lower != upper)
            throw meshDict_.error(std::string("boundary.") + faceNames[lower ? 2 * a + 1 : 2 * a],
                                  std::string("periodic, as its opposite face ") +
                                      faceNames[lower ? 2 * a : 2 * a + 1] +
                                      " is (periodic faces come in pairs), or a non-periodic " +
                                      faceNames[lower ? 2 * a : 2 * a + 1]);
    }
    // One cell thick is a 2D case: walls on both faces would confine the flow to a one-cell gap
    // (lbm3d bounces every z-moving population there) instead of leaving the axis out.
    const Index3 cells = meshDict_.get<Index3>("cells");
    for (int a = 0; a < 3; ++a)
        if (cells[a] == 1 && faces[2 * a].kind != BoundaryKind::periodic)
            throw meshDict_.error(std::string("boundary.") + faceNames[2 * a],
                                  std::string("periodic on an axis one cell thick (a 2D case); "
                                              "walls on both faces of it leave a one-cell gap, "
                                              "not a plane: give the axis more cells, or "
                                              "periodic faces"));
    grid_ = Grid(cells, meshDict_.get<Vec3>("origin"), meshDict_.get<Vec3>("length"), faces);

    functions_ = readFunctionSpecs(controlDict_, functionSections, dir_, grid_);

    physics_.nu = physical.get<double>("nu");
    physics_.rho = physical.get<double>("rho");
    physics_.g = physical.get<Vec3>("g");
}

std::string Case::name() const {
    auto abs = std::filesystem::absolute(dir_).lexically_normal();
    if (abs.filename().empty()) abs = abs.parent_path();
    return abs.filename().string();
}

std::filesystem::path Case::fftwWisdomFile() const {
    std::filesystem::create_directories(dir_ / "constant");
    return dir_ / "constant" / "fftwWisdom";
}

Dictionary Case::read(const DictionarySchema& schema, bool allowMissing) const {
    return Dictionary::read(dir_, schema, commandLine_->overridesOf(schema.name()), allowMissing);
}

} // namespace fieldkit
