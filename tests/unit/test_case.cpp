// The shared command line and case reading: -case, overrides, unknown and abbreviated options,
// and the checks across keys (application, endTime after startTime, periodic pairs).
#include <gtest/gtest.h>

#include "TempDir.hpp"
#include "applications/Registry.hpp"
#include "case/Case.hpp"
#include "case/CommandLine.hpp"

using namespace fieldkit;
using fieldkit::test::TempDir;
using fieldkit::test::writeText;

namespace {

Application testApp() {
    Application app = caseApplication("pic3d", "test");
    app.options.add_options()("latestTime", "only the latest time");
    return app;
}

CommandLine parse(std::vector<std::string> args) {
    args.insert(args.begin(), "pic3d");
    std::vector<const char*> argv;
    for (auto& a : args) argv.push_back(a.c_str());
    return parseCommandLine(int(argv.size()), argv.data(), testApp());
}

std::string errorOf(std::vector<std::string> args) {
    try {
        parse(std::move(args));
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

void writeCase(const std::filesystem::path& dir, const std::string& control = "",
               const std::string& mesh = "") {
    writeText(dir / "system/controlDict",
              "application = pic3d\nendTime = 1\ndeltaT = 0.1\nwriteInterval = 0.5\n" + control);
    writeText(dir / "system/meshDict", "cells = 8 8 1\nlength = 1 1 0.125\n" + mesh);
}

std::string caseErrorOf(const std::string& control, const std::string& mesh = "",
                        std::vector<std::string> extra = {}) {
    TempDir dir;
    writeCase(dir.path, control, mesh);
    extra.insert(extra.begin(), {"-case", dir.path.string()});
    try {
        auto cl = parse(extra);
        Case c(cl, "pic3d");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(CommandLine, CaseInEveryOpenFoamSpelling) {
    EXPECT_EQ(parse({"-case", "a/b"}).caseDir, "a/b");
    EXPECT_EQ(parse({"--case", "a/b"}).caseDir, "a/b");
    EXPECT_EQ(parse({"--case=a/b"}).caseDir, "a/b");
    EXPECT_EQ(parse({}).caseDir, ".");
    EXPECT_TRUE(parse({"-latestTime"}).has("latestTime"));
}

TEST(CommandLine, OverridesAreGroupedByDictionaryWithDottedSections) {
    auto cl = parse({"--controlDict.endTime=0.5", "--meshDict.boundary.zmax=wall"});
    ASSERT_EQ(cl.overridesOf("controlDict").size(), 1u);
    EXPECT_EQ(cl.overridesOf("controlDict")[0],
              (std::pair<std::string, std::string>{"endTime", "0.5"}));
    EXPECT_EQ(cl.overridesOf("meshDict")[0].first, "boundary.zmax");
    EXPECT_TRUE(cl.overridesOf("physicalProperties").empty());
}

TEST(CommandLine, UnknownAndAbbreviatedOptionsAreErrors) {
    auto unknown = errorOf({"-verbose"});
    EXPECT_NE(unknown.find("unknown option '-verbose'"), std::string::npos) << unknown;
    auto abbreviated = errorOf({"--cas", "x"});
    EXPECT_NE(abbreviated.find("unknown option '--cas'"), std::string::npos) << abbreviated;
    EXPECT_NE(abbreviated.find("did you mean -case"), std::string::npos) << abbreviated;
    auto latest = errorOf({"-latest"});
    EXPECT_NE(latest.find("did you mean -latestTime"), std::string::npos) << latest;
    auto dict = errorOf({"--lbm3dDict.tau=0.6"});
    EXPECT_NE(dict.find("reads no dictionary 'lbm3dDict'"), std::string::npos) << dict;
    auto noValue = errorOf({"--controlDict.endTime"});
    EXPECT_NE(noValue.find("expected --controlDict.endTime=VALUE"), std::string::npos) << noValue;
    auto positional = errorOf({"stray"});
    EXPECT_NE(positional.find("unexpected argument 'stray'"), std::string::npos) << positional;
}

TEST(Case, ReadsGridControlAndDefaults) {
    TempDir dir;
    writeCase(dir.path, "maxCo = 0.5\n",
              "origin = -1 0 0\n[boundary]\nymin = wall\nymax = movingWall\n"
              "[boundary.ymax]\nvelocity = 1 0 0\n");
    auto cl = parse({"-case", dir.path.string(), "--controlDict.endTime=2"});
    Case c(cl, "pic3d");
    EXPECT_EQ(c.control().endTime, 2.0);
    EXPECT_EQ(c.control().maxCo, 0.5);
    EXPECT_EQ(c.grid().cells(), (Index3{8, 8, 1}));
    EXPECT_EQ(c.grid().origin(), Vec3(-1, 0, 0));
    EXPECT_EQ(c.grid().face(ymax).kind, BoundaryKind::movingWall);
    EXPECT_EQ(c.grid().face(ymax).velocity, Vec3(1, 0, 0));
    EXPECT_TRUE(c.grid().periodic(0));
    EXPECT_FALSE(c.grid().periodic(1));
    EXPECT_TRUE(c.grid().periodic(2));
    EXPECT_EQ(c.physics().nu, 0.0); // no physicalProperties: defaults
    EXPECT_EQ(c.name(), dir.path.filename().string());
}

TEST(Case, EndTimeBeforeStartTimeIsAnError) {
    auto e = caseErrorOf("startTime = 2\n");
    EXPECT_NE(e.find("endTime"), std::string::npos) << e;
    EXPECT_NE(e.find("after startTime"), std::string::npos) << e;
}

TEST(Case, ApplicationMismatchSaysWhichSolver) {
    auto e = caseErrorOf("", "", {"--controlDict.application=lbm3d"});
    EXPECT_NE(e.find("set up for lbm3d"), std::string::npos) << e;
}

// A 2D case (one cell along z) with walls on both z faces is a one-cell gap, not a plane.
TEST(Case, WallsOnAnAxisOneCellThickAreAnError) {
    auto e = caseErrorOf("", "[boundary]\nzmin = wall\nzmax = movingWall\n");
    EXPECT_NE(e.find("system/meshDict"), std::string::npos) << e;
    EXPECT_NE(e.find("boundary.zmin"), std::string::npos) << e;
    EXPECT_NE(e.find("one cell thick"), std::string::npos) << e;
    EXPECT_EQ(caseErrorOf("", "[boundary]\nzmin = wall\nzmax = wall\n", {"--meshDict.cells=8 8 2"}),
              "");
}

TEST(Case, UnpairedPeriodicFaceNamesMeshDict) {
    auto e = caseErrorOf("", "[boundary]\nxmin = wall\n");
    EXPECT_NE(e.find("system/meshDict"), std::string::npos) << e;
    EXPECT_NE(e.find(":4: key 'boundary.xmin' = 'wall'"), std::string::npos) << e;
    EXPECT_NE(e.find("xmax"), std::string::npos) << e;
}

TEST(Case, OverrideOfMissingKeyNamesTheDictionary) {
    auto e = caseErrorOf("", "", {"--meshDict.boundary.zmax.speed=1"});
    EXPECT_NE(e.find("--meshDict.boundary.zmax.speed=1"), std::string::npos) << e;
    EXPECT_NE(e.find("has no key"), std::string::npos) << e;
}

TEST(Case, MissingCaseDirectoryIsNamed) {
    try {
        auto cl = parse({"-case", "/nonexistent/fieldkit-case"});
        Case c(cl);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/fieldkit-case"), std::string::npos);
    }
}

TEST(Case, NegativeOrZeroCellsAreErrors) {
    auto e = caseErrorOf("", "", {"--meshDict.cells=0 8 1"});
    EXPECT_NE(e.find("cells"), std::string::npos) << e;
    EXPECT_NE(e.find(">= 1"), std::string::npos) << e;
    auto d = caseErrorOf("", "", {"--controlDict.deltaT=0"});
    EXPECT_NE(d.find("deltaT"), std::string::npos) << d;
}
