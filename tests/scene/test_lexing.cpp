// Strict number parsing shared by the NFF and OBJ/MTL readers.
#include "scene/lexing.h"

#include <gtest/gtest.h>

namespace luz {
namespace {

TEST(Lexing, AcceptsDecimalForms) {
    const std::pair<const char*, double> cases[] = {{"1", 1.0},          {"-2.5", -2.5}, {".5", 0.5},
                                                    {"5.", 5.0},         {"+3", 3.0},    {"1e3", 1e3},
                                                    {"-1.5E-2", -0.015}, {"0", 0.0},     {"2.22045e-16", 2.22045e-16}};
    for (const auto& [text, value] : cases) {
        double v = -99.0;
        EXPECT_EQ(parse_double(text, v), NumberStatus::Ok) << text;
        EXPECT_EQ(v, value) << text;
    }
}

TEST(Lexing, UnderflowBecomesZeroOverflowIsNotFinite) {
    double v = -1.0;
    EXPECT_EQ(parse_double("1e-400", v), NumberStatus::Ok);
    EXPECT_EQ(v, 0.0);
    EXPECT_EQ(parse_double("1e400", v), NumberStatus::NotFinite);
    EXPECT_EQ(parse_double("-1e400", v), NumberStatus::NotFinite);
}

TEST(Lexing, RefusesSpecialsAndGarbage) {
    double v = 7.0;
    for (const char* t : {"nan", "NaN", "-nan", "inf", "-inf", "Infinity", "nan(0x1)"}) {
        EXPECT_EQ(parse_double(t, v), NumberStatus::NotFinite) << t;
    }
    for (const char* t : {"", "-", "+", "abc", "1.5x", "0x10", "1e", "1,5", "++1", "+-1", "1 2"}) {
        EXPECT_EQ(parse_double(t, v), NumberStatus::NotANumber) << t;
    }
    EXPECT_EQ(v, 7.0);  // untouched on failure
}

TEST(Lexing, IntegersWithinBounds) {
    long long v = 0;
    EXPECT_TRUE(parse_int("42", 0, 100, v));
    EXPECT_EQ(v, 42);
    EXPECT_TRUE(parse_int("-7", -10, 10, v));
    EXPECT_EQ(v, -7);
    EXPECT_FALSE(parse_int("101", 0, 100, v));
    EXPECT_FALSE(parse_int("4.0", 0, 100, v));
    EXPECT_FALSE(parse_int("", 0, 100, v));
    EXPECT_FALSE(parse_int("99999999999999999999999", 0, 1LL << 62, v));
}

TEST(Lexing, QuotedTokensStayOnOneLineAndShort) {
    EXPECT_EQ(quote_token("abc"), "'abc'");
    EXPECT_EQ(quote_token(std::string_view("a\nb\0c", 5)), "'a\\x0ab\\x00c'");
    const std::string long_token(100, 'x');
    const std::string q = quote_token(long_token);
    EXPECT_LT(q.size(), 50u);
    EXPECT_NE(q.find("..."), std::string::npos);
}

}  // namespace
}  // namespace luz
