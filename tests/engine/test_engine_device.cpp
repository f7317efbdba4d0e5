// The OpenCL engine on the PoCL device: the shared layouts as the device sees them, and the
// properties every render must have (deterministic, independent of tiling and of kernel
// specialisation, stoppable between tiles).
#include "cl/device.h"
#include "cl/launch.h"
#include "render/renderer.h"
#include "scene/load.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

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
    return a.width == b.width && a.height == b.height && std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)) == 0;
}

TEST(EngineDevice, DeviceSeesTheHostLayouts) {
    KernelRenderer r(pocl(), small_default_scene(), quiet_settings());
    auto out = create_buffer<cl_int>(pocl(), "layout", CL_MEM_WRITE_ONLY, 64);
    set_args(r.kernel(KernelId::LayoutProbe), out);
    const std::size_t one = 1;
    launch(pocl(), r.kernel(KernelId::LayoutProbe), "luz_layout_probe", 1, &one, nullptr, nullptr);
    const std::vector<cl_int> got = read_buffer(pocl(), out);
    const std::vector<int> expected = {
        int(sizeof(LuzBvhNode)),   int(offsetof(LuzBvhNode, hi_x)),   int(offsetof(LuzBvhNode, child)),
        int(sizeof(LuzSphere4)),   int(sizeof(LuzTriangle4)),         int(offsetof(LuzTriangle4, p2)),
        int(sizeof(LuzTriangleShading)), int(offsetof(LuzTriangleShading, uv)),
        int(sizeof(LuzCone)),      int(sizeof(LuzPlane)),             int(offsetof(LuzPlane, material)),
        int(sizeof(LuzMaterial)),  int(offsetof(LuzMaterial, specular)), int(offsetof(LuzMaterial, mask)),
        int(sizeof(LuzTexture)),   int(offsetof(LuzTexture, kind)),   int(sizeof(LuzLight)),
        int(offsetof(LuzLight, kind)), int(sizeof(LuzGlobals)),       int(offsetof(LuzGlobals, width)),
        int(offsetof(LuzGlobals, cutoff)), int(offsetof(LuzGlobals, root)), int(sizeof(LuzRay)),
        int(sizeof(LuzHit)),       -1};
    for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_EQ(got[i], expected[i]) << "entry " << i;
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
    const Scene scene = small_default_scene();
    RenderSettings general = quiet_settings();
    general.kernel.specialise = false;
    KernelRenderStats s1, s2;
    KernelRenderer specialised_renderer(pocl(), scene, quiet_settings());
    KernelRenderer general_renderer(pocl(), scene, general);
    EXPECT_NE(specialised_renderer.program().options, general_renderer.program().options);
    EXPECT_TRUE(identical(specialised_renderer.render(&s1), general_renderer.render(&s2)));
    EXPECT_EQ(s1.rays.shadow, s2.rays.shadow);
    EXPECT_EQ(s1.rays.reflected, s2.rays.reflected);
}

TEST(EngineDevice, CancelStopsBetweenTilesAndSaysSo) {
    const Scene scene = small_default_scene();
    std::atomic<bool> cancel{true};
    RenderSettings s = quiet_settings();
    s.tile = 8;
    s.cancel = &cancel;
    KernelRenderStats stats;
    const Image image = KernelRenderer(pocl(), scene, s).render(&stats);
    EXPECT_TRUE(stats.cancelled);
    EXPECT_LT(stats.tiles_done, stats.tiles_total);
    EXPECT_EQ(image.width, scene.camera.width) << "an interrupted render still returns the whole film";
    EXPECT_EQ(stats.tiles_done, 0u);
    EXPECT_TRUE(std::all_of(image.rgb.begin(), image.rgb.end(), [](float v) { return v == 0.0f; }))
        << "no tile was rendered, so no pixel may hold anything but black";
}

TEST(EngineDevice, SpecialisationCompilesOutWhatTheSceneLacks) {
    Scene scene = small_default_scene();
    const std::string full = KernelRenderer(pocl(), scene, quiet_settings()).program().options;
    EXPECT_NE(full.find("LUZ_HAS_REFRACTION=1"), std::string::npos);
    for (Material& m : scene.materials) {
        m.transparency = Transparency::None;
        m.kt = 0.0;
    }
    const std::string opaque = KernelRenderer(pocl(), scene, quiet_settings()).program().options;
    EXPECT_EQ(opaque.find("LUZ_HAS_REFRACTION"), std::string::npos);
    EXPECT_EQ(opaque.find("LUZ_HAS_TRANSPARENT_SHADOWS"), std::string::npos);
}

}  // namespace
}  // namespace luz
