// luz render --alpha: the 4th channel is each pixel's coverage, the fraction of its eye rays that
// hit a surface. Checked on a sphere against the background (0 off it, 1 on it, fractions on its
// rim with --samples), the per-pixel and packet kernels and the reference agreeing bit for bit,
// and the RGB and ray counts of a render unchanged by asking for it.
#include "sphere_scene.h"
#include "util/luz_cli.h"
#include "util/test_dir.h"

#include "image/image_io.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>

namespace luz::test {
namespace {

std::filesystem::path dir() { return own_test_dir("cli", false); }

std::string sphere_scene() { return write_sphere_scene(dir()); }

Image rendered(const std::string& args, const std::string& name) {
    const LuzRun r = luz("render " + sphere_scene() + " " + args + " --quiet -o " + name);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    return read_image((dir() / name).string(), true);
}

nlohmann::json rays_of(const std::string& args) {
    const LuzRun r = luz("render " + sphere_scene() + " " + args + " --quiet --stats -o /dev/null");
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    std::string out = r.out;
    while (!out.empty() && out.back() == '\n') out.pop_back();
    return nlohmann::json::parse(out.substr(out.rfind('\n') == std::string::npos ? 0 : out.rfind('\n') + 1)).at("rays");
}

float alpha_at(const Image& image, int x, int y) { return image.alpha[static_cast<std::size_t>(y) * image.width + x]; }

TEST(Alpha, IsZeroOnTheBackgroundAndOneOnTheSphere) {
    for (const char* packets : {"on", "off"}) {
        const Image image = rendered(std::string("--alpha --packets ") + packets, std::string("a_") + packets + ".png");
        ASSERT_TRUE(image.has_alpha()) << packets;
        EXPECT_EQ(alpha_at(image, 0, 0), 0.0f) << packets;  // a corner: the background
        EXPECT_EQ(alpha_at(image, 47, 31), 0.0f) << packets;
        EXPECT_EQ(alpha_at(image, 24, 16), 1.0f) << packets;  // the middle: the sphere
        // One eye ray a pixel: nothing but 0 and 1.
        for (float a : image.alpha) ASSERT_TRUE(a == 0.0f || a == 1.0f) << a;
    }
}

TEST(Alpha, LeavesTheRgbAndTheRayCountsAsTheyWere) {
    for (const char* packets : {"on", "off"}) {
        const std::string p = std::string(" --packets ") + packets + " --samples 3";
        const Image plain = rendered(p, std::string("plain_") + packets + ".exr");
        const Image with = rendered(p + " --alpha", std::string("alpha_") + packets + ".exr");
        EXPECT_FALSE(plain.has_alpha()) << "no alpha channel unless asked for";
        ASSERT_TRUE(with.has_alpha());
        EXPECT_EQ(plain.rgb, with.rgb) << packets;
        EXPECT_EQ(rays_of(p), rays_of(p + " --alpha")) << packets;
    }
}

// N×N samples: the fraction that hit, k/N² exactly; the kernels (either kind) and the reference
// give the same values, and N² times their sum is the eye rays that hit (--stats eye_hit).
TEST(Alpha, IsTheFractionOfThePixelsSamplesThatHitInEveryEngine) {
    const Image packets = rendered("--alpha --samples 3 --packets on", "s3_packets.exr");
    const Image pixels = rendered("--alpha --samples 3 --packets off", "s3_pixels.exr");
    const Image reference = rendered("--alpha --samples 3 --engine reference", "s3_reference.exr");
    ASSERT_TRUE(packets.has_alpha() && pixels.has_alpha() && reference.has_alpha());
    EXPECT_EQ(packets.alpha, pixels.alpha);
    EXPECT_EQ(packets.alpha, reference.alpha);
    long hits = 0, partial = 0;
    for (float a : packets.alpha) {
        const float k = std::round(a * 9.0f);
        ASSERT_EQ(a, k / 9.0f) << "not a ninth: " << a;
        hits += static_cast<long>(k);
        partial += a > 0.0f && a < 1.0f;
    }
    EXPECT_GT(partial, 0) << "the sphere's rim covers pixels in part";
    EXPECT_EQ(hits, rays_of("--samples 3").at("eye_hit").get<long>());
}

// SPD corner sampling: a pixel's coverage is the mean of its four corners', on the device (the
// resolve kernel) as in the reference.
TEST(Alpha, OfCornerSampledPixelsIsTheMeanOfTheirCorners) {
    const Image kernels = rendered("--alpha --spd --width 40 --height 30", "spd.exr");
    const Image reference = rendered("--alpha --spd --width 40 --height 30 --engine reference", "spd_reference.exr");
    ASSERT_TRUE(kernels.has_alpha() && reference.has_alpha());
    EXPECT_EQ(kernels.alpha, reference.alpha);
    bool quarter = false;
    for (float a : kernels.alpha) {
        ASSERT_EQ(a * 4.0f, std::round(a * 4.0f)) << a;
        quarter = quarter || (a > 0.0f && a < 1.0f);
    }
    EXPECT_TRUE(quarter) << "the rim's pixels have corners on and off the sphere";
}

TEST(Alpha, TravelsWithTheCropAndIntoTiff) {
    const Image full = rendered("--alpha", "full.png");
    const Image crop = rendered("--alpha --crop 10,4,40,28", "crop.tif");
    ASSERT_TRUE(crop.has_alpha());
    ASSERT_EQ(crop.width, 30);
    for (int y = 0; y < crop.height; ++y)
        for (int x = 0; x < crop.width; ++x)
            ASSERT_EQ(alpha_at(crop, x, y), alpha_at(full, x + 10, y + 4)) << x << "," << y;
}

}  // namespace
}  // namespace luz::test
