// Shared command-line parsing.
#include <gtest/gtest.h>

#include "core/ArgList.hpp"
#include "core/InputError.hpp"

using namespace softgrain::core;

namespace {

const AppInfo info{"demo", "A demonstration.", {{"refine", "N", "refinement level"}, {"overwrite", "", "replace results"}}, false};

TEST(ArgList, ReadsCaseAndOptions)
{
    const char* argv[] = {"demo", "-case", "/tmp", "-refine", "2", "-overwrite"};
    const ArgList args(6, argv, info);
    EXPECT_EQ(args.casePath(), "/tmp");
    EXPECT_DOUBLE_EQ(args.getDouble("refine"), 2.0);
    EXPECT_TRUE(args.found("overwrite"));
}

TEST(ArgList, UsageListsEveryOption)
{
    const char* argv[] = {"demo", "-help"};
    const ArgList args(2, argv, info);
    EXPECT_TRUE(args.helpRequested());
    for (const char* option : {"-case DIR", "-help", "-refine N", "-overwrite"})
        EXPECT_NE(args.usage().find(option), std::string::npos) << option;
}

TEST(ArgList, UnknownOptionSuggests)
{
    const char* argv[] = {"demo", "-refin", "2"};
    try {
        ArgList(3, argv, info);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("did you mean '-refine'"), std::string::npos) << e.what();
    }
    const char* missing[] = {"demo", "-refine"};
    EXPECT_THROW(ArgList(2, missing, info), InputError);
}

} // namespace
