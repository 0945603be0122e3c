/*---------------------------------------------------------------------------*\
    TestCaseSchema.cpp -- the JSON case validator (src/io/caseSchema): each
    kind of problem in both wordings, every problem of a case reported at
    once, key paths of nested objects and list elements, the file name
    leading each line.
\*---------------------------------------------------------------------------*/
#include "caseSchema.hpp"

#include <gtest/gtest.h>

#include <algorithm>

using namespace io;
using nlohmann::json;

namespace
{

const Schema& testSchema()
{
    static const Schema s{{
        number("length").required().above(0),
        number("fraction").above(0).atMost(1),
        number("ratio").atLeast(-1).below(0.5),
        integer("steps").atLeast(1),
        text("kernel").oneOf({"AA", "pull"}),
        flag("verbose"),
        pair("origin"),
        object("inner", {{number("gap").required().atLeast(0),
                          text("name")}}),
        list("laws").nonEmpty().of({{number("restitution").required()
                                         .above(0).atMost(1)}}),
    }};
    return s;
}

//- The problem lines of checking text with testSchema
std::vector<std::string> problemsOf
(
    const std::string& text, Wording w = Wording::quoted
)
{
    Problems p(w);
    check(json::parse(text), testSchema(), "", p);
    return p.lines();
}

//- True if one of the lines contains part
bool has(const std::vector<std::string>& lines, const std::string& part)
{
    return std::any_of(lines.begin(), lines.end(),
        [&](const std::string& l) { return l.find(part) != std::string::npos; });
}

std::string all(const std::vector<std::string>& lines)
{
    std::string s;
    for (const std::string& l : lines) s += l + "\n";
    return s;
}

} // namespace


TEST(CaseSchema, editDistanceAndClosestName)
{
    EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
    EXPECT_EQ(editDistance("LengthX", "lengthx"), 0u);  // case-insensitive
    EXPECT_EQ(editDistance("", "abc"), 3u);
    EXPECT_EQ(closestName("frction", {"friction", "restitution"}), "friction");
    EXPECT_EQ(listOf({"a", "b", "c"}), "a, b, c");
}

TEST(CaseSchema, validObjectHasNoProblem)
{
    const auto l = problemsOf(R"({"length": 1, "fraction": 1, "ratio": -1,
        "steps": 3, "kernel": "AA", "verbose": true, "origin": [0, 1],
        "inner": {"gap": 0}, "laws": [{"restitution": 0.5}]})");
    EXPECT_TRUE(l.empty()) << all(l);
}

TEST(CaseSchema, unknownKeySuggestsClosestAndListsValid)
{
    const auto q = problemsOf(R"({"length": 1, "lenght": 2})");
    ASSERT_EQ(q.size(), 1u) << all(q);
    EXPECT_TRUE(has(q, "unknown key 'lenght'; did you mean 'length'? "
                       "(valid: length, fraction,")) << all(q);
    const auto p = problemsOf(R"({"length": 1, "lenght": 2})", Wording::prefixed);
    EXPECT_TRUE(has(p, "case: unknown key 'lenght'; did you mean 'length'? "
                       "(valid keys: length,")) << all(p);
}

TEST(CaseSchema, wrongTypesAreNamed)
{
    const auto q = problemsOf(R"({"length": "long", "steps": 2.5,
        "kernel": 1, "verbose": 1, "origin": [1], "inner": 3, "laws": {}})");
    for (const char* part : {"'length' must be a number",
        "'steps' must be an integer", "'kernel' must be a string",
        "'verbose' must be true or false", "'origin' must be [x, y]",
        "'inner' must be an object", "'laws' must be a non-empty list"})
    {
        EXPECT_TRUE(has(q, part)) << part << " in\n" << all(q);
    }
    EXPECT_EQ(q.size(), 7u) << all(q);
    const auto p = problemsOf(R"({"length": "long"})", Wording::prefixed);
    EXPECT_TRUE(has(p, "length: must be a number, got \"long\"")) << all(p);
}

// An integer key beyond 2^53 (1e300, 2^64 - 1) is refused: the readers
// take it as a 64-bit integer, which it does not fit (fuzzing, tests/fuzz)
TEST(CaseSchema, integerBeyondTwoToThe53IsRefused)
{
    for (const char* v : {"1e300", "18446744073709551615", "-1e19"})
    {
        const auto q = problemsOf(std::string(R"({"length": 1, "steps": )") + v + "}");
        EXPECT_TRUE(has(q, "'steps' must be an integer of magnitude at most 2^53"))
            << v << ": " << all(q);
    }
    EXPECT_TRUE(problemsOf(R"({"length": 1, "steps": 9007199254740992})").empty());
}

TEST(CaseSchema, rangesOpenAndClosedAtBothEnds)
{
    // open lower end: 0 is refused, closed upper end: 1 is accepted
    EXPECT_TRUE(has(problemsOf(R"({"length": 0})"),
                    "'length' = 0 is outside (0, inf]"));
    EXPECT_TRUE(problemsOf(R"({"length": 1, "fraction": 1})").empty());
    EXPECT_TRUE(has(problemsOf(R"({"length": 1, "fraction": 1.5})"),
                    "'fraction' = 1.5 is outside (0, 1]"));
    // closed lower end: -1 accepted, open upper end: 0.5 refused
    EXPECT_TRUE(problemsOf(R"({"length": 1, "ratio": -1})").empty());
    EXPECT_TRUE(has(problemsOf(R"({"length": 1, "ratio": -1.5})"),
                    "'ratio' = -1.5 is outside [-1, 0.5)"));
    EXPECT_TRUE(has(problemsOf(R"({"length": 1, "ratio": 0.5})",
                               Wording::prefixed),
                    "ratio: 0.5 is out of range [-1, 0.5)"));
}

TEST(CaseSchema, choicesSuggestTheClosest)
{
    const auto q = problemsOf(R"({"length": 1, "kernel": "AB"})");
    EXPECT_TRUE(has(q, "'kernel' = 'AB' is not valid; did you mean 'AA'? "
                       "(valid: AA, pull)")) << all(q);
    const auto p = problemsOf(R"({"length": 1, "kernel": "pul"})",
                              Wording::prefixed);
    EXPECT_TRUE(has(p, "kernel: unknown value 'pul'; did you mean 'pull'?"))
        << all(p);
}

TEST(CaseSchema, missingRequiredKeys)
{
    EXPECT_TRUE(has(problemsOf(R"({"inner": {}})"),
                    "missing required key 'length'"));
    EXPECT_TRUE(has(problemsOf(R"({"inner": {}})"),
                    "missing required key 'inner.gap'"));
    EXPECT_TRUE(has(problemsOf(R"({"inner": {}})", Wording::prefixed),
                    "inner: missing key 'gap'"));
    Problems p(Wording::quoted);
    check(json::parse("{}"), Schema{{number("a").required()}, "section"}, "", p);
    EXPECT_TRUE(has(p.lines(), "missing required section 'a'"));
}

TEST(CaseSchema, nestedAndListElementPaths)
{
    const auto p = problemsOf(R"({"length": 1, "inner": {"gap": -1, "nam": "x"},
        "laws": [{"restitution": 0.5}, {"restitution": 2},
                 {"restitutoin": 0.5}]})", Wording::prefixed);
    for (const char* part : {"inner.gap: -1 is out of range [0, inf]",
        "inner: unknown key 'nam'; did you mean 'name'?",
        "laws[1].restitution: 2 is out of range (0, 1]",
        "laws[2]: unknown key 'restitutoin'; did you mean 'restitution'?",
        "laws[2]: missing key 'restitution'"})
    {
        EXPECT_TRUE(has(p, part)) << part << " in\n" << all(p);
    }
    const auto q = problemsOf(R"({"length": 1, "laws": [{"restitution": 2}]})");
    EXPECT_TRUE(has(q, "'laws[0].restitution' = 2 is outside (0, 1]")) << all(q);
    const auto e = problemsOf(R"({"length": 1, "laws": [3]})", Wording::prefixed);
    EXPECT_TRUE(has(e, "laws[0]: must be an object { ... }")) << all(e);
}

TEST(CaseSchema, everyProblemAtOnceWithTheFileFirst)
{
    Problems p(Wording::prefixed, "cases/bad.json");
    const bool ok = check(json::parse(R"({"lenght": 1, "fraction": 2,
        "steps": 0, "inner": {"gap": -1}})"), testSchema(), "", p);
    EXPECT_FALSE(ok);
    // unknown lenght, missing length, fraction, steps, inner.gap
    ASSERT_EQ(p.size(), 5u) << p.message();
    const std::string m = p.message();
    EXPECT_EQ(std::count(m.begin(), m.end(), '\n'), 5) << m;
    std::size_t pos = 0;
    for (int line = 0; line < 5; ++line)
    {
        EXPECT_EQ(m.compare(pos, 16, "cases/bad.json: "), 0) << m;
        pos = m.find('\n', pos) + 1;
    }
    // with a file the top level needs no "case: "
    EXPECT_NE(m.find("cases/bad.json: unknown key 'lenght'"), std::string::npos)
        << m;
    EXPECT_NE(m.find("cases/bad.json: inner.gap: -1 is out of range"),
              std::string::npos) << m;
}

TEST(CaseSchema, unknownNameForResolvedNames)
{
    Problems q(Wording::quoted);
    unknownName("particles.material", "material", "glas", {"glass", "steel"}, q);
    EXPECT_EQ(q.lines().at(0), "'particles.material' = 'glas' is not valid; "
              "did you mean 'glass'? (valid: glass, steel)");
    Problems p(Wording::prefixed);
    unknownName("contactLaws[0].materials", "material", "glas",
                {"glass", "steel"}, p);
    EXPECT_EQ(p.lines().at(0), "contactLaws[0].materials: unknown material "
              "'glas'; did you mean 'glass'? (valid: glass, steel)");
    p.add("a line with its newline\n");
    EXPECT_EQ(p.lines().at(1), "a line with its newline");
}
