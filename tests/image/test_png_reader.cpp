// PNG textures are read by libpng itself (a textured scene no longer loads OpenImageIO): the
// texels must be what OpenImageIO's reader gave, for every kind of PNG a texture may be.
#include "image/image_files.h"

#include "image/encoding.h"
#include "image/file_error.h"
#include "image/image_io.h"
#include "image/oiio_codec.h"
#include "image/png_file.h"
#include "util/error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <png.h>

#include <cstring>
#include <random>
#include <vector>

namespace luz::test {
namespace {

bool same_floats(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height && a.rgb.size() == b.rgb.size() &&
           std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)) == 0;
}

struct Variant {
    const char* name;
    png_uint_32 format;  // libpng's simplified-API format of the file written
};

// A PNG of the given format by libpng's simplified writer, from seeded samples (16-bit formats
// are the PNG_FORMAT_FLAG_LINEAR ones; a colour-mapped one gets a palette).
std::filesystem::path make_png(const std::filesystem::path& dir, const Variant& v, int w, int h) {
    png_image image;
    std::memset(&image, 0, sizeof image);
    image.version = PNG_IMAGE_VERSION;
    image.width = static_cast<png_uint_32>(w);
    image.height = static_cast<png_uint_32>(h);
    image.format = v.format;
    const bool colour_mapped = (v.format & PNG_FORMAT_FLAG_COLORMAP) != 0;
    std::mt19937 rng(11);
    std::vector<png_byte> colormap;
    if (colour_mapped) {
        image.colormap_entries = 16;
        colormap.resize(16 * 3);
        for (png_byte& b : colormap) b = static_cast<png_byte>(rng());
    }
    std::vector<png_byte> pixels(PNG_IMAGE_SIZE(image));
    for (png_byte& b : pixels) b = static_cast<png_byte>(colour_mapped ? rng() % 16 : rng());
    const auto file = dir / (std::string(v.name) + ".png");
    EXPECT_TRUE(
        png_image_write_to_file(&image, file.c_str(), 0, pixels.data(), 0, colour_mapped ? colormap.data() : nullptr))
        << image.message;
    return file;
}

void PrintTo(const Variant& v, std::ostream* os) { *os << v.name; }

class PngReaderVariant : public ::testing::TestWithParam<Variant> {};

TEST_P(PngReaderVariant, TexelsAreOpenImageIOs) {
    const auto file = make_png(own_test_dir("image", true), GetParam(), 37, 23);
    const PngContents luz = read_png(file.string(), 1 << 24);
    const OiioContents oiio = oiio_read(file.string(), 1 << 24);
    EXPECT_TRUE(same_floats(luz.image, oiio.image));
    EXPECT_EQ(luz.bit_depth == 8, oiio.is_8bit);
}

INSTANTIATE_TEST_SUITE_P(Kinds, PngReaderVariant,
                         ::testing::Values(Variant{"rgb8", PNG_FORMAT_RGB}, Variant{"grey8", PNG_FORMAT_GRAY},
                                           Variant{"bgr8", PNG_FORMAT_BGR}, Variant{"palette", PNG_FORMAT_RGB_COLORMAP},
                                           Variant{"rgb16", PNG_FORMAT_LINEAR_RGB},
                                           Variant{"grey16", PNG_FORMAT_LINEAR_Y}),
                         [](const auto& info) { return std::string(info.param.name); });

// OpenImageIO premultiplied colour by alpha; a texture's alpha is not colour in Luz (scene-format.md:
// "alpha is dropped"), so the colour channels are read as stored, and the alpha apart from them
// (Image::alpha, what the tests of luz render --alpha read).
TEST(PngReader, AlphaIsReadApartNotMultipliedIn) {
    const auto dir = own_test_dir("image", true);
    const PngContents rgba = read_png(make_png(dir, {"rgba8", PNG_FORMAT_RGBA}, 37, 23).string(), 1 << 24);
    const PngContents grey_alpha = read_png(make_png(dir, {"ga8", PNG_FORMAT_GA}, 37, 23).string(), 1 << 24);
    // The same seeded bytes as RGB would be a different image: compare against the stored samples.
    std::mt19937 rng(11);
    std::vector<png_byte> stored(37 * 23 * 4);
    for (png_byte& b : stored) b = static_cast<png_byte>(rng());
    for (std::size_t p = 0; p < 37 * 23; ++p)
        for (int c = 0; c < 3; ++c) ASSERT_EQ(rgba.image.rgb[p * 3 + c], stored[p * 4 + c] * (1.0f / 255.0f)) << p;
    ASSERT_TRUE(rgba.has_alpha && rgba.image.has_alpha());
    for (std::size_t p = 0; p < 37 * 23; ++p) ASSERT_EQ(rgba.image.alpha[p], stored[p * 4 + 3] * (1.0f / 255.0f)) << p;
    rng.seed(11);
    std::vector<png_byte> stored_ga(37 * 23 * 2);
    for (png_byte& b : stored_ga) b = static_cast<png_byte>(rng());
    for (std::size_t p = 0; p < 37 * 23; ++p)
        for (int c = 0; c < 3; ++c) ASSERT_EQ(grey_alpha.image.rgb[p * 3 + c], stored_ga[p * 2] * (1.0f / 255.0f)) << p;
    ASSERT_TRUE(grey_alpha.image.has_alpha());
    for (std::size_t p = 0; p < 37 * 23; ++p)
        ASSERT_EQ(grey_alpha.image.alpha[p], stored_ga[p * 2 + 1] * (1.0f / 255.0f)) << p;
}

TEST(PngReader, TheRepositorysTexturesReadAsOpenImageIOReadThem) {
    for (const char* texture : {"scenes/textures/tiles.png", "tests/scenes/models/spot_texture.png"}) {
        const std::string path = std::string(LUZ_SOURCE_DIR) + "/" + texture;
        const Image old_way = [&] {
            Image i = oiio_read(path, 1 << 24).image;  // 8-bit files: sRGB-decoded, as before
            for (float& v : i.rgb) v = srgb_decode(v);
            return i;
        }();
        EXPECT_TRUE(same_floats(read_image(path), old_way)) << texture;
    }
}

// A 16-bit PNG is sRGB-encoded like an 8-bit one (and like Luz's own --bit-depth 16 output).
TEST(PngReader, SixteenBitFilesAreSrgbDecodedToo) {
    const auto file = make_png(own_test_dir("image", true), {"rgb16", PNG_FORMAT_LINEAR_RGB}, 9, 7);
    const Image raw = read_png(file.string(), 1 << 24).image;
    const Image decoded = read_image(file.string());
    ASSERT_EQ(decoded.rgb.size(), raw.rgb.size());
    for (std::size_t i = 0; i < raw.rgb.size(); ++i) ASSERT_EQ(decoded.rgb[i], srgb_decode(raw.rgb[i]));
    EXPECT_TRUE(same_floats(read_image(file.string(), true), raw));
}

TEST(PngReader, ABrokenFileIsAnErrorNamingIt) {
    const auto dir = own_test_dir("image", true);
    const auto file = make_png(dir, {"rgb8", PNG_FORMAT_RGB}, 37, 23);
    const std::string bytes = file_bytes(file);
    write_bytes(dir / "cut.png", bytes.substr(0, bytes.size() / 2));
    try {
        read_image((dir / "cut.png").string());
        FAIL() << "a truncated PNG was read";
    } catch (const UserError& e) {
        EXPECT_THAT(e.what(), ::testing::StartsWith((dir / "cut.png").string() + ": cannot read image: "));
    }
}

TEST(PngReader, TooManyPixelsIsRefusedBeforeReadingThem) {
    const auto file = make_png(own_test_dir("image", true), {"rgb8", PNG_FORMAT_RGB}, 37, 23);
    EXPECT_THROW(read_png(file.string(), 37 * 23 - 1), ImageFileError);
    EXPECT_NO_THROW(read_png(file.string(), 37 * 23));
}

}  // namespace
}  // namespace luz::test
