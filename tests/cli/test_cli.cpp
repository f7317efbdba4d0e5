// `build/luz` as a subprocess: what CLI.md promises scripts (spellings, the --stats JSON, exit
// codes with one-line messages) and what a user meets on bad options.
#include "util/luz_cli.h"
#include "util/scenes.h"
#include "util/test_dir.h"

#include "image/image_io.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace luz::test {
namespace {

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

std::string last_line(const std::string& s) {
    std::string t = s;
    while (!t.empty() && t.back() == '\n') t.pop_back();
    const auto at = t.rfind('\n');
    return at == std::string::npos ? t : t.substr(at + 1);
}

TEST(Cli, DevicesListsEveryDeviceWithItsFields) {
    const LuzRun r = luz("devices");
    EXPECT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.out.find("[0] "), std::string::npos) << r.out;
    for (const char* field :
         {"platform", "vendor", "type", "compute units", "global memory", "OpenCL C", "driver version"})
        EXPECT_NE(r.out.find(field), std::string::npos) << field << "\n" << r.out;
}

// The contract of CLI.md: the last line of stdout is one JSON object with these fields, and
// mrays_per_s = total / render / 1e6.
TEST(Cli, StatsIsOneJsonLineWithTheDocumentedFields) {
    const LuzRun r = luz("render " + quoted_source("tests/scenes/spd/tetra_s4.nff") +
                         " --spd --width 32 --height 24 -o /dev/null --stats --quiet");
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_EQ(r.err, "") << "--quiet: nothing on stderr";
    const nlohmann::json j = nlohmann::json::parse(last_line(r.out));
    EXPECT_EQ(j.at("engine"), "kernels");
    EXPECT_TRUE(j.at("device").is_string());
    EXPECT_EQ(j.at("width"), 32);
    EXPECT_EQ(j.at("height"), 24);
    const auto& rays = j.at("rays");
    EXPECT_EQ(rays.at("eye").get<long>(), 33L * 25L) << "SPD corner rays: (W+1)(H+1)";
    long sum = 0;
    for (const char* k : {"eye", "shadow", "reflected", "refracted"}) sum += rays.at(k).get<long>();
    EXPECT_EQ(rays.at("total").get<long>(), sum);
    EXPECT_LE(rays.at("eye_hit").get<long>(), rays.at("eye").get<long>());
    for (const char* k : {"load", "bvh", "build", "render"}) EXPECT_GE(j.at("seconds").at(k).get<double>(), 0.0) << k;
    const double render = j.at("seconds").at("render").get<double>();
    ASSERT_GT(render, 0.0);
    EXPECT_NEAR(j.at("mrays_per_s").get<double>(), static_cast<double>(sum) / render / 1e6, 1e-9 * sum / render);
}

TEST(Cli, ReferenceEngineCountsTheSameEyeRays) {
    const LuzRun r = luz("render " + quoted_source("scenes/seed/02-diffuse.json") +
                         " --width 40 --height 30 -o /dev/null --stats --quiet --engine reference");
    ASSERT_EQ(r.code, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(last_line(r.out));
    EXPECT_EQ(j.at("engine"), "reference");
    EXPECT_EQ(j.at("rays").at("eye").get<long>(), 40L * 30L);
}

// The PNG holds the film that the same render writes as linear float EXR, sRGB-encoded and
// rounded to 8 bits (image_io.h), at the size asked for.
TEST(Cli, RenderWritesThePngItNames) {
    const LuzRun png = luz("render --width 32 --height 24 -o small.png");
    ASSERT_EQ(png.code, 0) << png.err;
    EXPECT_NE(png.err.find("wrote small.png"), std::string::npos) << png.err;
    const LuzRun exr = luz("render --width 32 --height 24 -o small.exr --quiet");
    ASSERT_EQ(exr.code, 0) << exr.err;
    const std::filesystem::path dir = own_test_dir("cli", false);
    const Image encoded = read_image((dir / "small.png").string(), true);
    const Image film = read_image((dir / "small.exr").string());
    ASSERT_EQ(encoded.width, 32);
    ASSERT_EQ(encoded.height, 24);
    ASSERT_EQ(film.rgb.size(), encoded.rgb.size());
    std::size_t wrong = 0, lit = 0;
    for (std::size_t i = 0; i < film.rgb.size(); ++i) {
        const long byte = std::lround(255.0f * encoded.rgb[i]);
        wrong += byte != std::lround(255.0f * srgb_encode(std::clamp(film.rgb[i], 0.0f, 1.0f)));
        lit += byte > 0;
    }
    EXPECT_EQ(wrong, 0u) << "of " << film.rgb.size() << " channel values";
    EXPECT_GT(lit, film.rgb.size() / 2) << "the default scene fills the frame";
}

// --linear: the PNG holds round(255·clamp(c, 0, 1)) of the film instead of its sRGB encoding.
TEST(Cli, LinearPngHoldsTheLinearValues) {
    ASSERT_EQ(luz("render --width 16 --height 12 -o linear.png --linear --quiet").code, 0);
    ASSERT_EQ(luz("render --width 16 --height 12 -o film.exr --quiet").code, 0);
    const std::filesystem::path dir = own_test_dir("cli", false);
    const Image png = read_image((dir / "linear.png").string(), true), film = read_image((dir / "film.exr").string());
    ASSERT_EQ(png.rgb.size(), film.rgb.size());
    std::size_t wrong = 0;
    for (std::size_t i = 0; i < film.rgb.size(); ++i)
        wrong += std::lround(255.0f * png.rgb[i]) != std::lround(255.0f * std::clamp(film.rgb[i], 0.0f, 1.0f));
    EXPECT_EQ(wrong, 0u) << "of " << film.rgb.size() << " channel values";
}

// --dump-kernel: the source the device compiled, headed by the scene and the build options that
// --verbose prints; --general turns every feature on.
TEST(Cli, DumpKernelWritesTheSourceWithItsOptions) {
    for (const bool general : {false, true}) {
        // The general kernel of the default scene: the program (render-only, packets on a CPU)
        // that EngineDevice.GeneralKernelRendersTheSameImage builds, so that a cold suite
        // compiles one general kernel for both tests instead of two (its per-pixel kernel of
        // 02-diffuse was 44 s of the cold suite's compiles, built for this test alone).
        const std::string scene = general ? std::string() : quoted_source("scenes/seed/02-diffuse.json");
        const LuzRun r = luz("render " + scene + " --width 8 --height 6 -o /dev/null --verbose --dump-kernel k.cl" +
                             (general ? " --general" : ""));
        ASSERT_EQ(r.code, 0) << r.err;
        std::ifstream in(own_test_dir("cli", false) / "k.cl");
        std::string scene_line, options_line;
        std::getline(in, scene_line);
        std::getline(in, options_line);
        EXPECT_NE(scene_line.find(general ? "<default>" : "02-diffuse.json"), std::string::npos) << scene_line;
        const std::string options = options_line.substr(options_line.find(": ") + 2);
        EXPECT_NE(r.err.find("build options: " + options + "\n"), std::string::npos) << options_line << "\n" << r.err;
        EXPECT_EQ(options.find("LUZ_HAS_REFRACTION") != std::string::npos, general) << options;
        EXPECT_NE(options.find("LUZ_HAS_CONES=1"), std::string::npos) << options;
        const std::string source((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        EXPECT_NE(source.find("__kernel void luz_render"), std::string::npos);
    }
}

// --engine reference --threads N: the image does not depend on the number of threads.
TEST(Cli, ReferenceThreadsChangeNothing) {
    for (const char* t : {"1", "3"})
        ASSERT_EQ(luz("render " + quoted_source("scenes/seed/07-mirror.json") +
                      " --width 40 --height 30 --engine reference --quiet --threads " + t + " -o t" + t + ".exr")
                      .code,
                  0);
    const std::filesystem::path dir = own_test_dir("cli", false);
    EXPECT_EQ(read_image((dir / "t1.exr").string()).rgb, read_image((dir / "t3.exr").string()).rgb);
}

// A user error: exit 1 and one line on stderr that says what is wrong.
struct UserErrorCase {
    const char* name;
    std::string args;
    const char* says;
};

void PrintTo(const UserErrorCase& c, std::ostream* os) { *os << c.name; }

class CliUserError : public ::testing::TestWithParam<UserErrorCase> {};

TEST_P(CliUserError, ExitsWithOneLine) {
    const UserErrorCase& c = GetParam();
    const LuzRun r = luz(c.args);
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_EQ(lines(r.err), 1u) << r.err;
    EXPECT_NE(r.err.find(c.says), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliUserError,
    ::testing::Values(
        UserErrorCase{"unknown_device", "render --device no-such-device -o /dev/null", "no-such-device"},
        UserErrorCase{"unknown_command", "rendr", "unknown command 'rendr'"},
        UserErrorCase{"quiet_and_verbose", "render --quiet --verbose -o /dev/null", "excludes"},
        UserErrorCase{"zero_width", "render --width 0 -o /dev/null", "--width"},
        UserErrorCase{"output_is_a_directory", "render -o . --width 8 --height 8", "is a directory"},
        UserErrorCase{"output_folder_missing", "render -o no-such-folder/x.png --width 8 --height 8", "does not exist"},
        UserErrorCase{"missing_scene", "render no-such-scene.json -o /dev/null", "no-such-scene.json"},
        UserErrorCase{"unknown_extension", "info " + quoted_source("tests/scenes/hard/README.md"), "README.md"},
        UserErrorCase{"bad_min_psnr", "verify --min-psnr nan --pixels 10", "positive number"}),
    [](const ::testing::TestParamInfo<UserErrorCase>& p) { return std::string(p.param.name); });

// A kernel that does not compile: exit 2, and the build log names the file and line of the
// error (the #line markers of the embedded fragments survive LUZ_KERNEL_DIR).
TEST(Cli, BrokenKernelPrintsTheBuildLogWithFileAndLine) {
    namespace fs = std::filesystem;
    const fs::path dir = own_test_dir("cli", false) / "broken-kernels";
    fs::remove_all(dir);
    fs::copy(source_path("kernels"), dir, fs::copy_options::recursive);
    {
        std::ofstream f(dir / "shade" / "lighting.h", std::ios::app);
        f << "\n#error deliberately broken by test_cli\n";
    }
    const LuzRun r =
        luz("render --width 8 --height 8 -o /dev/null --no-cache", "LUZ_KERNEL_DIR=" + quoted(dir.string()));
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_NE(r.err.find("kernels/shade/lighting.h:"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("deliberately broken by test_cli"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace luz::test
