// Dictionary parser: a table of valid inputs with their values, and a table of malformed inputs,
// each of which must fail at the right file:line with the right complaint.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/Dictionary.hpp"
#include "ScratchDirectory.hpp"

using softgrain::core::Dictionary;
using softgrain::core::InputError;

namespace {

struct MalformedCase {
    const char* label;
    const char* text;
    int line;             // the line the error must name
    const char* message;  // a phrase the message must contain
};

const MalformedCase malformedCases[] = {
    {"unterminatedBrace", "a 1;\nsub\n{\n  b 2;\n", 3, "unterminated sub-dictionary"},
    {"unterminatedString", "a 1;\nname \"abc;\n", 2, "unterminated string"},
    {"unterminatedComment", "a 1;\n/* open\nb 2;\n", 2, "unterminated comment"},
    {"missingSemicolonNextLine", "a 1\nb 2;\n", 1, "missing ';'"},
    {"missingSemicolonAtEnd", "a 1;\nb 2", 2, "missing ';'"},
    {"missingSemicolonBeforeBrace", "s\n{\n  a 1\n}\n", 3, "missing ';'"},
    {"strayClosingBrace", "a 1;\n}\n", 2, "unexpected '}'"},
    {"unbalancedParenthesis", "v (1 2 3));\n", 1, "unbalanced ')'"},
    {"semicolonInList", "v (1 2\n 3;\n", 2, "a ')' is missing"},
    {"emptyValue", "a ;\n", 1, "has no value"},
    {"numberAsKeyword", "a 1;\n3 4;\n", 2, "expected a keyword"},
    {"unknownDirective", "#inclde \"x\"\n", 1, "unknown directive"},
};

class Malformed : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(Malformed, FailsAtTheRightLine)
{
    const auto& c = GetParam();
    try {
        Dictionary::parse(c.text, "testDict");
        FAIL() << "no error for " << c.label;
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, "testDict") << e.what();
        EXPECT_EQ(e.where().line, c.line) << e.what();
        EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(Table, Malformed, ::testing::ValuesIn(malformedCases),
                         [](const auto& info) { return std::string(info.param.label); });

const char* validText = R"(FoamFile
{
    format ascii;   // header is accepted and never reported as unread
    class dictionary;
}
/* a block comment
   over lines */
count       12;
ratio       1.5e-3;
flag        yes;
name        hertzMindlin;
title       "two words";
gravity     (0 0 -9.81);
sizes       3(1 2 3);
names       (a b c);
model
{
    restitution 0.5;
    nested { depth 2; }
}
count       13;   // a repeated keyword overrides the earlier one
)";

TEST(Dictionary, ReadsEveryKindOfValue)
{
    const Dictionary d = Dictionary::parse(validText, "validDict");
    EXPECT_EQ(d.get<int>("count"), 13);
    EXPECT_DOUBLE_EQ(d.get<double>("ratio"), 1.5e-3);
    EXPECT_TRUE(d.get<bool>("flag"));
    EXPECT_EQ(d.get<std::string>("name"), "hertzMindlin");
    EXPECT_EQ(d.get<std::string>("title"), "two words");
    EXPECT_EQ(d.get<Eigen::Vector3d>("gravity"), Eigen::Vector3d(0, 0, -9.81));
    EXPECT_EQ(d.get<std::vector<double>>("sizes"), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(d.get<std::vector<std::string>>("names"), (std::vector<std::string>{"a", "b", "c"}));
    const Dictionary& model = d.subDict("model");
    EXPECT_DOUBLE_EQ(model.get<double>("restitution"), 0.5);
    EXPECT_EQ(model.subDict("nested").get<int>("depth"), 2);
    EXPECT_DOUBLE_EQ(d.getOrDefault<double>("absent", 7.0), 7.0);
    EXPECT_NO_THROW(d.checkAllRead());
}

struct TypeCase {
    const char* label;
    const char* text;
    std::function<void(const Dictionary&)> read;
    const char* message;
};

TEST(Dictionary, WrongTypesNameTheKeywordAndWhatWasFound)
{
    const std::vector<TypeCase> cases = {
        {"wordForNumber", "\n\nE abc;\n", [](const Dictionary& d) { d.get<double>("E"); }, "expected a number, found 'abc'"},
        {"realForInteger", "\n\nn 2.5;\n", [](const Dictionary& d) { d.get<int>("n"); }, "expected an integer"},
        {"shortVector", "\n\ng (0 1);\n", [](const Dictionary& d) { d.get<Eigen::Vector3d>("g"); }, "expected a vector"},
        {"badSwitch", "\n\nf maybe;\n", [](const Dictionary& d) { d.get<bool>("f"); }, "expected a switch"},
        {"dictForNumber", "\n\nE { a 1; }\n", [](const Dictionary& d) { d.get<double>("E"); }, "sub-dictionary"},
        {"numberForDict", "\n\nE 1;\n", [](const Dictionary& d) { d.subDict("E"); }, "expected a sub-dictionary"},
        {"negativeSize", "\n\nE -1;\n", [](const Dictionary& d) { d.getPositive("E"); }, "expected a positive number"},
        {"outOfRange", "\n\nnu 0.5;\n", [](const Dictionary& d) { d.getInRange("nu", -1, 0.5, true, true); }, "expected a number in (-1, 0.5)"},
    };
    for (const auto& c : cases) {
        const Dictionary d = Dictionary::parse(c.text, "typeDict");
        try {
            c.read(d);
            ADD_FAILURE() << "no error for " << c.label;
        } catch (const InputError& e) {
            EXPECT_EQ(e.where().line, 3) << c.label << ": " << e.what();
            EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.label << ": " << e.what();
        }
    }
}

TEST(Dictionary, UnknownKeywordSuggestsTheNearestValidOne)
{
    const Dictionary d = Dictionary::parse("friction 0.3;\nrestituion 0.5;\n", "contactProperties");
    d.get<double>("friction");
    EXPECT_DOUBLE_EQ(d.getOrDefault<double>("restitution", 0.9), 0.9);   // the typo is not read...
    try {
        d.checkAllRead();                                                  // ...and so is reported
        FAIL() << "typo not reported";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().line, 2);
        EXPECT_EQ(e.keyword(), "restituion");
        EXPECT_NE(std::string(e.what()).find("did you mean 'restitution'"), std::string::npos) << e.what();
    }
}

TEST(Dictionary, UnreadKeywordInsideSubDictionaryIsReported)
{
    const Dictionary d = Dictionary::parse("model\n{\n  a 1;\n  b 2;\n}\n", "d");
    d.subDict("model").get<int>("a");
    EXPECT_THROW(d.checkAllRead(), InputError);
}

TEST(Dictionary, MissingKeywordPointsAtALikelyTypo)
{
    const Dictionary d = Dictionary::parse("densty 1180;\n", "materialProperties");
    try {
        d.get<double>("density");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("found 'densty' at materialProperties:1"), std::string::npos) << e.what();
    }
}

class IncludeFiles : public ::testing::Test {
protected:
    void SetUp() override
    {
        // One folder per test: ctest runs the tests of this fixture in parallel processes.
        dir = softgrain::testSupport::scratchDirectory(std::string("include_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    }
    void TearDown() override { std::filesystem::remove_all(dir); }
    void write(const std::string& name, const std::string& text) { std::ofstream(dir / name) << text; }
    std::filesystem::path dir;
};

TEST_F(IncludeFiles, IncludedEntriesAreMergedAndCanBeOverridden)
{
    write("defaults", "a 1;\nb 2;\n");
    write("main", "#include \"defaults\"\nb 3;\n");
    const Dictionary d = Dictionary::readFile(dir / "main");
    EXPECT_EQ(d.get<int>("a"), 1);
    EXPECT_EQ(d.get<int>("b"), 3);
    EXPECT_EQ(d.entry("a").where.file, (dir / "defaults").string());
}

TEST_F(IncludeFiles, MissingIncludeNamesTheIncludingLine)
{
    write("main", "a 1;\n#include \"nowhere\"\n");
    try {
        Dictionary::readFile(dir / "main");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, (dir / "main").string());
        EXPECT_EQ(e.where().line, 2);
        EXPECT_NE(std::string(e.what()).find("cannot open included file"), std::string::npos);
    }
}

TEST_F(IncludeFiles, IncludeLoopIsDetected)
{
    write("first", "a 1;\n#include \"second\"\n");
    write("second", "\n\n#include \"first\"\n");
    try {
        Dictionary::readFile(dir / "first");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, (dir / "second").string());
        EXPECT_EQ(e.where().line, 3);
        EXPECT_NE(std::string(e.what()).find("include loop"), std::string::npos);
    }
}

TEST_F(IncludeFiles, ErrorInIncludedFileNamesThatFile)
{
    write("bad", "a 1\nb 2;\n");
    write("main", "#include \"bad\"\n");
    try {
        Dictionary::readFile(dir / "main");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().file, (dir / "bad").string());
        EXPECT_EQ(e.where().line, 1);
    }
}

TEST_F(IncludeFiles, WrittenDictionaryReadsBackTheSame)
{
    Dictionary d = Dictionary::parse(validText, "validDict");
    d.set("ratio", "2.5");
    d.setSubDict("model").set("restitution", "0.7");
    d.writeFile(dir / "written", "written");
    const Dictionary back = Dictionary::readFile(dir / "written");
    EXPECT_DOUBLE_EQ(back.get<double>("ratio"), 2.5);
    EXPECT_DOUBLE_EQ(back.subDict("model").get<double>("restitution"), 0.7);
    EXPECT_EQ(back.get<std::string>("title"), "two words");
    EXPECT_EQ(back.get<std::vector<double>>("sizes"), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(back.get<Eigen::Vector3d>("gravity"), Eigen::Vector3d(0, 0, -9.81));
}

} // namespace
