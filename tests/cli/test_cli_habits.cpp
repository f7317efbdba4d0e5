// The options users of other renderers reach for first (shared/CLI.md): camera overrides,
// --samples, --max-depth, --cutoff, --crop (rendering only its region), `-o -` with --format, and
// the closing line. Each
// is checked by its effect on an image or on the ray counts, and each bad value is a one-line
// error, exit 1, that names the option first.
#include "sphere_scene.h"
#include "util/luz_cli.h"
#include "util/scenes.h"
#include "util/test_dir.h"

#include "image/image_io.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace luz::test {
namespace {

const std::string kDiffuse = quoted_source("scenes/seed/02-diffuse.json");  // centre sampling
const std::string kMirror = quoted_source("scenes/seed/07-mirror.json");

std::filesystem::path dir() { return own_test_dir("cli", false); }

Image rendered(const std::string& args, const std::string& name) {
    const LuzRun r = luz("render " + args + " --quiet -o " + name);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    return read_image((dir() / name).string());
}

nlohmann::json stats_of(const std::string& args) {
    const LuzRun r = luz("render " + args + " --quiet --stats -o /dev/null");
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    std::string out = r.out;
    while (!out.empty() && out.back() == '\n') out.pop_back();
    return nlohmann::json::parse(out.substr(out.rfind('\n') == std::string::npos ? 0 : out.rfind('\n') + 1));
}

std::string bytes_of(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A JSON scene of the test's own with the given camera (a sphere on a floor, one light).
std::string scene_with_camera(const std::string& name, const std::string& camera) {
    std::ofstream(dir() / name) << R"({"camera": )" << camera << R"(,
      "ambient": 0.1, "materials": {"m": {"kd": 0.7, "ks": 0.3, "ns": 20}},
      "lights": [{"type": "point", "position": [-3, 5, 4], "intensity": 1}],
      "objects": [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "m"},
                  {"type": "sphere", "centre": [0, 1, 0], "radius": 1, "material": "m"}]})";
    return name;
}

TEST(CliHabits, CameraOverridesEqualTheSameCameraInTheScene) {
    const std::string a = scene_with_camera(
        "a.json", R"({"eye": [0, 2, 6], "look_at": [0, 1, 0], "fov": 40, "width": 48, "height": 32})");
    const std::string b = scene_with_camera(
        "b.json",
        R"({"eye": [2, 3, 5], "look_at": [0.5, 0.8, 0], "up": [0.1, 1, 0], "fov": 55, "width": 48, "height": 32})");
    const Image overridden = rendered(a + " --eye 2,3,5 --look-at 0.5,0.8,0 --up 0.1,1,0 --fov 55", "overridden.exr");
    const Image same = rendered(b, "b.exr");
    EXPECT_EQ(overridden.rgb, same.rgb);
    EXPECT_NE(rendered(a, "a.exr").rgb, same.rgb) << "the overrides changed the image";
}

TEST(CliHabits, SamplesOneEqualsTheCentreSamplingAndNCastsNSquaredEyeRays) {
    EXPECT_EQ(rendered(kDiffuse + " --width 40 --height 30 --samples 1", "s1.exr").rgb,
              rendered(kDiffuse + " --width 40 --height 30", "default.exr").rgb);
    EXPECT_EQ(stats_of(kDiffuse + " --width 40 --height 30 --samples 3").at("rays").at("eye").get<long>(),
              40L * 30L * 9L);
}

TEST(CliHabits, MaxDepthAndCutoffPruneTheRayTree) {
    const std::string size = " --width 40 --height 30";
    EXPECT_EQ(stats_of(kMirror + size + " --max-depth 1").at("rays").at("reflected").get<long>(), 0);
    const long deep = stats_of(kMirror + size + " --max-depth 8").at("rays").at("reflected").get<long>();
    const long cut = stats_of(kMirror + size + " --max-depth 8 --cutoff 0.9").at("rays").at("reflected").get<long>();
    EXPECT_GT(deep, 0);
    EXPECT_LT(cut, deep);
}

TEST(CliHabits, CropIsTheSameRegionOfTheFullRenderBitForBit) {
    const Image full = rendered(kMirror + " --width 40 --height 30", "full.exr");
    const Image crop = rendered(kMirror + " --width 40 --height 30 --crop 5,7,29,20", "crop.exr");
    ASSERT_EQ(crop.width, 24);
    ASSERT_EQ(crop.height, 13);
    for (int y = 0; y < crop.height; ++y)
        for (int x = 0; x < crop.width; ++x)
            for (int c = 0; c < 3; ++c) ASSERT_EQ(crop.pixel(x, y)[c], full.pixel(x + 5, y + 7)[c]) << x << "," << y;
}

// The kernels render only the tiles covering the region: each sampling mode (corners need a row
// and column more), both kernels, tiles that straddle the region's edges and a packet's 4×4
// blocks cut at odd offsets; the pixels (and coverage) those of the full render bit for bit.
TEST(CliHabits, CropRendersOnlyItsRegionAndGivesTheFullRendersPixels) {
    for (const std::string& mode : {std::string(" --packets on"), std::string(" --packets off"), std::string(" --spd"),
                                    std::string(" --samples 3")}) {
        const std::string frame = write_sphere_scene(dir()) + " --width 40 --height 30 --tile 8 --alpha" + mode;
        const Image full = rendered(frame, "full.exr");
        const Image crop = rendered(frame + " --crop 5,7,29,21", "crop.exr");
        ASSERT_EQ(crop.width, 24) << mode;
        ASSERT_EQ(crop.height, 14) << mode;
        ASSERT_TRUE(crop.has_alpha()) << mode;
        for (int y = 0; y < crop.height; ++y)
            for (int x = 0; x < crop.width; ++x) {
                for (int c = 0; c < 3; ++c)
                    ASSERT_EQ(crop.pixel(x, y)[c], full.pixel(x + 5, y + 7)[c]) << mode << " " << x << "," << y;
                ASSERT_EQ(crop.alpha[y * crop.width + x], full.alpha[(y + 7) * full.width + x + 5])
                    << mode << " " << x << "," << y;
            }
    }
}

// Only the region is traced: --stats says how many pixels, its eye rays are the region's, and two
// crops that split the frame cast every kind of ray the full render casts, to the ray.
TEST(CliHabits, CropsRayCountsAreTheRegionsAndSumToTheFullFrames) {
    const std::string frame = write_sphere_scene(dir()) + " --width 40 --height 30 --samples 3";
    const nlohmann::json full = stats_of(frame);
    const nlohmann::json left = stats_of(frame + " --crop 0,0,13,30");
    const nlohmann::json right = stats_of(frame + " --crop 13,0,40,30");
    EXPECT_EQ(full.at("pixels_rendered").get<long>(), 40 * 30);
    EXPECT_EQ(left.at("pixels_rendered").get<long>(), 13 * 30);
    EXPECT_EQ(left.at("crop"), nlohmann::json::parse("[0, 0, 13, 30]"));
    EXPECT_EQ(left.at("width").get<int>(), 40) << "width and height stay the frame's";
    EXPECT_EQ(left.at("rays").at("eye").get<long>(), 13L * 30L * 9L);
    for (const char* kind : {"eye", "eye_hit", "shadow", "reflected", "refracted", "total"})
        EXPECT_EQ(left.at("rays").at(kind).get<long>() + right.at("rays").at(kind).get<long>(),
                  full.at("rays").at(kind).get<long>())
            << kind;
}

// Two devices (PoCL's CPU twice) share the region's tiles: one device's crop, file and counts.
TEST(CliHabits, CropOnTwoDevicesIsOneDevicesCrop) {
    const std::string crop = write_sphere_scene(dir()) + " --crop 3,5,45,26 --alpha --tile 8 --quiet --stats";
    const std::string two = "POCL_DEVICES='pthread pthread'";
    const LuzRun one = luz("render " + crop + " --device 0 -o one.png", two);
    const LuzRun both = luz("render " + crop + " --device all -o both.png", two);
    ASSERT_EQ(one.code, 0) << one.err;
    ASSERT_EQ(both.code, 0) << both.err;
    EXPECT_EQ(bytes_of(dir() / "one.png"), bytes_of(dir() / "both.png"));
    const nlohmann::json a = nlohmann::json::parse(one.out.substr(one.out.find('{'))),
                         b = nlohmann::json::parse(both.out.substr(both.out.find('{')));
    EXPECT_EQ(a.at("rays"), b.at("rays"));
    EXPECT_EQ(b.at("pixels_rendered").get<long>(), 42 * 21);
    EXPECT_EQ(b.at("devices").size(), 2u);
}

TEST(CliHabits, DashWritesTheFormatToStandardOutput) {
    const LuzRun r = luz("render --width 16 --height 12 -o - --format png --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
    ASSERT_EQ(luz("render --width 16 --height 12 -o file.png --quiet").code, 0);
    EXPECT_EQ(r.out.substr(1, 3), "PNG");
    EXPECT_EQ(r.out, bytes_of(dir() / "file.png"));
}

TEST(CliHabits, ClosingLineHasTheTimeAndMraysUnlessQuiet) {
    const LuzRun loud = luz("render --width 16 --height 12 -o /dev/null");
    ASSERT_EQ(loud.code, 0);
    EXPECT_NE(loud.err.find(" s, "), std::string::npos) << loud.err;
    EXPECT_NE(loud.err.find("Mrays/s)\n"), std::string::npos) << loud.err;
    EXPECT_EQ(luz("render --width 16 --height 12 -o /dev/null --quiet").err, "");
}

struct BadValue {
    const char* name;
    std::string args;
    const char* starts;  // what the line starts with after "luz: "
};
void PrintTo(const BadValue& c, std::ostream* os) { *os << c.name; }

class CliHabitsBadValue : public ::testing::TestWithParam<BadValue> {};

TEST_P(CliHabitsBadValue, IsOneLineNamingTheOptionFirst) {
    const BadValue& c = GetParam();
    const LuzRun r = luz("render --width 16 --height 12 " + c.args);
    EXPECT_EQ(r.code, 1) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind(std::string("luz: ") + c.starts, 0), 0u) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Cases, CliHabitsBadValue,
                         ::testing::Values(BadValue{"samples_zero", "--samples 0 -o /dev/null", "--samples"},
                                           BadValue{"samples_huge", "--samples 17 -o /dev/null", "--samples"},
                                           BadValue{"max_depth", "--max-depth 0 -o /dev/null", "--max-depth"},
                                           BadValue{"cutoff", "--cutoff 1.5 -o /dev/null", "--cutoff"},
                                           BadValue{"cutoff_nan", "--cutoff nan -o /dev/null", "--cutoff"},
                                           BadValue{"fov", "--fov 180 -o /dev/null", "--fov"},
                                           BadValue{"eye_two", "--eye 1,2 -o /dev/null", "--eye"},
                                           BadValue{"look_at_words", "--look-at a,b,c -o /dev/null", "--look-at"},
                                           BadValue{"up_neither", "--up x -o /dev/null", "--up"},
                                           BadValue{"crop_three", "--crop 1,2,3 -o /dev/null", "--crop"},
                                           BadValue{"crop_outside", "--crop 0,0,17,12 -o /dev/null", "--crop"},
                                           BadValue{"crop_empty", "--crop 4,4,4,8 -o /dev/null", "--crop"},
                                           BadValue{"dash_without_format", "-o -", "-o -"},
                                           BadValue{"format_with_a_file", "-o x.png --format exr", "--format"},
                                           BadValue{"dash_with_stats", "-o - --format png --stats", "--stats"},
                                           BadValue{"alpha_jpeg", "--alpha -o x.jpg", "--alpha"},
                                           BadValue{"alpha_ppm", "--alpha -o x.ppm", "--alpha"},
                                           BadValue{"alpha_hdr", "--alpha -o x.hdr", "--alpha"},
                                           BadValue{"alpha_dash_jpeg", "--alpha -o - --format jpg", "--alpha"},
                                           BadValue{"unknown_option", "--colour red -o /dev/null", "--colour"}),
                         [](const ::testing::TestParamInfo<BadValue>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace luz::test
