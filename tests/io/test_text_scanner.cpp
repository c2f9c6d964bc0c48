#include "io/text_scanner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

using namespace aoctomap;
using namespace aoctomap::io_detail;

TEST(LineScanner, HandlesLfCrlfAndMissingFinalNewline)
{
    LineScanner lines("a\r\nbb\n\nccc", "t.txt");
    std::string_view line;
    std::vector<std::string> seen;
    std::vector<std::size_t> numbers;
    while (lines.next(line))
    {
        seen.emplace_back(line);
        numbers.push_back(lines.lineNumber());
    }
    EXPECT_EQ(seen, (std::vector<std::string>{"a", "bb", "", "ccc"}));
    EXPECT_EQ(numbers, (std::vector<std::size_t>{1, 2, 3, 4}));
}

TEST(LineScanner, FailNamesFileAndLine)
{
    LineScanner lines("x\ny\n", "f.xyz");
    std::string_view line;
    lines.next(line);
    lines.next(line);
    try
    {
        lines.fail("bad thing");
        FAIL();
    }
    catch (const ParseError &e)
    {
        EXPECT_STREQ(e.what(), "f.xyz:2: bad thing");
        EXPECT_EQ(e.position(), 2u);
        EXPECT_EQ(e.unit(), ParseError::Unit::Line);
    }
}

TEST(TextNumbers, StrictParsing)
{
    double v;
    EXPECT_TRUE(parseDouble("1.5", v));
    EXPECT_EQ(v, 1.5);
    EXPECT_TRUE(parseDouble("+3e2", v));
    EXPECT_EQ(v, 300.0);
    EXPECT_TRUE(parseDouble("-0.25", v));
    EXPECT_FALSE(parseDouble("1.5x", v));
    EXPECT_FALSE(parseDouble("", v));
    EXPECT_FALSE(parseDouble("+", v));
    EXPECT_FALSE(parseDouble("abc", v));
    std::int64_t i;
    EXPECT_TRUE(parseInt("42", i));
    EXPECT_EQ(i, 42);
    EXPECT_FALSE(parseInt("4.2", i));
    EXPECT_FALSE(parseInt("99999999999999999999999", i));
}

TEST(TextNumbers, ShortestRoundTrip)
{
    std::string out;
    appendNumber(out, 0.1);
    EXPECT_EQ(out, "0.1");
    double back;
    out.clear();
    appendNumber(out, 1.0 / 3.0);
    ASSERT_TRUE(parseDouble(out, back));
    EXPECT_EQ(back, 1.0 / 3.0);
    out.clear();
    appendNumber(out, 0.1, false);
    EXPECT_EQ(out, "0.1");
}

TEST(TextNumbers, QuoteCutsAndMasks)
{
    EXPECT_EQ(quote("ab"), "'ab'");
    EXPECT_EQ(quote(std::string("a\x01", 2)), "'a?'");
    EXPECT_EQ(quote(std::string(100, 'x')), "'" + std::string(40, 'x') + "...'");
}
