// The PNG and EXR writers (libpng and OpenEXR themselves) write what OpenImageIO wrote before
// them: the same 8-bit samples by the same rule, and EXR floats that are the film's. Files are
// decoded by OpenImageIO (the module Luz keeps for other formats), not by Luz's own reader.
#include "image/image_files.h"

#include "image/image_io.h"
#include "image/oiio_codec.h"
#include "util/error.h"

#include <Imath/half.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

namespace luz::test {
namespace {

using ::testing::HasSubstr;

// The rule image_io.cpp applied before PNGs were written by libpng (commit 03ce916), copied
// literally: the new writer must give the same samples.
std::uint8_t old_8bit_rule(float value, bool linear) {
    const float c = std::clamp(value, 0.0f, 1.0f);
    const float v = linear ? c : (c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f);
    return static_cast<std::uint8_t>(std::lround(255.0f * v));
}

// The same rule at 16 bits (new: there was no 16-bit output before).
std::uint16_t rule_16bit(float value, bool linear) {
    const float c = std::clamp(value, 0.0f, 1.0f);
    const float v = linear ? c : (c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f);
    return static_cast<std::uint16_t>(std::lround(65535.0f * v));
}

// Integer samples of a file as OpenImageIO decodes it (it scales them to [0, 1]).
std::vector<long> decoded_samples(const std::filesystem::path& file, int max_value) {
    const OiioContents c = oiio_read(file.string(), 1 << 24);
    std::vector<long> out;
    for (float v : c.image.rgb) out.push_back(std::lround(v * static_cast<float>(max_value)));
    return out;
}

class PngWriter : public ::testing::TestWithParam<bool> {};  // linear or sRGB-encoded

TEST_P(PngWriter, EightBitSamplesFollowTheOldRule) {
    const bool linear = GetParam();
    const Image film = encoder_film(61, 37);
    const auto file = own_test_dir("image", true) / "film.png";
    write_image(file.string(), film, WriteOptions{linear, 0});
    const std::vector<long> got = decoded_samples(file, 255);
    ASSERT_EQ(got.size(), film.rgb.size());
    for (std::size_t i = 0; i < got.size(); ++i)
        ASSERT_EQ(got[i], old_8bit_rule(film.rgb[i], linear)) << "sample " << i << " of value " << film.rgb[i];
}

TEST_P(PngWriter, SixteenBitSamplesFollowTheSameRule) {
    const bool linear = GetParam();
    const Image film = encoder_film(61, 37);
    const auto file = own_test_dir("image", true) / "film.png";
    write_image(file.string(), film, WriteOptions{linear, 16});
    const std::vector<long> got = decoded_samples(file, 65535);
    ASSERT_EQ(got.size(), film.rgb.size());
    for (std::size_t i = 0; i < got.size(); ++i)
        ASSERT_EQ(got[i], rule_16bit(film.rgb[i], linear)) << "sample " << i << " of value " << film.rgb[i];
}

// What OpenImageIO wrote, decoded: the same samples and the same header (size, depth, colour
// type), the file's chunks those of OpenImageIO's but for the oFFs chunk it adds (an image
// offset of 0, 0). The compressed data differ: Luz writes with zlib level 2 where OpenImageIO
// used 6 (png_file.cpp says why).
TEST_P(PngWriter, DecodesToWhatOpenImageIOWroteWithItsChunksButOffset) {
    const bool linear = GetParam();
    const Image film = encoder_film(64, 48);
    const auto dir = own_test_dir("image", true);
    write_image((dir / "luz.png").string(), film, WriteOptions{linear, 0});
    std::vector<std::uint8_t> bytes(film.rgb.size());
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = old_8bit_rule(film.rgb[i], linear);
    oiio_write((dir / "oiio.png").string(), film.width, film.height, 3, false, bytes.data());

    // The chunk types in order, with IHDR's 13 bytes (IDAT's data aside).
    const auto chunks = [](const std::string& file) {
        std::vector<std::string> out;
        for (std::size_t at = 8; at + 12 <= file.size();) {
            const auto* p = reinterpret_cast<const unsigned char*>(file.data() + at);
            const std::size_t length = (std::size_t{p[0]} << 24) | (p[1] << 16) | (p[2] << 8) | p[3];
            const std::string type = file.substr(at + 4, 4);
            if (type != "oFFs" && (out.empty() || out.back() != type))
                out.push_back(type == "IHDR" ? type + file.substr(at + 8, 13) : type);
            at += 12 + length;
        }
        return out;
    };
    EXPECT_EQ(decoded_samples(dir / "luz.png", 255), decoded_samples(dir / "oiio.png", 255));
    EXPECT_EQ(chunks(file_bytes(dir / "luz.png")), chunks(file_bytes(dir / "oiio.png")));
}

INSTANTIATE_TEST_SUITE_P(Encodings, PngWriter, ::testing::Values(false, true),
                         [](const auto& info) { return info.param ? "linear" : "srgb"; });

TEST(ExrWriter, FloatsAreTheFilmsBitForBit) {
    Image film = encoder_film(61, 37);
    film.rgb[5] = -0.0f;
    film.rgb[6] = std::numeric_limits<float>::denorm_min();
    const auto file = own_test_dir("image", true) / "film.exr";
    write_image(file.string(), film);
    const OiioContents c = oiio_read(file.string(), 1 << 24);
    ASSERT_EQ(c.image.width, film.width);
    ASSERT_EQ(c.image.height, film.height);
    ASSERT_EQ(c.image.rgb.size(), film.rgb.size());
    EXPECT_EQ(std::memcmp(c.image.rgb.data(), film.rgb.data(), film.rgb.size() * sizeof(float)), 0);
}

TEST(ExrWriter, HalfSamplesAreTheFilmRoundedToHalf) {
    const Image film = encoder_film(61, 37);
    const auto file = own_test_dir("image", true) / "film.exr";
    write_image(file.string(), film, WriteOptions{false, 16});
    const OiioContents c = oiio_read(file.string(), 1 << 24);
    ASSERT_EQ(c.image.rgb.size(), film.rgb.size());
    for (std::size_t i = 0; i < film.rgb.size(); ++i) {
        const float expected = static_cast<float>(Imath::half(film.rgb[i]));
        ASSERT_EQ(c.image.rgb[i], expected) << "sample " << i << " of value " << film.rgb[i];  // 1e30 -> inf
    }
}

// An alpha channel (luz render --alpha's coverage): linear in every format, beside RGB that is
// what it is without one. PNG and TIFF as 8 (PNG also 16) bits, EXR the floats bit for bit.
TEST(AlphaChannel, IsWrittenLinearBesideUnchangedRgb) {
    Image film = encoder_film(29, 17);
    film.add_alpha();
    for (std::size_t p = 0; p < film.alpha.size(); ++p) film.alpha[p] = static_cast<float>(p % 10) / 9.0f;
    Image opaque = film;
    opaque.alpha.clear();
    const auto dir = own_test_dir("image", true);
    for (const char* name : {"a.png", "a16.png", "a.exr", "a.tif"}) {
        const std::string with = (dir / name).string(), without = (dir / (std::string("no_") + name)).string();
        const WriteOptions options{true, std::string(name) == "a16.png" ? 16 : 0};
        write_image(with, film, options);
        write_image(without, opaque, options);
        const Image a = read_image(with, true), b = read_image(without, true);
        EXPECT_FALSE(b.has_alpha()) << name;
        ASSERT_TRUE(a.has_alpha()) << name;
        EXPECT_EQ(a.rgb, b.rgb) << name;
        const bool exr = std::string(name) == "a.exr";
        const float levels = std::string(name) == "a16.png" ? 65535.0f : 255.0f;
        for (std::size_t p = 0; p < film.alpha.size(); ++p) {
            const float expected = exr ? film.alpha[p] : std::round(film.alpha[p] * levels) / levels;
            ASSERT_NEAR(a.alpha[p], expected, exr ? 0.0f : 1e-7f) << name << " pixel " << p;
        }
    }
}

TEST(AlphaChannel, FormatsThatCannotHoldItAreNamed) {
    for (const char* ok : {"x.png", "x.EXR", "x.tif", "x.tiff"}) EXPECT_TRUE(format_holds_alpha(ok)) << ok;
    for (const char* no : {"x.jpg", "x.jpeg", "x.ppm", "x.hdr", "x.bmp", "x"})
        EXPECT_FALSE(format_holds_alpha(no)) << no;
}

TEST(WriteOptions, BitDepthsAFormatCannotHoldAreRefusedNamingTheFile) {
    auto message = [](const std::string& path, int bits) {
        try {
            check_output_path(path, WriteOptions{false, bits});
        } catch (const UserError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_THAT(message("x.png", 32), HasSubstr("x.png: PNG holds 8 or 16 bits per sample, not 32"));
    EXPECT_THAT(message("x.exr", 8), HasSubstr("x.exr: EXR holds 16-bit half or 32-bit float samples"));
    EXPECT_THAT(message("x.jpg", 16), HasSubstr("x.jpg: this format is written with 8 bits per sample only"));
    EXPECT_EQ(message("x.png", 16), "accepted");
    EXPECT_EQ(message("x.exr", 16), "accepted");
    EXPECT_EQ(message("x.tif", 0), "accepted");
}

TEST(WriteImage, DevNullWritesNothing) { EXPECT_NO_THROW(write_image("/dev/null", encoder_film(4, 4))); }

}  // namespace
}  // namespace luz::test
