// Case and time directories: listing, selection, and atomic time writes.
#include <fstream>

#include <gtest/gtest.h>

#include "core/ArgList.hpp"
#include "core/Case.hpp"
#include "core/InputError.hpp"
#include "ScratchDirectory.hpp"

using namespace softgrain::core;

namespace {

class CaseDir : public ::testing::Test {
protected:
    void SetUp() override
    {
        // One folder per test: ctest runs the tests of this fixture in parallel processes.
        root = softgrain::testSupport::scratchDirectory(std::string("caseTest_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        for (const char* t : {"0", "0.5", "1", "10", "constant", "system", ".0.7.writing-1"})
            std::filesystem::create_directories(root / t);
    }
    void TearDown() override { std::filesystem::remove_all(root); }
    std::filesystem::path root;
};

TEST_F(CaseDir, ListsNumericTimesInOrderAndSkipsTemporaries)
{
    const Case c(root);
    const auto times = c.times();
    ASSERT_EQ(times.size(), 4u);
    EXPECT_EQ(times[0].name, "0");
    EXPECT_EQ(times[1].name, "0.5");
    EXPECT_EQ(times[3].name, "10");
    EXPECT_EQ(c.latestTime()->name, "10");
}

TEST_F(CaseDir, TimeSelectionFromTheCommandLine)
{
    const Case c(root);
    const AppInfo info{"test", "test", {}, true};
    const char* latest[] = {"app", "-latestTime"};
    EXPECT_EQ(ArgList(2, latest, info).selectTimes(c).front().name, "10");
    const char* list[] = {"app", "-time", "0.5,1:10"};
    const auto chosen = ArgList(3, list, info).selectTimes(c);
    ASSERT_EQ(chosen.size(), 3u);
    EXPECT_EQ(chosen[0].name, "0.5");
    const char* missing[] = {"app", "-time", "3"};
    EXPECT_THROW(ArgList(3, missing, info).selectTimes(c), InputError);
}

TEST_F(CaseDir, WriteTimeIsAtomic)
{
    const Case c(root);
    c.writeTime("2", [](const std::filesystem::path& dir) { std::ofstream(dir / "state") << "first"; });
    EXPECT_TRUE(std::filesystem::exists(root / "2" / "state"));
    // A write that fails half way leaves the previous complete directory untouched.
    EXPECT_THROW(c.writeTime("2", [](const std::filesystem::path& dir) {
        std::ofstream(dir / "state") << "partial";
        throw std::runtime_error("interrupted");
    }), std::runtime_error);
    std::ifstream in(root / "2" / "state");
    std::string content;
    in >> content;
    EXPECT_EQ(content, "first");
    for (const auto& item : std::filesystem::directory_iterator(root))
        EXPECT_EQ(item.path().filename().string().find(".2."), std::string::npos) << "temporary left behind";
}

TEST(CaseNames, TimeNamesAreShortAndExact)
{
    EXPECT_EQ(Case::timeName(0.0), "0");
    EXPECT_EQ(Case::timeName(0.5), "0.5");
    EXPECT_EQ(Case::timeName(1e-5), "1e-05");
    EXPECT_EQ(Case::timeName(0.1 + 0.2), "0.3");   // 12 significant digits, not round-off noise
}

} // namespace
