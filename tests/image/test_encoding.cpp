// encode_8bit reads sRGB codes from a table (image/encoding.cpp) that must give, for every float,
// what the rule (clamp, sRGB-encode, round(255·v)) gives. The table can only be wrong where the
// code steps, so the test finds every step of the rule itself by bisection and compares the
// 1,000 floats either side of each, then every 61st float of [0, 1] and the values outside it.
#include "image/encoding.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace luz::test {
namespace {

float from_bits(std::uint32_t u) {
    float f;
    std::memcpy(&f, &u, sizeof f);
    return f;
}

constexpr std::uint32_t kOne = 0x3f800000u;

TEST(Srgb8Table, EqualsTheRuleAroundEveryStepOfTheCode) {
    int steps = 0;
    for (int k = 1; k <= 255; ++k) {
        // The first float whose code is k (the rule's codes grow with the value).
        std::uint32_t lo = 0, hi = kOne;
        while (hi - lo > 1) {
            const std::uint32_t m = lo + (hi - lo) / 2;
            (encode_8bit_by_rule(from_bits(m), false) >= k ? hi : lo) = m;
        }
        ASSERT_EQ(encode_8bit_by_rule(from_bits(hi), false), k) << "the rule skips code " << k;
        ++steps;
        for (std::uint32_t u = hi > 1000 ? hi - 1000 : 0; u <= std::min(hi + 1000, kOne); ++u)
            ASSERT_EQ(encode_8bit(from_bits(u), false), encode_8bit_by_rule(from_bits(u), false))
                << from_bits(u) << " (bits " << u << ")";
    }
    EXPECT_EQ(steps, 255);
}

TEST(Srgb8Table, EqualsTheRuleAcrossAndOutsideTheRange) {
    for (std::uint32_t u = 0; u <= kOne; u += 61)
        ASSERT_EQ(encode_8bit(from_bits(u), false), encode_8bit_by_rule(from_bits(u), false)) << from_bits(u);
    for (float v : {0.0f, -0.0f, 1.0f, -1e-30f, -2.0f, 1.0000001f, 7.5f, std::numeric_limits<float>::infinity(),
                    -std::numeric_limits<float>::infinity(), std::numeric_limits<float>::denorm_min()})
        EXPECT_EQ(encode_8bit(v, false), encode_8bit_by_rule(v, false)) << v;
    EXPECT_EQ(encode_8bit(1.0f, false), 255);
    EXPECT_EQ(encode_8bit(0.5f, true), 128) << "linear codes keep the rule's arithmetic";
}

}  // namespace
}  // namespace luz::test
