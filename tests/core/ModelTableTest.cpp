// Run-time selection: "Selecting <role> <name>", and an unknown name fails listing the valid ones.
#include <gtest/gtest.h>

#include "core/ModelTable.hpp"

using namespace softgrain::core;

namespace {

struct Shape {
    virtual ~Shape() = default;
    virtual double area() const = 0;
};
struct Square : Shape {
    explicit Square(const Dictionary& d) : side(d.get<double>("side")) {}
    double area() const override { return side * side; }
    double side;
};
struct Disc : Shape {
    explicit Disc(const Dictionary& d) : radius(d.get<double>("radius")) {}
    double area() const override { return 3.0 * radius * radius; }
    double radius;
};

const ModelTable<Shape, const Dictionary&> shapes{"shape model", {
    {"square", [](const Dictionary& d) { return std::make_unique<Square>(d.subDict("square")); }},
    {"disc", [](const Dictionary& d) { return std::make_unique<Disc>(d.subDict("disc")); }},
}};

TEST(ModelTable, SelectsByNameAndAllowsOtherModelsCoefficients)
{
    const Dictionary d = Dictionary::parse("shape square;\nsquare { side 2; }\ndisc { radius 1; }\n", "d");
    testing::internal::CaptureStdout();
    const auto shape = shapes.select(d, "shape", d);
    const std::string printed = testing::internal::GetCapturedStdout();
    EXPECT_DOUBLE_EQ(shape->area(), 4.0);
    EXPECT_NE(printed.find("Selecting shape model square"), std::string::npos);
    EXPECT_NO_THROW(d.checkAllRead());
}

TEST(ModelTable, UnknownNameListsSortedValidNames)
{
    const Dictionary d = Dictionary::parse("\nshape sqare;\n", "d");
    try {
        shapes.select(d, "shape", d);
        FAIL();
    } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(e.where().line, 2);
        EXPECT_NE(what.find("did you mean 'square'"), std::string::npos) << what;
        EXPECT_NE(what.find("Valid shape models: disc, square"), std::string::npos) << what;
    }
}

} // namespace
