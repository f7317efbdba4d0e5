// The OpenCL engine on the PoCL device: the shared layouts as the device sees them, and the
// properties every render must have (deterministic, independent of tiling and of kernel
// specialisation, stoppable between tiles).
#include "cl/device.h"
#include "cl/launch.h"
#include "render/launch_args.h"
#include "render/renderer.h"
#include "scene/load.h"
#include "util/test_dir.h"

#include "kernel_reachability.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstring>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace luz {
namespace {

const Context& pocl() {
    static Context ctx(choose_device("cpu"));
    return ctx;
}

RenderSettings quiet_settings() {
    RenderSettings s;
    s.progress = false;
    s.cache.dir = LUZ_TEST_OUTPUT_DIR "/kernel-cache";  // never the user's cache
    return s;
}

Scene small_default_scene() {
    Scene s = default_scene();
    s.camera.width = 96;
    s.camera.height = 72;
    return s;
}

bool identical(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)) == 0;
}

TEST(EngineDevice, DeviceSeesTheHostLayouts) {
    KernelRenderer r(pocl(), small_default_scene(), quiet_settings());
    auto out = create_buffer<cl_int>(pocl(), "layout", CL_MEM_WRITE_ONLY, 64);
    set_layout_probe_args(r.kernel(KernelId::LayoutProbe), out);
    const std::size_t one = 1;
    launch(pocl(), r.kernel(KernelId::LayoutProbe), "luz_layout_probe", 1, &one, nullptr, nullptr);
    const std::vector<cl_int> got = read_buffer(pocl(), out);
    // The host's numbers, in the probe's order (LUZ_LAYOUTS, kernels/shared/types.h).
    std::vector<int> expected;
    std::vector<std::string> names;
#define LUZ_EXPECT_SIZE(type, bytes) expected.push_back(int(sizeof(type))), names.push_back("sizeof " #type);
#define LUZ_EXPECT_FIELD(type, field, bytes) \
    expected.push_back(int(offsetof(type, field))), names.push_back("offsetof " #type "::" #field);
    LUZ_LAYOUTS(LUZ_EXPECT_SIZE, LUZ_EXPECT_FIELD)
#undef LUZ_EXPECT_SIZE
#undef LUZ_EXPECT_FIELD
    expected.push_back(-1), names.push_back("end marker");
    ASSERT_LE(expected.size(), got.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
        EXPECT_EQ(got[i], expected[i]) << "entry " << i << ": " << names[i];
}

TEST(EngineDevice, SameSceneTwiceIsBitwiseIdentical) {
    const Scene scene = small_default_scene();
    KernelRenderer r(pocl(), scene, quiet_settings());
    KernelRenderStats a_stats, b_stats;
    const Image a = r.render(&a_stats);
    const Image b = r.render(&b_stats);
    EXPECT_TRUE(identical(a, b));
    EXPECT_EQ(a_stats.rays.total(), b_stats.rays.total());
    // A second renderer (a new program, new buffers) gives the same bits too.
    KernelRenderer r2(pocl(), scene, quiet_settings());
    EXPECT_TRUE(identical(a, r2.render()));
}

TEST(EngineDevice, TilingDoesNotChangeAPixel) {
    const Scene scene = small_default_scene();
    RenderSettings small = quiet_settings(), large = quiet_settings();
    small.tile = 8;
    large.tile = 512;
    KernelRenderStats s1, s2;
    const Image a = KernelRenderer(pocl(), scene, small).render(&s1);
    const Image b = KernelRenderer(pocl(), scene, large).render(&s2);
    EXPECT_TRUE(identical(a, b));
    EXPECT_GT(s1.tiles_total, s2.tiles_total);
    EXPECT_EQ(s1.rays.total(), s2.rays.total());
}

TEST(EngineDevice, GeneralKernelRendersTheSameImage) {
    // Specialisation compiles code out; it must not change what the remaining code computes.
    // Both render-only, as `luz render` builds them: the stage kernels would double the general
    // program's cold build (154 s of this suite's wall time under load, docs/testing.md) and
    // play no part in the render compared.
    const Scene scene = small_default_scene();
    RenderSettings specialised = quiet_settings();
    specialised.kernel.render_only = true;
    RenderSettings general = specialised;
    general.kernel.specialise = false;
    KernelRenderStats s1, s2;
    KernelRenderer specialised_renderer(pocl(), scene, specialised);
    KernelRenderer general_renderer(pocl(), scene, general);
    EXPECT_NE(specialised_renderer.program().options, general_renderer.program().options);
    EXPECT_TRUE(identical(specialised_renderer.render(&s1), general_renderer.render(&s2)));
    EXPECT_EQ(s1.rays.shadow, s2.rays.shadow);
    EXPECT_EQ(s1.rays.reflected, s2.rays.reflected);
}

// Ctrl-C's flag, set from the tile hook once the first tile has finished: the tiles in flight
// then finish and no other starts. The tiles done are the first ones in raster order, each
// exactly as an uninterrupted render makes it; every other pixel is black. The same renderer
// renders the whole image first, so the cancelled render's film is likely to reuse memory that
// holds it: the films are not cleared before the tiles (render/device_set.cpp), and black must
// come from clearing what the cancelled render did not reach.
TEST(EngineDevice, CancelStopsBetweenTilesAndSaysSo) {
    const Scene scene = small_default_scene();
    constexpr int kTile = 8;
    std::atomic<bool> cancel{false};
    bool armed = false;
    RenderSettings s = quiet_settings();
    s.tile = kTile;
    s.cancel = &cancel;
    std::vector<std::size_t> calls;
    s.on_tile_done = [&](std::size_t done, std::size_t total) {
        if (!armed) return;
        calls.push_back(done);
        EXPECT_GT(total, 0u);
        cancel.store(true);
    };
    KernelRenderer r(pocl(), scene, s);
    KernelRenderStats full_stats;
    const Image full = r.render(&full_stats);
    ASSERT_FALSE(full_stats.cancelled);

    armed = true;
    KernelRenderStats stats;
    const Image image = r.render(&stats);
    EXPECT_TRUE(stats.cancelled);
    EXPECT_GT(stats.tiles_done, 0u);
    EXPECT_LT(stats.tiles_done, stats.tiles_total);
    EXPECT_EQ(calls.size(), stats.tiles_done) << "one call per finished tile";
    ASSERT_EQ(image.width, full.width) << "an interrupted render still returns the whole film";
    ASSERT_EQ(image.height, full.height);
    const int tiles_per_row = (scene.camera.width + kTile - 1) / kTile;
    std::size_t rendered_pixels = 0, wrong = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::size_t tile = static_cast<std::size_t>(y / kTile * tiles_per_row + x / kTile);
            const bool done = tile < stats.tiles_done;
            rendered_pixels += done;
            for (int c = 0; c < 3; ++c) {
                const float want = done ? full.pixel(x, y)[c] : 0.0f;
                if (image.pixel(x, y)[c] != want && ++wrong <= 5)
                    ADD_FAILURE() << "pixel (" << x << ", " << y << ") channel " << c << ": " << image.pixel(x, y)[c]
                                  << ", expected " << want << (done ? " (a finished tile)" : " (black: not rendered)");
            }
        }
    EXPECT_EQ(wrong, 0u);
    // The ray counts are those of the finished tiles only.
    const std::uint64_t eye_per_pixel = full_stats.rays.eye / (static_cast<std::uint64_t>(full.width) * full.height);
    EXPECT_EQ(stats.rays.eye, rendered_pixels * eye_per_pixel);
    EXPECT_LT(stats.rays.total(), full_stats.rays.total());
}

// The tile hook of an uninterrupted render: once per tile, counting up to the total.
TEST(EngineDevice, TileHookSeesEveryTile) {
    RenderSettings s = quiet_settings();
    s.tile = 16;
    std::vector<std::size_t> calls;
    std::size_t total_seen = 0;
    s.on_tile_done = [&](std::size_t done, std::size_t total) {
        calls.push_back(done);
        total_seen = total;
    };
    KernelRenderStats stats;
    KernelRenderer(pocl(), small_default_scene(), s).render(&stats);
    ASSERT_EQ(calls.size(), stats.tiles_total);
    EXPECT_EQ(total_seen, stats.tiles_total);
    for (std::size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i], i + 1);
}

// A diffuse-only scene (spheres and a plane, point lights, no texture): the program built for
// it has no path from the render kernel to refraction, texture or cone code, in the source the
// device compiled, preprocessed with the program's own options. The general program (every
// feature) reaches all of them, so the check can fail.
// describe_device_program is what the renderer builds: the same options, source, kind and packet
// mode (the analyses below rely on it).
TEST(EngineDevice, TheDescribedProgramIsTheOneARenderBuilds) {
    const RenderSettings s = quiet_settings();
    const KernelRenderer r(pocl(), small_default_scene(), s);
    const DeviceProgram d = describe_device_program(pocl().device_info(), r.features(), r.features().ray_stack_depth,
                                                    r.device_scene().bvh_stack, s.kernel);
    EXPECT_EQ(d.options, r.program().options);
    EXPECT_TRUE(d.source == r.program().source);
    EXPECT_EQ(d.kind, r.program().kind);
    EXPECT_EQ(d.packets, r.program().packets);
}

TEST(EngineDevice, SpecialisationCompilesOutWhatTheSceneLacks) {
    Scene scene;
    scene.camera.width = 16;
    scene.camera.height = 12;
    scene.materials.push_back(Material{});  // the default: diffuse grey
    scene.spheres.push_back(Sphere{{0, 0, 0}, 1.0, 0});
    Plane floor;
    floor.point = {0, -1, 0};
    floor.normal = {0, 1, 0};
    floor.u_axis = {1, 0, 0};
    floor.v_axis = {0, 0, -1};
    scene.planes.push_back(floor);
    Light light;
    light.position = {3, 5, 4};
    scene.lights.push_back(light);
    validate_scene(scene);
    const std::string scratch = test::own_test_dir("engine-device", true).string();
    const std::map<std::string, std::vector<std::string>> features = {
        {"refraction", {"refract_direction"}},
        {"textures", {"texture_lookup", "texel"}},
        {"cones", {"cone_intersect", "cone_surface", "cone_frame"}},
    };
    // The program a render on this device compiles, described without compiling it (the general
    // packet kernel is a long build, and only its source and options are analysed).
    const std::shared_ptr<const PreparedScene> prepared = prepare_scene(scene);
    auto reached_by_render = [&](bool specialise) {
        RenderSettings s = quiet_settings();
        s.kernel.specialise = specialise;
        const DeviceProgram p =
            describe_device_program(pocl().device_info(), prepared->features, prepared->features.ray_stack_depth,
                                    prepared->device_scene.bvh_stack, s.kernel);
        return test::reachable_functions(test::preprocess_kernel(p.source, p.options, scratch), "luz_render");
    };
    const std::set<std::string> specialised = reached_by_render(true), general = reached_by_render(false);
    std::string reached;
    for (const std::string& f : specialised) reached += " " + f;
    // The local shading is shade_local in the per-pixel kernel, shade_local_lanes in the packet
    // kernel (the default on CPU devices), and reaching it shows the analysis follows the calls.
    const bool shades = specialised.count("shade_local") || specialised.count("shade_local_lanes");
    EXPECT_TRUE(shades && specialised.count("sphere4_intersect")) << "the analysis follows the calls:" << reached;
    for (const auto& [feature, functions] : features)
        for (const std::string& f : functions) {
            EXPECT_EQ(specialised.count(f), 0u) << f << " (" << feature << ") is reachable in the diffuse-only program";
            EXPECT_EQ(general.count(f), 1u) << f << " (" << feature << ") is not reachable even in the general program";
        }
}

// The analysis itself, on a source whose answer is known: the branches a false (or true)
// constant condition rules out are not followed, everything else is.
TEST(KernelReachability, FollowsCallsButNotConstantFalseBranches) {
    const std::string source = R"(
        #define HAS_A 0
        #define HAS_B 1
        struct S { int x; };
        inline int gated_out(void) { return 1; }
        inline int kept(void) { return 2; }
        inline int in_else(void) { return 3; }
        inline int dead_else(void) { return 4; }
        inline int unknown_else(void) { return 8; }
        inline int unused(void) { return 5; }
        inline int in_condition(void) { return 6; }
        #if HAS_A
        inline int removed(void) { return 7; }
        #endif
        inline int helper(int v) {
            if (HAS_A && v > 0) return gated_out();
            if (!HAS_B) { gated_out(); } else { v += in_else(); }
            if ((HAS_A || HAS_B) && in_condition()) v += kept(); else v += unknown_else();
            if (HAS_B || v) v++; else dead_else();
        #if HAS_A
            v += removed();
        #endif
            return v;
        }
        __kernel void entry(__global int* out) { out[0] = helper(out[0]); }
    )";
    const std::string scratch = test::own_test_dir("engine-device", true).string();
    const std::set<std::string> got =
        test::reachable_functions(test::preprocess_kernel(source, "-DUNUSED=1", scratch), "entry");
    EXPECT_EQ(got, (std::set<std::string>{"entry", "helper", "in_else", "in_condition", "kept", "unknown_else"}));
}

}  // namespace
}  // namespace luz
