// OpenFOAM's -time RANGES and -latestTime: parsing, errors, and matching against the case's
// time directories at its timePrecision.
#include <gtest/gtest.h>

#include "TempDir.hpp"
#include "case/TimeSelection.hpp"
#include "core/Error.hpp"

using namespace fieldkit;
namespace fs = std::filesystem;

namespace {

std::vector<io::TimeEntry> entries(const std::vector<std::string>& names) {
    std::vector<io::TimeEntry> t;
    for (const auto& n : names) t.push_back({std::stod(n), n, n});
    return t;
}

std::vector<std::string> names(const std::vector<io::TimeEntry>& times) {
    std::vector<std::string> n;
    for (const auto& t : times) n.push_back(t.name);
    return n;
}

std::vector<std::string> select(const std::string& ranges, const std::vector<std::string>& times,
                                int precision = 6) {
    return names(TimeSelection::parse(ranges).select(entries(times), precision));
}

std::string errorOf(const std::string& ranges) {
    try {
        TimeSelection::parse(ranges);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

const std::vector<std::string> times{"0", "0.1", "0.2", "0.5", "1", "1.5", "2", "10"};

} // namespace

TEST(TimeSelection, SingleValuesSelectExactlyTheirTimes) {
    EXPECT_EQ(select("1", times), (std::vector<std::string>{"1"}));
    EXPECT_EQ(select("0,2", times), (std::vector<std::string>{"0", "2"}));
    EXPECT_EQ(select("0.3", times), std::vector<std::string>{});
}

TEST(TimeSelection, ClosedRangesIncludeBothEnds) {
    EXPECT_EQ(select("0.1:1", times), (std::vector<std::string>{"0.1", "0.2", "0.5", "1"}));
    EXPECT_EQ(select("0:0.5,2", times), (std::vector<std::string>{"0", "0.1", "0.2", "0.5", "2"}));
}

TEST(TimeSelection, OpenRangesRunToTheFirstOrLastTime) {
    EXPECT_EQ(select("1.5:", times), (std::vector<std::string>{"1.5", "2", "10"}));
    EXPECT_EQ(select(":0.1", times), (std::vector<std::string>{"0", "0.1"}));
}

TEST(TimeSelection, ItemsMaySeparateByCommasOrSpacesAndOverlap) {
    EXPECT_EQ(select("0 1, 0:0.1", times), (std::vector<std::string>{"0", "0.1", "1"}));
}

TEST(TimeSelection, ValuesMatchAtTheTimePrecision) {
    // A directory named at 6 digits holds a time that is not the typed decimal.
    const auto third = entries({"0.333333", "0.666667"});
    EXPECT_EQ(names(TimeSelection::parse("0.3333333").select(third, 6)),
              std::vector<std::string>{"0.333333"});
    EXPECT_EQ(names(TimeSelection::parse("0.33333").select(third, 6)), std::vector<std::string>{});
    EXPECT_EQ(names(TimeSelection::parse("0.33333").select(third, 5)),
              std::vector<std::string>{"0.333333"});
    // Range ends too: 0.6666667 ends a range that holds the directory 0.666667.
    EXPECT_EQ(names(TimeSelection::parse(":0.6666667").select(third, 6)),
              (std::vector<std::string>{"0.333333", "0.666667"}));
    EXPECT_TRUE(sameTime(0.1, 0.1 + 1e-12, 6));
    EXPECT_FALSE(sameTime(0.1, 0.1001, 6));
}

TEST(TimeSelection, LatestTimeIsTheLastOneAndAllIsEveryOne) {
    EXPECT_EQ(names(TimeSelection::latest().select(entries(times), 6)),
              std::vector<std::string>{"10"});
    EXPECT_EQ(names(TimeSelection().select(entries(times), 6)), times);
    EXPECT_TRUE(TimeSelection().all());
    EXPECT_TRUE(TimeSelection::latest().latestOnly());
}

TEST(TimeSelection, BadRangesAreErrorsNamingTheItem) {
    EXPECT_NE(errorOf("1:x").find("'x' is not a number"), std::string::npos) << errorOf("1:x");
    EXPECT_NE(errorOf("2:1").find("'2:1' ends before it starts"), std::string::npos);
    EXPECT_NE(errorOf("1:2:3").find("more than one ':'"), std::string::npos);
    EXPECT_NE(errorOf(":").find("needs a start or an end"), std::string::npos);
    EXPECT_NE(errorOf(" , ").find("no time given"), std::string::npos);
    EXPECT_NE(errorOf("nan").find("is not a number"), std::string::npos);
    EXPECT_NE(errorOf("1:x").find("expected RANGES such as '0:0.5,1'"), std::string::npos);
    EXPECT_EQ(errorOf("1e-5:2.5e1"), "");
}

TEST(TimeSelection, CommandLineFlagsGiveTheSelectionAndExcludeEachOther) {
    Application app;
    app.name = "tool";
    addTimeSelectionOptions(app);
    const char* ranges[] = {"tool", "-time", "0:1"};
    const auto a = timeSelectionFrom(parseCommandLine(3, ranges, app));
    ASSERT_EQ(a.ranges().size(), 1u);
    EXPECT_EQ(*a.ranges()[0].lo, 0.0);
    EXPECT_EQ(*a.ranges()[0].hi, 1.0);
    const char* latest[] = {"tool", "-latestTime"};
    EXPECT_TRUE(timeSelectionFrom(parseCommandLine(2, latest, app)).latestOnly());
    const char* none[] = {"tool"};
    EXPECT_TRUE(timeSelectionFrom(parseCommandLine(1, none, app)).all());
    const char* both[] = {"tool", "-time", "1", "-latestTime"};
    EXPECT_THROW(timeSelectionFrom(parseCommandLine(4, both, app)), InputError);
}

TEST(TimeSelection, SelectTimesListsTheCaseAndFailsClearlyWhenNothingMatches) {
    test::TempDir dir;
    for (const char* t : {"0", "0.5", "1"}) fs::create_directories(dir.path / t);
    fs::create_directories(dir.path / "system");
    EXPECT_EQ(names(selectTimes(dir.path, TimeSelection::parse("0.5:"), 6)),
              (std::vector<std::string>{"0.5", "1"}));
    try {
        selectTimes(dir.path, TimeSelection::parse("3"), 6);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("no time matches -time '3'"), std::string::npos) << what;
        EXPECT_NE(what.find("the times are: 0 0.5 1"), std::string::npos) << what;
    }
    test::TempDir empty;
    EXPECT_THROW(selectTimes(empty.path, TimeSelection(), 6), InputError);
}
