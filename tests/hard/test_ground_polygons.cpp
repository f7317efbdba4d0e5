// A unit scene on a ground polygon (two triangles) of half-size h centred under it (issue 13,
// the triangles' case of the ground spheres, test_ground_spheres.cpp): h = 1e4 (float places it), 1e5, 1e6 and 1e8 with
// a small sphere resting on the ground and its shadow to place. Float's watertight test and its
// barycentric hit point err by about u times the vertices' coordinates (units at h = 1e8: half
// the ground and the shadow were lost), so the feature analysis gives the scenes whose largest
// triangle is too many times the other objects' smallest feature triangles in double
// (LUZ_TRIANGLE_FP64, scene/features.h, geom/triangle_fp64.h). The kernels must then agree with
// the double reference as every image cross-check asks, on the default device, without any flag;
// and no ordinary scene gets the double path.
#include "hard_support.h"
#include "scene/user_error.h"
#include "util/crosscheck.h"
#include "util/flip_floors.h"

#include "render/build_options.h"
#include "render/device_program.h"
#include "scene/features.h"

#include <cstdio>

#include <glm/gtc/matrix_transform.hpp>

namespace luz {
namespace {

struct GroundPolygon {
    const char* name;
    const char* file;
    bool needs_double;  // what the analysis must say (docs/error-bounds.md: the measured threshold)
};

void PrintTo(const GroundPolygon& g, std::ostream* os) { *os << g.name; }

Scene load_hard(const char* file) {
    Scene scene = load_scene(test::source_path(std::string("tests/scenes/hard/") + file));
    validate_scene(scene);
    return scene;
}

bool defines(const SceneFeatures& f, const KernelConfig& c, const char* name) {
    for (const auto& [n, value] : kernel_defines(f, 1, 1, c))
        if (n == name) return true;
    return false;
}

class GroundPolygonCase : public ::testing::TestWithParam<GroundPolygon> {};

TEST_P(GroundPolygonCase, RendersLikeTheReference) {
    const GroundPolygon& g = GetParam();
    const Scene scene = load_hard(g.file);
    const SceneFeatures f = analyse_features(scene);
    EXPECT_FALSE(f.sphere_fp64) << f.precision_object;
    ASSERT_EQ(f.triangle_fp64, g.needs_double) << g.name << ": " << f.triangle_precision_object;
    EXPECT_FALSE(f.triangle_beyond_double) << f.triangle_precision_object;

    KernelRenderer kr(test::test_device(), scene, test::test_settings());
    EXPECT_EQ(kr.program().options.find("LUZ_TRIANGLE_FP64") != std::string::npos, g.needs_double)
        << "the test device has cl_khr_fp64: the scene's kernels compute its triangles in double exactly where the "
           "analysis asks ("
        << kr.program().options << ")";

    const test::CrossCheck x = test::cross_check(test::test_device(), scene, test::test_settings(), {}, true);
    EXPECT_TRUE(x.unexplained_pixels.empty())
        << g.name << ": " << test::format_unexplained(x.unexplained_pixels) << "\n  "
        << test::save_comparison("hard", std::string("ground-polygon-") + g.name, x.kernel, x.reference);
    EXPECT_TRUE(test::within_band_floor(x.over, x.fragile_pixels))
        << x.over << " over 1/255, " << x.fragile_pixels << " fragile";
    EXPECT_GE(x.metrics.psnr, 40.0) << g.name << ": " << x.metrics.summary();

    // The ground is there (lit pixels below the horizon) and the shadow where the reference puts
    // it: ground pixels lit by ambient only (ka·Ia = 0.06; the clay is brighter, the sky darker).
    auto count = [](const Image& im, bool shadow) {
        std::size_t n = 0;
        for (int y = 0; y < im.height; ++y)
            for (int x = 0; x < im.width; ++x) {
                const float* p = im.pixel(x, y);
                const bool grey = std::fabs(p[0] - p[2]) < 1e-3f;
                if (shadow ? std::fabs(p[0] - 0.06f) < 0.004f && std::fabs(p[1] - 0.06f) < 0.004f
                           : grey && p[0] > 0.07f)
                    ++n;
            }
        return n;
    };
    const std::size_t ks = count(x.kernel, true), rs = count(x.reference, true);
    const std::size_t kg = count(x.kernel, false), rg = count(x.reference, false);
    EXPECT_GT(rs, 200u) << "the scene has a shadow on the ground";
    EXPECT_GT(rg, 4000u) << "the ground fills the lower part of the view";
    EXPECT_TRUE(test::within_band_floor(ks > rs ? ks - rs : rs - ks, x.fragile_pixels))
        << "shadow pixels: kernels " << ks << ", reference " << rs;
    EXPECT_TRUE(test::within_band_floor(kg > rg ? kg - rg : rg - kg, x.fragile_pixels))
        << "lit ground pixels: kernels " << kg << ", reference " << rg;
    std::printf("%s: %s; %zu over 1/255 (%s); shadow pixels %zu / %zu, lit ground %zu / %zu\n", g.name,
                x.metrics.summary().c_str(), x.over, test::format_causes(x.over_causes).c_str(), ks, rs, kg, rg);
}

INSTANTIATE_TEST_SUITE_P(HalfSizes, GroundPolygonCase,
                         ::testing::Values(GroundPolygon{"h1e4", "ground-polygon-1e4.json", false},
                                           GroundPolygon{"h1e5", "ground-polygon-1e5.json", true},
                                           GroundPolygon{"h1e6", "ground-polygon-1e6.json", true},
                                           GroundPolygon{"h1e8", "ground-polygon-1e8.json", true},
                                           // the ground a unit tile an instance scales by 1e8: judged
                                           // in world space, tested in double in the tile's space
                                           GroundPolygon{"instanced_h1e8", "ground-instanced-1e8.json", true}),
                         [](const ::testing::TestParamInfo<GroundPolygon>& p) { return std::string(p.param.name); });

// The instanced ground with float triangles (the universal kernel, float for every scene, as the
// kernels are on a device without fp64): what the double path is for. The probe models those
// float kernels, so it calls most of the differing pixels fragile (the float ground is nowhere
// near its double place), but the image is far from the reference's: the shadow is misplaced
// and the PSNR under what any correct scene reaches.
TEST(GroundInstance, FloatKernelsMisplaceIt) {
    const Scene scene = load_hard("ground-instanced-1e8.json");
    RenderSettings settings = test::test_settings();
    settings.kernel.universal = true;
    ProbeOptions float_kernels;
    float_kernels.kernel_sphere_fp64 = false;
    const test::CrossCheck x = test::cross_check(test::test_device(), scene, settings, float_kernels, true);
    std::printf("float kernels: %s; %zu over 1/255, %zu fragile, %zu unexplained\n", x.metrics.summary().c_str(),
                x.over, x.fragile_pixels, x.unexplained_pixels.size());
    EXPECT_LT(x.metrics.psnr, 35.0) << x.metrics.summary() << "\n  "
                                    << test::save_comparison("hard", "ground-instanced-float", x.kernel, x.reference);
    EXPECT_FALSE(test::within_band_floor(x.over, x.fragile_pixels))
        << x.over << " over 1/255, " << x.fragile_pixels << " fragile";
}

// An instance is judged in world space: the tile scaled by 1e4 is float (ratio 4e4), by 1e8 double
// (4e8), and the description names the instance; an instanced object is a feature to a world
// ground as a world mesh is (a unit tile drawn at 0.7 under a world ground polygon of half-size
// 1e8, no sphere: the ground gets double against the instance's size).
TEST(TrianglePrecision, InstancesAreJudgedInWorldSpace) {
    Scene scene = load_hard("ground-instanced-1e8.json");
    ASSERT_EQ(scene.instances.size(), 1u);
    const SceneFeatures at_1e8 = analyse_features(scene);
    EXPECT_TRUE(at_1e8.triangle_fp64);
    EXPECT_NE(at_1e8.triangle_precision_object.find("ground-instanced-1e8.json: instance 0 (of \"tile\") triangle "),
              std::string::npos)
        << at_1e8.triangle_precision_object;
    EXPECT_NE(at_1e8.triangle_precision_object.find("(longest edge 2.83e+08: 4.04e+08 times the smallest feature of "
                                                    "the other objects, 0.7)"),
              std::string::npos)
        << at_1e8.triangle_precision_object;
    // Rotated and mirrored the same: the stretch of a rotation times a uniform scale is the scale.
    const glm::dmat4 scale = scene.instances[0].to_world;
    scene.instances[0].to_world = glm::rotate(glm::dmat4(1.0), 0.7, glm::normalize(dvec3(1, 2, 3))) *
                                  glm::scale(glm::dmat4(1.0), dvec3(-1, 1, 1)) * scale;
    EXPECT_NE(analyse_features(scene).triangle_precision_object.find("(longest edge 2.83e+08: 4.04e+08 times"),
              std::string::npos)
        << analyse_features(scene).triangle_precision_object;
    scene.instances[0].to_world = glm::scale(glm::dmat4(1.0), dvec3(1e4));
    EXPECT_FALSE(analyse_features(scene).triangle_fp64) << analyse_features(scene).triangle_precision_object;
    // A non-uniform scale: the tile's longest edge (its diagonal, 2.83) stretched at most by 1e8.
    scene.instances[0].to_world = glm::scale(glm::dmat4(1.0), dvec3(1e8, 1, 1));
    EXPECT_TRUE(analyse_features(scene).triangle_fp64);

    Scene small = load_hard("ground-polygon-1e8.json");
    small.spheres.clear();
    small.prototypes = scene.prototypes;
    Instance in;
    in.to_world = glm::translate(glm::dmat4(1.0), dvec3(0, 0.5, 0)) * glm::scale(glm::dmat4(1.0), dvec3(0.25));
    small.instances.push_back(in);
    const SceneFeatures f = analyse_features(small);
    EXPECT_TRUE(f.triangle_fp64) << "the world ground against the instance's size";
    EXPECT_NE(f.triangle_precision_object.find(": mesh 0 triangle "), std::string::npos) << f.triangle_precision_object;
}

// A mesh of 1e-3 edges at coordinates of 30 renders right in float (its triangles are the size
// of the features they are placed against): a criterion on the vertices' magnitude would flag
// it, the triangle's own size does not.
Scene small_mesh_far_out() {
    Scene scene = load_hard("ground-sphere-1e4.json");  // camera, light and materials
    scene.spheres.clear();
    Mesh m;
    m.material = 0;
    for (int j = 0; j <= 20; ++j)
        for (int i = 0; i <= 20; ++i) m.positions.push_back({30 + 1e-3 * i, 30 + 1e-3 * j, 30});
    for (int j = 0; j < 20; ++j)
        for (int i = 0; i < 20; ++i) {
            const int a = j * 21 + i;
            m.triangles.push_back({a, a + 1, a + 22});
            m.triangles.push_back({a, a + 22, a + 21});
        }
    scene.meshes.push_back(m);
    return scene;
}

// small_mesh_far_out's grid of 1e-3 edges, centred at the origin, on a square floor 700 across:
// the floor's longest edge (990) is 7e5 times the grid's edges and 3.5e4 times its size.
Scene fine_mesh_on_a_floor() {
    Scene scene = small_mesh_far_out();
    for (dvec3& p : scene.meshes[0].positions) p -= dvec3(30.01, 30.01, 30);
    Mesh floor;
    floor.material = 0;
    floor.positions = {{-350, -0.1, -350}, {-350, -0.1, 350}, {350, -0.1, 350}, {350, -0.1, -350}};
    floor.triangles = {{0, 1, 2}, {0, 2, 3}};
    scene.meshes.push_back(floor);
    return scene;
}

// The double path is only for the scenes that need it: the catalogue's scenes (the default, the
// seed and gallery scenes, the SPD scenes the benchmarks render) keep float triangles (their
// kernels are not slower), and their kernel options say so.
TEST(TrianglePrecision, OrdinaryScenesKeepFloat) {
    for (const test::CatalogueScene& cs : test::catalogue()) {
        const Scene scene = test::load_catalogue_scene(cs);
        const SceneFeatures f = analyse_features(scene);
        EXPECT_FALSE(f.triangle_fp64) << cs.name << ": " << f.triangle_precision_object;
        KernelConfig c;
        c.fp64 = true;
        EXPECT_FALSE(defines(f, c, "LUZ_TRIANGLE_FP64")) << cs.name;
    }
    for (const char* file : {"CornellBox-Original.obj", "spot.obj"}) {
        const Scene scene = load_scene(test::source_path(std::string("tests/scenes/models/") + file));
        EXPECT_FALSE(analyse_features(scene).triangle_fp64)
            << file << ": " << analyse_features(scene).triangle_precision_object;
    }
    const SceneFeatures far = analyse_features(small_mesh_far_out());
    EXPECT_EQ(far.triangles, 800u);
    EXPECT_FALSE(far.triangle_fp64) << far.triangle_precision_object;
    // A finely tessellated model on a floor (3DBenchy on obj2nff's floor: edges down to 0.0025
    // under a floor 703 across): the floor is judged against the model's size, not its edges.
    const SceneFeatures floor = analyse_features(fine_mesh_on_a_floor());
    EXPECT_FALSE(floor.triangle_fp64) << floor.triangle_precision_object;
    // Nor do the ground spheres, whose spheres are in double.
    EXPECT_FALSE(analyse_features(load_hard("ground-sphere-1e6.json")).triangle_fp64);
}

TEST(TrianglePrecision, OnlyDevicesWithFp64GetTheDoublePath) {
    const SceneFeatures f = analyse_features(load_hard("ground-polygon-1e8.json"));
    ASSERT_TRUE(f.triangle_fp64);
    KernelConfig c;
    c.fp64 = true;
    EXPECT_TRUE(defines(f, c, "LUZ_TRIANGLE_FP64"));
    EXPECT_FALSE(defines(f, c, "LUZ_SPHERE_FP64")) << "the spheres stay float";
    c.universal = true;
    EXPECT_FALSE(defines(f, c, "LUZ_TRIANGLE_FP64"))
        << "the universal kernel is the same for every scene (and does not stand in for this one)";
    c.universal = false;
    c.double_precision = true;
    EXPECT_FALSE(defines(f, c, "LUZ_TRIANGLE_FP64")) << "the double kernels already are";
    c.double_precision = false;
    c.fp64 = false;
    EXPECT_FALSE(defines(f, c, "LUZ_TRIANGLE_FP64"))
        << "no double without cl_khr_fp64 (a warning names the triangle instead)";
    // The description --verbose and luz info print names the mesh, the triangle and the ratio.
    bool said = false;
    for (const std::string& line : f.describe())
        said |= line.rfind("precision: spheres in float; triangles in double where the device has fp64: ", 0) == 0 &&
                line.find("ground-polygon-1e8.json: mesh 0 triangle ") != std::string::npos &&
                line.find("times the smallest feature of the other objects, 0.7)") != std::string::npos;
    EXPECT_TRUE(said) << ::testing::PrintToString(f.describe());
}

// A normal scene's program carries no LUZ_TRIANGLE_FP64 (its kernels are the float ones, the
// same source and options as before), the 2e8 ground's does.
TEST(TrianglePrecision, TheFlagReachesTheProgramOptionsOfThatSceneOnly) {
    const Scene normal = test::load_catalogue_scene(test::catalogue()[0]);
    const DeviceProgram n =
        describe_device_program(test::test_device().device_info(), analyse_features(normal), 4, 16, KernelConfig{});
    EXPECT_EQ(n.options.find("LUZ_TRIANGLE_FP64"), std::string::npos) << n.options;
    const DeviceProgram g =
        describe_device_program(test::test_device().device_info(),
                                analyse_features(load_hard("ground-polygon-1e8.json")), 4, 16, KernelConfig{});
    EXPECT_NE(g.options.find("-DLUZ_TRIANGLE_FP64=1"), std::string::npos) << g.options;
}

// Beyond what double places (half-size 1e15 under a unit scene): the analysis says so, and
// validation refuses the scene as it refuses such a sphere, naming where the mesh (or the
// instance) was read, the triangle, the ratio and what would work; a ground of half-size 1e12
// (ratio 4e12, within double) loads.
TEST(TrianglePrecision, BeyondDoubleIsRefused) {
    Scene scene = load_hard("ground-polygon-1e8.json");
    for (dvec3& p : scene.meshes[0].positions) p *= 1e7;
    const SceneFeatures f = analyse_features(scene);
    EXPECT_TRUE(f.triangle_fp64);
    EXPECT_TRUE(f.triangle_beyond_double) << f.triangle_precision_object;
    EXPECT_NE(f.triangle_precision_object.find("ground-polygon-1e8.json: mesh 0 triangle "), std::string::npos);
    const std::string refused = test::user_error_of([&] { validate_scene(scene); });
    EXPECT_NE(refused.find("ground-polygon-1e8.json: /objects/0: mesh 0 triangle 0 (longest edge 2.83e+15) is beyond "
                           "what double precision can place: its longest edge is 4.04e+15 times the smallest feature "
                           "of the other objects (0.7); at most 1e+13 times (a longest edge up to 7e+12 here) renders "
                           "right, or make the ground a plane"),
              std::string::npos)
        << refused;

    Scene instanced = load_hard("ground-instanced-1e8.json");
    instanced.instances[0].to_world = glm::scale(glm::dmat4(1.0), dvec3(1e15));
    const std::string instance_refused = test::user_error_of([&] { validate_scene(instanced); });
    EXPECT_NE(instance_refused.find("ground-instanced-1e8.json: /objects/0: instance 0 (of \"tile\") triangle "),
              std::string::npos)
        << instance_refused;
    EXPECT_NE(instance_refused.find("is beyond what double precision can place"), std::string::npos)
        << instance_refused;

    Scene within = load_hard("ground-polygon-1e8.json");
    for (dvec3& p : within.meshes[0].positions) p *= 1e4;
    EXPECT_NO_THROW(validate_scene(within));
    EXPECT_FALSE(analyse_features(within).triangle_beyond_double);
}

}  // namespace
}  // namespace luz
