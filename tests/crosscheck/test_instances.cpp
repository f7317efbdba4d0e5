// Instancing (issue 17 item 2): a scene whose meshes are stored once and drawn by instances
// (a two-level BVH in the kernels, kernels/stages/instances.h) renders the image and the ray
// counts of the same scene with the copies flattened into world space (scene/instances.h), and
// agrees with the reference (which flattens with its own double transform). The scene
// (data/instances-spot.json) instances a textured mesh with smooth computed normals under a
// translation, a rotation with a non-uniform scale, a mirror, a sheared matrix with a mirror
// material and a uniform scale with a refractive one, beside world geometry (a plane, a sphere).
#include "scene/features.h"
#include "scene/instances.h"
#include "scene/load.h"
#include "util/catalogue_agreement.h"
#include "util/crosscheck.h"
#include "util/device.h"
#include "util/image_check.h"

#include <gtest/gtest.h>

namespace luz {
namespace {

Scene instanced_scene() { return load_scene(LUZ_SOURCE_DIR "/tests/crosscheck/data/instances-spot.json"); }

TEST(Instances, TheSceneDrawsItsMeshByInstances) {
    const Scene s = instanced_scene();
    const SceneFeatures f = analyse_features(s);
    EXPECT_EQ(f.instances, 5u);
    EXPECT_EQ(s.prototypes.size(), 3u);  // one per material the mesh is drawn with
    EXPECT_TRUE(f.smooth);
    EXPECT_TRUE(f.image_textures);
    EXPECT_TRUE(f.reflection);
    EXPECT_TRUE(f.refraction);
}

TEST(Instances, RenderTheFlattenedImageAndRayCounts) {
    const Scene scene = instanced_scene();
    const Scene flat = flattened(scene);
    ASSERT_TRUE(flat.instances.empty());
    KernelRenderStats si, sf;
    KernelRenderer instanced(test::test_device(), scene, test::test_settings());
    KernelRenderer flattened_renderer(test::test_device(), flat, test::test_settings());
    EXPECT_NE(instanced.program().options.find("LUZ_HAS_INSTANCES=1"), std::string::npos) << instanced.program().options;
    EXPECT_EQ(flattened_renderer.program().options.find("LUZ_HAS_INSTANCES"), std::string::npos);
    const Image a = instanced.render(&si);
    const Image b = flattened_renderer.render(&sf);
    // The instanced walk rounds differently (the ray is transformed, not the triangles): the
    // bounds of an image cross-check, against the flattened kernel image.
    test::ImageThresholds t;
    t.min_psnr = 50.0;  // the scene refracts
    t.max_fraction_over = 0.01;
    EXPECT_TRUE(test::images_agree("crosscheck", "instances-vs-flattened", a, b, t));
    EXPECT_EQ(si.rays.eye, sf.rays.eye);
    EXPECT_EQ(si.rays.eye_hit, sf.rays.eye_hit);
    EXPECT_EQ(si.rays.shadow, sf.rays.shadow);
    EXPECT_EQ(si.rays.reflected, sf.rays.reflected);
    EXPECT_EQ(si.rays.refracted, sf.rays.refracted);
    EXPECT_GT(si.rays.reflected, 0u);
    EXPECT_GT(si.rays.refracted, 0u);
    EXPECT_EQ(si.bad_samples, 0u);
}

TEST(Instances, KernelsAgreeWithTheReference) {
    const Scene scene = instanced_scene();
    const test::CrossCheck x = test::cross_check(test::test_device(), scene, test::test_settings());
    test::expect_catalogue_agreement("instances-spot", "instances-spot", scene, x);
    std::printf("instances-spot: %s; over 1/255: %zu (%s); work-items with other counts: %zu (%s)\n", x.metrics.summary().c_str(),
                x.over, test::format_causes(x.over_causes).c_str(), x.differing_items, test::format_causes(x.count_causes).c_str());
}

TEST(Instances, ThePacketKernelHandsInstancedScenesToThePerPixelKernel) {
    RenderSettings s = test::test_settings();
    s.kernel.packet_mode = PacketMode::On;
    KernelRenderer r(test::test_device(), instanced_scene(), s);
    EXPECT_FALSE(r.program().packets);
}

}  // namespace
}  // namespace luz
