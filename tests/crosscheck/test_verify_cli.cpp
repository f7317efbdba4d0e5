// `luz verify` as a user runs it: build/luz as a subprocess (its path from CMake:
// $<TARGET_FILE:luz>), on the test device, with its kernel-binary cache under
// LUZ_TEST_OUTPUT_DIR. Exit codes: 0 when the kernels agree with the reference, 3 when a
// deliberately broken copy of kernels/ (LUZ_KERNEL_DIR, tests/util/mutations.h) is in use,
// 1 for a scene that does not exist, a device that does not exist, or a bad option.
#include "util/luz_cli.h"
#include "util/mutations.h"
#include "util/scenes.h"
#include "util/test_dir.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

namespace luz {
namespace {

using test::luz;
using test::LuzRun;
using test::quoted;

std::string scene(const std::string& relative) { return test::quoted_source(relative); }

TEST(VerifyCli, PassesOnTheTestDevice) {
    const LuzRun r = luz("verify " + scene("scenes/seed/02-diffuse.json") + " --device cpu --pixels 400 --quiet");
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("max abs error"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("worst pixels"), std::string::npos) << r.out;
    // both floors printed (host/verify/sample_floors.h)
    EXPECT_NE(r.out.find("over the sample (floor "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find(", explained or not)"), std::string::npos) << r.out;
}

// SPD balls_s4 is where a plain PSNR verdict failed correct kernels (docs/crosscheck.md: 1.2 % of
// its pixels legitimately differ, deep in the mirror trees); every one of them must be explained.
TEST(VerifyCli, PassesOnTheChaoticMirrorScene) {
    const LuzRun r =
        luz("verify " + scene("tests/scenes/spd/balls_s4.nff") + " --spd --device cpu --pixels 1000 --quiet");
    EXPECT_EQ(r.code, 0) << r.out << r.err;
    EXPECT_NE(r.out.find("over 1/255 and not fragile: 0"), std::string::npos) << r.out;
}

// Every deliberate bug of tests/util/mutations.h, on the scene where it shows, with verify's
// default 1,000 sampled pixels: docs/crosscheck.md's study found every one caught on 200 of 200
// seeds at that size.
class VerifyCliBroken : public ::testing::TestWithParam<test::Mutation> {};

TEST_P(VerifyCliBroken, FailsWithExitCode3) {
    const test::Mutation& m = GetParam();
    const std::string dir = test::broken_kernels(m);
    const LuzRun r =
        luz("verify " + scene(test::mutation_scene_path(m)) + " --device cpu --quiet", "LUZ_KERNEL_DIR=" + quoted(dir));
    EXPECT_EQ(r.code, 3) << m.name << " (" << m.what << ")\n" << r.out << r.err;
    EXPECT_NE(r.out.find("FAIL"), std::string::npos) << r.out;
}

INSTANTIATE_TEST_SUITE_P(Mutations, VerifyCliBroken, ::testing::ValuesIn(test::mutations()),
                         [](const ::testing::TestParamInfo<test::Mutation>& p) { return p.param.name; });

// The floors no explanation excuses (host/verify/sample_floors.h), on a case where the fragility
// probe alone passes a wrong image. A unit scene on a ground polygon 2e8 across (what a mesh user
// writes where a POV-Ray user writes a ground sphere, issue 13) rendered by float kernels: here
// the universal kernel, float for every scene (as every kernel is on a device without fp64).
// Their watertight test cannot hold vertices at 1e8 around a ray from near the origin: they lose
// the ground in about half its pixels and the shadow in all of them. The probe models the kernels
// that made the image (float here: the program has no LUZ_TRIANGLE_FP64), and within float
// rounding of the float ground lies a decision under nearly every pixel, so it explains every
// pixel over 1/255 away: its verdict alone is PASS, which verify prints. The floors (the share of
// pixels over 1/255, the PSNR over the sample) fail the image whatever the probe says. The
// scene's own kernels compute its triangles in double (LUZ_TRIANGLE_FP64,
// tests/hard/test_ground_polygons.cpp) and pass both.
TEST(VerifyCli, FloorsFailWhatTheProbeExplainsAway) {
    const std::string file = (test::own_test_dir("cli", true) / "ground-polygon-1e8.json").string();
    std::ofstream(file) << R"({
  "camera": {"eye": [0, 1.5, 5], "look_at": [0, 0.5, 0], "fov": 40, "width": 160, "height": 120},
  "background": 0.05, "ambient": 0.1,
  "materials": {"ground": {"ka": 0.6, "kd": 0.6, "ks": 0}, "clay": {"ka": [0.8, 0.5, 0.3], "kd": [0.8, 0.5, 0.3], "ks": 0}},
  "lights": [{"type": "point", "position": [-3, 5, 3], "intensity": 1.0}],
  "objects": [{"type": "polygon", "vertices": [[-1e8, 0, -1e8], [-1e8, 0, 1e8], [1e8, 0, 1e8], [1e8, 0, -1e8]], "material": "ground"},
              {"type": "sphere", "centre": [0, 0.7, 0], "radius": 0.7, "material": "clay"}]
})";
    const LuzRun r = luz("verify " + quoted(file) + " --device cpu --quiet --universal");
    EXPECT_EQ(r.code, 3) << r.out << r.err;
    EXPECT_NE(r.out.find("over 1/255 and not fragile: 0 (must be 0)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the fragility probe alone: PASS"), std::string::npos)
        << "the probe explains every differing pixel away: without the floors verify would pass\n"
        << r.out;
    EXPECT_NE(r.out.find("over a floor no fragile decision excuses: too many pixels differ"), std::string::npos)
        << r.out;
    EXPECT_NE(r.out.find("\nFAIL\n"), std::string::npos) << r.out;
    const LuzRun own = luz("verify " + quoted(file) + " --device cpu --quiet");
    EXPECT_EQ(own.code, 0) << own.out << own.err;
    EXPECT_NE(own.out.find("the fragility probe alone: PASS"), std::string::npos) << own.out;
}

// A ground polygon of half-size 1e15 under a unit scene is beyond what double places, as such a
// ground sphere is: refused before anything renders, naming the file, the object, the triangle
// and what would work (exit 1).
TEST(VerifyCli, TriangleBeyondDoubleIsRefused) {
    const std::string file = (test::own_test_dir("cli", true) / "ground-polygon-1e15.json").string();
    std::ofstream(file) << R"({
  "camera": {"eye": [0, 1.5, 5], "look_at": [0, 0.5, 0], "fov": 40, "width": 160, "height": 120},
  "lights": [{"type": "point", "position": [-3, 5, 3], "intensity": 1.0}],
  "objects": [{"type": "sphere", "centre": [0, 0.7, 0], "radius": 0.7},
              {"type": "polygon", "vertices": [[-1e15, 0, -1e15], [-1e15, 0, 1e15], [1e15, 0, 1e15], [1e15, 0, -1e15]]}]
})";
    const LuzRun r = luz("verify " + quoted(file) + " --device cpu --quiet");
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("ground-polygon-1e15.json: /objects/1: mesh 0 triangle 0 (longest edge 2.83e+15) is beyond "
                         "what double precision can place"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

// A ground sphere of radius 1e20 under a unit scene is beyond what double places: refused
// before anything renders, naming the file, the object and what would work (exit 1).
TEST(VerifyCli, SphereBeyondDoubleIsRefused) {
    const std::string file = (test::own_test_dir("cli", true) / "ground-sphere-1e20.json").string();
    std::ofstream(file) << R"({
  "camera": {"eye": [0, 1.5, 5], "look_at": [0, 0.5, 0], "fov": 40, "width": 160, "height": 120},
  "lights": [{"type": "point", "position": [-3, 5, 3], "intensity": 1.0}],
  "objects": [{"type": "sphere", "centre": [0, -1e20, 0], "radius": 1e20},
              {"type": "sphere", "centre": [0, 0.7, 0], "radius": 0.7}]
})";
    const LuzRun r = luz("verify " + quoted(file) + " --device cpu --quiet");
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("ground-sphere-1e20.json: /objects/0: sphere 0 "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("beyond what double precision can place"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

TEST(VerifyCli, MissingSceneIsAUserError) {
    const LuzRun r =
        luz("verify " + quoted(std::string(LUZ_TEST_OUTPUT_DIR) + "/no-such-scene.json") + " --device cpu --quiet");
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("no-such-scene.json"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

TEST(VerifyCli, UnknownDeviceIsAUserError) {
    const LuzRun r = luz("verify " + scene("scenes/seed/02-diffuse.json") + " --device no-such-device --quiet");
    EXPECT_EQ(r.code, 1) << r.out << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one line: " << r.err;
}

TEST(VerifyCli, BadPixelCountIsAUserError) {
    const LuzRun r = luz("verify " + scene("scenes/seed/02-diffuse.json") + " --device cpu --pixels 0 --quiet");
    EXPECT_EQ(r.code, 1) << r.out << r.err;
}

}  // namespace
}  // namespace luz
