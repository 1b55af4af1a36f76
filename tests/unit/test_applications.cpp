// The registry of solvers (applications/Registry.cpp): each solver once, with its dictionary and
// start state; controlDict.application takes exactly the registered names; setFields' start state
// through the registry is the one each solver's case library makes; region keys that only another
// solver reads are warned about.
#include <gtest/gtest.h>

#include <set>

#include "TempDir.hpp"
#include "applications/Registry.hpp"
#include "applications/lbm3d/Lbm3dCase.hpp"
#include "applications/pic3d/Pic3dCase.hpp"
#include "applications/vortex3d/Vortex3dCase.hpp"
#include "core/Error.hpp"
#include "initial/SetFieldsDict.hpp"
#include "spectral/Spectral.hpp"

using namespace fieldkit;
using fieldkit::test::TempDir;
using fieldkit::test::writeText;

namespace {

// A 4³ periodic box set up for `application`, a Taylor-Green start with one region.
CommandLine writeCase(const TempDir& dir, const std::string& application,
                      const std::string& region) {
    writeText(dir.path / "system/controlDict", "application = " + application +
                                                   "\nendTime = 1\ndeltaT = 0.1\n"
                                                   "writeInterval = 1\n");
    writeText(dir.path / "system/meshDict", "cells = 4 4 4\nlength = 1 1 1\n");
    writeText(dir.path / "system/setFieldsDict",
              "[initial]\ntype = taylorGreen3D\n[region.r]\nshape = sphere\ncentre = 0.5 0.5 "
              "0.5\nradius = 0.3\n" +
                  region);
    CommandLine cl;
    cl.caseDir = dir.path;
    cl.applications = applicationNames();
    return cl;
}

bool mentions(const std::vector<std::string>& lines, const std::string& text) {
    for (const auto& l : lines)
        if (l.find(text) != std::string::npos) return true;
    return false;
}

} // namespace

TEST(Registry, ListsEachSolverOnceWithItsDictionaryAndStartState) {
    const auto& list = solverApplications();
    EXPECT_EQ(applicationNames(), (std::vector<std::string>{"pic3d", "lbm3d", "vortex3d"}));
    std::set<std::string> names;
    for (const auto& a : list) {
        EXPECT_TRUE(names.insert(a.name).second) << a.name << " registered twice";
        ASSERT_NE(a.dictionary, nullptr) << a.name;
        EXPECT_EQ(a.dictionary().name(), a.name + "Dict");
        EXPECT_TRUE(bool(a.startState)) << a.name;
    }
}

TEST(Registry, ControlDictApplicationIsOneOfTheRegisteredSolvers) {
    TempDir dir;
    CommandLine cl = writeCase(dir, "icoFoam", "");
    try {
        const Case c(cl);
        FAIL() << "accepted application = icoFoam";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("pic3d | lbm3d | vortex3d"), std::string::npos) << what;
    }
    for (const auto& name : applicationNames()) {
        TempDir d;
        const CommandLine named = writeCase(d, name, "");
        const Case c(named);
        EXPECT_EQ(applicationOf(c).name, name);
    }
}

TEST(Registry, StartStateIsTheSolversOwn) {
    for (const auto& name : applicationNames()) {
        TempDir dir;
        const CommandLine cl = writeCase(
            dir, name, "solid = " + std::string(name == "lbm3d" ? "true" : "false") + "\n");
        const Case c(cl); // the case keeps a pointer to its command line
        const SetFieldsDict dict = readSetFieldsDict(c);
        Spectral spectral(c.grid(), FftPlanner::estimate);
        const StartState s = applicationOf(c).startState(c, dict.spec, &spectral);
        const StartState direct =
            name == "pic3d" ? pic3dStartState(dict.spec, c.grid(), 1, ParticleSeeding{}, &spectral)
            : name == "lbm3d" ? lbm3dStartState(dict.spec, c.grid(), 1, &spectral)
                              : vortex3dStartState(dict.spec, c.grid(), 1, &spectral);
        EXPECT_EQ(bool(s.omega), name == "vortex3d") << name;
        EXPECT_EQ(bool(s.solid), name == "lbm3d") << name;
        EXPECT_EQ(bool(s.particles), name != "lbm3d") << name;
        EXPECT_EQ(s.particlesAreTheFluid, name == "pic3d") << name;
        for (std::int64_t n = 0; n < s.U.size(); ++n) ASSERT_EQ(s.U.data()[n], direct.U.data()[n]);
        if (s.particles) {
            ASSERT_EQ(s.particles->size(), direct.particles->size()) << name;
            for (std::size_t n = 0; n < s.particles->size(); ++n)
                ASSERT_EQ(s.particles->velocity(n), direct.particles->velocity(n)) << name;
        }
    }
}

TEST(Registry, WarnsAboutRegionKeysOnlyAnotherSolverReads) {
    SetFieldsSpec spec;
    Region r;
    r.name = "r";
    r.solid = true;
    r.seedParticles = false;
    spec.regions = {r};
    const auto pic = regionWarnings(describePic3d(), spec);
    EXPECT_FALSE(mentions(pic, "solid is for")); // pic3d's obstacles
    EXPECT_FALSE(mentions(pic, "seedParticles is for"));
    const auto lbm = regionWarnings(describeLbm3d(), spec);
    EXPECT_TRUE(mentions(lbm, "[region.r] seedParticles is for pic3d; ignored for lbm3d"));
    EXPECT_FALSE(mentions(lbm, "solid is for"));
    const auto vortex = regionWarnings(describeVortex3d(), spec);
    EXPECT_EQ(vortex.size(), 2u);
    EXPECT_TRUE(mentions(vortex, "[region.r] solid is for pic3d and lbm3d; ignored for vortex3d"));
    spec.regions = {Region{}};
    spec.regions[0].name = "empty";
    EXPECT_TRUE(mentions(regionWarnings(describeLbm3d(), spec),
                         "[region.empty] sets neither U, solid nor seedParticles"));
}
