// `luz render -o FILE` as a user meets it: the bit depth asked for lands in the file, and a
// depth the format cannot hold is a one-line error before anything is rendered.
#include "util/luz_cli.h"
#include "util/test_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace luz::test {
namespace {

std::string bytes_of(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// IHDR is the first chunk: its bit depth is byte 24 of the file, the colour type byte 25.
TEST(CliOutputImage, BitDepthSixteenWritesA16BitRgbPng) {
    const LuzRun r = luz("render --width 16 --height 12 --bit-depth 16 -o deep.png --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
    const std::string png = bytes_of(own_test_dir("cli", false) / "deep.png");
    ASSERT_GT(png.size(), 26u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
    EXPECT_EQ(static_cast<int>(png[24]), 16);
    EXPECT_EQ(static_cast<int>(png[25]), 2) << "RGB";
}

TEST(CliOutputImage, ABitDepthThePngCannotHoldIsAnErrorBeforeTheRender) {
    std::filesystem::remove(own_test_dir("cli", false) / "deep.png");
    const LuzRun r = luz("render --width 16 --height 12 --bit-depth 32 -o deep.png");
    EXPECT_EQ(r.code, 1);
    EXPECT_EQ(r.err, "luz: deep.png: PNG holds 8 or 16 bits per sample, not 32\n");
    EXPECT_FALSE(std::filesystem::exists(own_test_dir("cli", false) / "deep.png"));
}

TEST(CliOutputImage, OnlyEightSixteenAndThirtyTwoAreBitDepths) {
    const LuzRun r = luz("render --width 16 --height 12 --bit-depth 12 -o x.png");
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.err.find("--bit-depth"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace luz::test
