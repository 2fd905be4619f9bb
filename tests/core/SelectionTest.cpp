// Run-time selection (core/Selection.hpp): "Selecting <role> <name>", the other models' coefficient
// sub-dictionaries allowed unread, and an unknown name an input error at its file and line listing
// the valid names sorted.
#include <gtest/gtest.h>

#include <string_view>

#include "core/Selection.hpp"

using namespace softgrain::core;

namespace {

struct ShapeEntry {
    std::string_view name;
    double (*area)(const Dictionary& coefficients);
};
constexpr ShapeEntry kShapes[] = {
    {"square", [](const Dictionary& d) { return d.get<double>("side") * d.get<double>("side"); }},
    {"disc", [](const Dictionary& d) { return 3.0 * d.get<double>("radius") * d.get<double>("radius"); }},
};

TEST(Selection, SelectsByNameAndAllowsTheOtherModelsCoefficients)
{
    const Dictionary d = Dictionary::parse("shape square;\nsquare { side 2; }\ndisc { radius 1; }\n", "d");
    testing::internal::CaptureStdout();
    const auto& shape = selectByName(d, "shape", "shape model", kShapes, Messages::standard());
    const std::string printed = testing::internal::GetCapturedStdout();
    EXPECT_DOUBLE_EQ(shape.area(d.subDict(std::string(shape.name))), 4.0);
    EXPECT_NE(printed.find("Selecting shape model square"), std::string::npos) << printed;
    EXPECT_NO_THROW(d.checkAllRead());   // disc { ... } is allowed unread
}

TEST(Selection, FallbackWhenTheKeywordIsAbsent)
{
    const Dictionary d = Dictionary::parse("disc { radius 1; }\n", "d");
    const auto& shape = selectByName(d, "shape", "shape model", kShapes, Messages::quiet(), "disc");
    EXPECT_EQ(shape.name, "disc");
}

TEST(Selection, UnknownNameIsAnErrorAtItsLineListingTheSortedValidNames)
{
    const Dictionary d = Dictionary::parse("\nshape sqare;\n", "d");
    try {
        (void)selectByName(d, "shape", "shape model", kShapes, Messages::quiet());
        FAIL() << "an unknown name was accepted";
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.where().line, 2);
        EXPECT_NE(what.find("sqare"), std::string::npos) << what;
        EXPECT_NE(what.find("did you mean 'square'"), std::string::npos) << what;
        EXPECT_NE(what.find("Valid choices: disc, square"), std::string::npos) << what;
    }
}

} // namespace
