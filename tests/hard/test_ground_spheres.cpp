// A unit scene on a ground sphere of radius r centred at (0, −r, 0), the POV-Ray habit (issue 13):
// r = 1e4, 1e6, 1e8 and 1e10 with a small sphere resting on the ground and its shadow to place.
// Float cannot place that ground near the origin better than about γ(10)·r (0.6 units at 1e6),
// so the feature analysis gives these scenes spheres in double (LUZ_SPHERE_FP64, scene/features.h,
// geom/sphere_fp64.h) and the spawned rays leave by the hit point's error bound (geom/offset.h),
// not by a share of the ground's size. The kernels must then agree with the double reference as
// every image cross-check asks, on the default device, without any flag.
#include "hard_support.h"
#include "util/crosscheck.h"
#include "util/flip_floors.h"

#include "render/build_options.h"
#include "scene/features.h"
#include "util/error.h"

#include <cstdio>

namespace luz {
namespace {

struct Ground {
    const char* name;
    const char* file;
};

void PrintTo(const Ground& g, std::ostream* os) { *os << g.name; }

Scene load_hard(const char* file) {
    Scene scene = load_scene(test::source_path(std::string("tests/scenes/hard/") + file));
    validate_scene(scene);
    return scene;
}

class GroundSphere : public ::testing::TestWithParam<Ground> {};

TEST_P(GroundSphere, RendersLikeTheReference) {
    const Ground& g = GetParam();
    const Scene scene = load_hard(g.file);
    const SceneFeatures f = analyse_features(scene);
    ASSERT_TRUE(f.sphere_fp64) << g.name << ": the analysis must see that float cannot place this ground";
    EXPECT_FALSE(f.beyond_double) << f.precision_object;
    EXPECT_NE(f.precision_object.find("sphere 0"), std::string::npos) << f.precision_object;

    KernelRenderer kr(test::test_device(), scene, test::test_settings());
    EXPECT_NE(kr.program().options.find("LUZ_SPHERE_FP64"), std::string::npos)
        << "the test device has cl_khr_fp64: the scene's kernels compute its spheres in double ("
        << kr.program().options << ")";

    const test::CrossCheck x = test::cross_check(test::test_device(), scene, test::test_settings(), {}, true);
    EXPECT_TRUE(x.unexplained_pixels.empty())
        << g.name << ": " << test::format_unexplained(x.unexplained_pixels) << "\n  "
        << test::save_comparison("hard", std::string("ground-") + g.name, x.kernel, x.reference);
    EXPECT_TRUE(test::within_band_floor(x.over, x.fragile_pixels))
        << x.over << " over 1/255, " << x.fragile_pixels << " fragile";
    EXPECT_GE(x.metrics.psnr, 40.0) << g.name << ": " << x.metrics.summary();

    // The shadow is there, and where the reference puts it: ground pixels lit by ambient only
    // (the clay sphere is brighter, the background darker).
    auto shadowed = [](const Image& im) {
        std::size_t n = 0;
        for (int y = 0; y < im.height; ++y)
            for (int x = 0; x < im.width; ++x) {
                const float* p = im.pixel(x, y);
                if (std::fabs(p[0] - 0.06f) < 0.004f && std::fabs(p[1] - 0.06f) < 0.004f) ++n;  // ka·Ia = 0.6·0.1
            }
        return n;
    };
    const std::size_t ks = shadowed(x.kernel), rs = shadowed(x.reference);
    EXPECT_GT(rs, 200u) << "the scene has a shadow on the ground";
    EXPECT_TRUE(test::within_band_floor(ks > rs ? ks - rs : rs - ks, x.fragile_pixels))
        << "shadow pixels: kernels " << ks << ", reference " << rs;
    std::printf("%s: %s; %zu over 1/255 (%s); shadow pixels %zu / %zu\n", g.name, x.metrics.summary().c_str(), x.over,
                test::format_causes(x.over_causes).c_str(), ks, rs);
}

INSTANTIATE_TEST_SUITE_P(Radii, GroundSphere,
                         ::testing::Values(Ground{"r1e4", "ground-sphere-1e4.json"},
                                           Ground{"r1e6", "ground-sphere-1e6.json"},
                                           Ground{"r1e8", "ground-sphere-1e8.json"},
                                           Ground{"r1e10", "ground-sphere-1e10.json"}),
                         [](const ::testing::TestParamInfo<Ground>& p) { return std::string(p.param.name); });

// The double path is only for the scenes that need it: the catalogue's scenes keep float
// spheres (their kernels are not slower), and the kernel options say which.
TEST(SpherePrecision, OrdinaryScenesKeepFloat) {
    for (const test::CatalogueScene& cs : test::catalogue()) {
        const Scene scene = test::load_catalogue_scene(cs);
        const SceneFeatures f = analyse_features(scene);
        EXPECT_FALSE(f.sphere_fp64) << cs.name << ": " << f.precision_object;
        KernelConfig c;
        c.fp64 = true;
        for (const auto& [name, value] : kernel_defines(f, 1, 1, c)) EXPECT_NE(name, "LUZ_SPHERE_FP64") << cs.name;
    }
}

TEST(SpherePrecision, OnlyDevicesWithFp64GetTheDoublePath) {
    const SceneFeatures f = analyse_features(load_hard("ground-sphere-1e6.json"));
    ASSERT_TRUE(f.sphere_fp64);
    auto has = [&](bool fp64, bool universal) {
        KernelConfig c;
        c.fp64 = fp64;
        c.universal = universal;
        for (const auto& [name, value] : kernel_defines(f, 1, 1, c))
            if (name == "LUZ_SPHERE_FP64") return true;
        return false;
    };
    EXPECT_TRUE(has(true, false));
    EXPECT_FALSE(has(false, false)) << "no double without cl_khr_fp64 (a warning names the sphere instead)";
    EXPECT_FALSE(has(true, true))
        << "the universal kernel is the same for every scene (and does not stand in for this one)";
    // The description --verbose and luz info print names the sphere.
    bool said = false;
    for (const std::string& line : f.describe())
        said |= line.find("precision: spheres in double") == 0 && line.find("sphere 0") != std::string::npos;
    EXPECT_TRUE(said) << ::testing::PrintToString(f.describe());
}

// Radius 1e20 under a unit scene: not even double places the ground (u·r = 1e4 units), so both
// engines would render it wrong. Validation refuses it, naming the file, where in it, the ratio
// and what would work; the analysis itself still says it (for scenes made in code).
std::string refusal(const std::string& text, bool nff) {
    try {
        nff ? parse_nff_scene(text, "ground.nff") : parse_json_scene(text, "ground.json", ".");
    } catch (const UserError& e) {
        return e.what();
    }
    return "";
}

TEST(SpherePrecision, BeyondDoubleIsRefused) {
    const std::string json = R"({
  "camera": {"eye": [0, 1.5, 5], "look_at": [0, 0.5, 0], "fov": 40, "width": 16, "height": 12},
  "lights": [{"type": "point", "position": [-3, 5, 3], "intensity": 1.0}],
  "objects": [{"type": "sphere", "centre": [0, 0.7, 0], "radius": 0.7},
              {"type": "sphere", "centre": [0, -1e20, 0], "radius": 1e20}]
})";
    const std::string e = refusal(json, false);
    EXPECT_EQ(e.find("ground.json: /objects/1: sphere 1 (centre (0, -1e+20, 0), radius 1e+20) is beyond what double"),
              0u)
        << e;
    EXPECT_NE(e.find("is 2.86e+20 times the scene's smallest feature (0.7)"), std::string::npos) << e;
    EXPECT_NE(e.find("at most 7.51e+11 times (|c| + r up to 5.25e+11 here)"), std::string::npos) << e;

    // NFF names the line of the sphere's statement.
    const std::string nff =
        "v\nfrom 0 1.5 5\nat 0 0.5 0\nup 0 1 0\nangle 40\nhither 1\nresolution 16 12\n"
        "l -3 5 3\nf 0.6 0.6 0.6 0.6 0 0 0 1\ns 0 0.7 0 0.7\ns 0 -1e20 0 1e20\n";
    const std::string n = refusal(nff, true);
    EXPECT_EQ(n.find("ground.nff:11: sphere 1 "), 0u) << n;

    // Up to the ratio it names, the scene loads and gets spheres in double.
    std::string placed = json;
    const std::string ground = "[0, -1e20, 0], \"radius\": 1e20";
    placed.replace(placed.find(ground), ground.size(), "[0, -2e11, 0], \"radius\": 2e11");
    EXPECT_EQ(refusal(placed, false), "") << placed;
    const SceneFeatures f = analyse_features(parse_json_scene(placed, "ground.json", "."));
    EXPECT_TRUE(f.sphere_fp64);
    EXPECT_FALSE(f.beyond_double) << f.precision_object;
}

// A scene made in code is not validated on the way to the analysis: the analysis says it.
TEST(SpherePrecision, BeyondDoubleIsSaid) {
    Scene scene = load_hard("ground-sphere-1e4.json");
    scene.spheres[0].centre.y = -1e20;
    scene.spheres[0].radius = 1e20;
    const SceneFeatures f = analyse_features(scene);
    EXPECT_TRUE(f.sphere_fp64);
    EXPECT_TRUE(f.beyond_double);
    EXPECT_NE(f.precision_object.find("ground-sphere-1e4.json: sphere 0"), std::string::npos) << f.precision_object;
    ASSERT_TRUE(sphere_beyond_double(scene).has_value());
    EXPECT_EQ(sphere_beyond_double(scene)->index, 0u);
    EXPECT_THROW(validate_scene(scene), UserError);
}

}  // namespace
}  // namespace luz
