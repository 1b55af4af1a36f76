// Dictionary reading: every error names the file, the key (and line, value) and what was
// expected; vector values; defaults; command-line overrides win over the file.
#include <gtest/gtest.h>

#include "TempDir.hpp"
#include "case/Dictionary.hpp"

using namespace fieldkit;
using fieldkit::test::TempDir;
using fieldkit::test::writeText;

namespace {

DictionarySchema controlSchema() {
    DictionarySchema s("controlDict", "system/controlDict");
    s.choice("application", {"pic3d", "lbm3d", "vortex3d"}, "", "the solver");
    s.required<double>("endTime", "end time", nonNegative());
    s.optional<double>("deltaT", 0.1, "time step", positive());
    s.optional<int>("timePrecision", 6, "digits", atLeast(1));
    s.optionalNoDefault<double>("maxCo", "Courant limit", inRange(0, 1));
    s.optional<Index3>("cells", Index3{8, 8, 8}, "cells", allAtLeast(1));
    s.optional<Vec3>("boundary.zmax.velocity", Vec3::Zero(), "lid velocity");
    s.choice("boundary.zmax.kind", {"wall", "periodic"}, "periodic", "face kind");
    s.optional<bool>("writeStress", false, "a switch");
    return s;
}

// Reads text as system/controlDict and returns the error message ("" if it reads).
std::string errorOf(const std::string& text, const Overrides& o = {}) {
    TempDir dir;
    writeText(dir.path / "system/controlDict", text);
    try {
        Dictionary::read(dir.path, controlSchema(), o);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

void expectMentions(const std::string& message, std::initializer_list<const char*> words) {
    EXPECT_FALSE(message.empty());
    for (const char* w : words)
        EXPECT_NE(message.find(w), std::string::npos) << message << "\n  lacks: " << w;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
}

} // namespace

TEST(Dictionary, ReadsValuesVectorsSectionsAndDefaults) {
    TempDir dir;
    writeText(dir.path / "system/controlDict",
              "# a comment\napplication = pic3d   # trailing comment\nendTime = 2.5\n"
              "cells = 64 32 1\n[boundary.zmax]\nvelocity = 1 0 -0.5\nkind = wall\n");
    auto d = Dictionary::read(dir.path, controlSchema());
    EXPECT_EQ(d.get<std::string>("application"), "pic3d");
    EXPECT_EQ(d.get<double>("endTime"), 2.5);
    EXPECT_EQ(d.get<double>("deltaT"), 0.1);
    EXPECT_FALSE(d.isSet("deltaT"));
    EXPECT_EQ(d.get<Index3>("cells"), (Index3{64, 32, 1}));
    EXPECT_EQ(d.get<Vec3>("boundary.zmax.velocity"), Vec3(1, 0, -0.5));
    EXPECT_EQ(d.get<std::string>("boundary.zmax.kind"), "wall");
    EXPECT_FALSE(d.find<double>("maxCo").has_value());
}

TEST(Dictionary, UnknownKeyNamesFileLineKeyAndSuggestion) {
    expectMentions(errorOf("application = pic3d\nendtime = 1\n"),
                   {"system/controlDict:2", "unknown key 'endtime'", "did you mean 'endTime'"});
}

// Boost would otherwise guess "endTi" as endTime; in a file an abbreviation is an unknown key.
TEST(Dictionary, AbbreviatedKeyInFileIsUnknownWithSuggestion) {
    expectMentions(errorOf("application = pic3d\nendTi = 5\n"),
                   {"system/controlDict:2", "unknown key 'endTi'", "did you mean 'endTime'"});
}

TEST(Dictionary, MisspeltSectionNamesTheSection) {
    expectMentions(errorOf("application = pic3d\nendTime = 1\n[boundry.zmax]\nkind = wall\n"),
                   {"system/controlDict:3", "unknown section [boundry.zmax]", "boundary.zmax"});
}

TEST(Dictionary, BadValueNamesKeyValueAndExpectedType) {
    expectMentions(errorOf("application = pic3d\nendTime = soon\n"),
                   {"system/controlDict:2", "endTime", "'soon'", "a number"});
    expectMentions(errorOf("application = pic3d\nendTime = 1\ncells = 64 64\n"),
                   {"system/controlDict:3", "cells", "three integers"});
    expectMentions(errorOf("application = pic3d\nendTime = 1\ntimePrecision = 2.5\n"),
                   {"timePrecision", "'2.5'", "an integer"});
}

// -help says "true or false", so exactly those two words are booleans (Program_options' own
// bool would also take yes, no, on, off, 1 and 0).
TEST(Dictionary, BooleanIsTrueOrFalseOnly) {
    for (const char* word : {"true", "false"}) {
        TempDir dir;
        writeText(dir.path / "system/controlDict",
                  std::string("application = pic3d\nendTime = 1\nwriteStress = ") + word + "\n");
        EXPECT_EQ(Dictionary::read(dir.path, controlSchema()).get<bool>("writeStress"),
                  std::string(word) == "true");
    }
    for (const char* word : {"yes", "no", "on", "1", "0", "True"})
        expectMentions(
            errorOf(std::string("application = pic3d\nendTime = 1\nwriteStress = ") + word + "\n"),
            {"system/controlDict:3", "writeStress", word, "true or false"});
}

TEST(Dictionary, WrongWordListsTheAllowedWords) {
    expectMentions(
        errorOf("application = icoFoam\nendTime = 1\n"),
        {"system/controlDict:1", "application", "'icoFoam'", "pic3d | lbm3d | vortex3d"});
}

TEST(Dictionary, MissingRequiredKeyIsNamed) {
    expectMentions(errorOf("application = pic3d\n"),
                   {"system/controlDict", "missing required key 'endTime'"});
    expectMentions(errorOf(""), {"system/controlDict", "missing required key"});
}

TEST(Dictionary, OutOfRangeNamesTheRange) {
    expectMentions(errorOf("application = pic3d\nendTime = 1\ndeltaT = -1\n"),
                   {"system/controlDict:3", "deltaT", "'-1'", "> 0"});
    expectMentions(errorOf("application = pic3d\nendTime = 1\nmaxCo = 1.5\n"), {"maxCo", "[0, 1]"});
    expectMentions(errorOf("application = pic3d\nendTime = 1\ncells = 0 4 4\n"), {"cells", ">= 1"});
    expectMentions(errorOf("application = pic3d\nendTime = nan\n"), {"endTime", "finite"});
}

TEST(Dictionary, OpenFoamSyntaxGetsAHint) {
    expectMentions(errorOf("application pic3d;\nendTime = 1\n"),
                   {"system/controlDict:1", "OpenFOAM", "write 'application = pic3d'"});
    expectMentions(errorOf("application = pic3d;\nendTime = 1\n"),
                   {"system/controlDict:1", "remove the ';'"});
    expectMentions(errorOf("boundary\n{\n}\n"), {"system/controlDict:1"});
}

TEST(Dictionary, DuplicateKeyIsAnError) {
    expectMentions(errorOf("application = pic3d\nendTime = 1\nendTime = 2\n"),
                   {"system/controlDict:3", "duplicate key 'endTime'", "line 2"});
}

TEST(Dictionary, BinaryGarbageGivesOnePrintableLine) {
    std::string garbage = "\x89HDF\r\n\x1a\n\x01\x02\xff\xfe";
    const auto msg = errorOf(garbage);
    expectMentions(msg, {"system/controlDict", "not a text dictionary"});
    for (unsigned char c : msg) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << msg;
}

TEST(Dictionary, MissingFileIsNamed) {
    TempDir dir;
    try {
        Dictionary::read(dir.path, controlSchema());
        FAIL();
    } catch (const InputError& e) {
        expectMentions(e.what(), {"system/controlDict", "not found"});
    }
}

TEST(Dictionary, CommandLineOverrideWinsAndUnsetKeysKeepFileValues) {
    TempDir dir;
    writeText(dir.path / "system/controlDict", "application = pic3d\nendTime = 2\ndeltaT = 0.5\n");
    auto d = Dictionary::read(dir.path, controlSchema(),
                              {{"endTime", "0.5"}, {"boundary.zmax.kind", "wall"}});
    EXPECT_EQ(d.get<double>("endTime"), 0.5);
    EXPECT_EQ(d.get<double>("deltaT"), 0.5); // file value, not the default
    EXPECT_EQ(d.get<std::string>("boundary.zmax.kind"), "wall");
}

TEST(Dictionary, OverrideOfUnknownKeyOrBadValueIsNamed) {
    expectMentions(errorOf("application = pic3d\nendTime = 1\n", {{"endTme", "1"}}),
                   {"command line", "--controlDict.endTme=1", "no key 'endTme'", "endTime"});
    expectMentions(errorOf("application = pic3d\nendTime = 1\n", {{"deltaT", "fast"}}),
                   {"command line", "--controlDict.deltaT=fast", "a number"});
    expectMentions(errorOf("application = pic3d\nendTime = 1\n", {{"deltaT", "-2"}}),
                   {"command line", "deltaT", "> 0"});
}

TEST(Dictionary, ErrorForALaterCheckNamesTheLine) {
    TempDir dir;
    writeText(dir.path / "system/controlDict", "application = pic3d\n\nendTime = 2\n");
    auto d = Dictionary::read(dir.path, controlSchema());
    expectMentions(d.error("endTime", "a time after startTime").what(),
                   {"system/controlDict:3", "endTime", "'2'", "after startTime"});
}

TEST(Dictionary, SectionNamesAreListed) {
    TempDir dir;
    writeText(dir.path / "d", "a = 1\n[region.ball]\nshape = sphere\n[region.box]\n");
    EXPECT_EQ(Dictionary::sectionNames(dir.path / "d"),
              (std::vector<std::string>{"region.ball", "region.box"}));
}

TEST(Dictionary, UsageListsEveryKeyWithDefault) {
    const auto u = controlSchema().usage();
    EXPECT_NE(u.find("endTime = (required)"), std::string::npos) << u;
    EXPECT_NE(u.find("deltaT = 0.1"), std::string::npos) << u;
    EXPECT_NE(u.find("[boundary.zmax]"), std::string::npos) << u;
}
