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

#include <cstring>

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
    EXPECT_NE(instanced.program().options.find("LUZ_HAS_INSTANCES=1"), std::string::npos)
        << instanced.program().options;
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
    std::printf("instances-spot: %s; over 1/255: %zu (%s); work-items with other counts: %zu (%s)\n",
                x.metrics.summary().c_str(), x.over, test::format_causes(x.over_causes).c_str(), x.differing_items,
                test::format_causes(x.count_causes).c_str());
}

// The packet kernel walks the world's BVH as a packet and the instances lane by lane
// (kernels/stages/instance_lanes.h): the per-pixel kernel's film bit for bit and its ray counts,
// and the flattened copies' counts. (A hit's instance, which shading transforms its normals by,
// is what the packet path once left unset.) Twice: as it is, whose refractive material makes
// shadows transparent (each lane's shadow rays traced alone), and with that material opaque,
// so that shadow rays go as packets (occluded_lanes) and must see the instances too.
class InstancePackets : public ::testing::TestWithParam<bool> {};

TEST_P(InstancePackets, RenderThePerPixelImageAndTheFlattenedRayCounts) {
    const bool opaque = GetParam();
    Scene scene = instanced_scene();
    if (opaque)
        for (Material& m : scene.materials)
            if (m.transparency == Transparency::Refractive) {
                m.transparency = Transparency::None;
                m.kt = 0.0;
            }
    RenderSettings on = test::test_settings(), off = test::test_settings();
    on.kernel.packet_mode = PacketMode::On;
    off.kernel.packet_mode = PacketMode::Off;
    KernelRenderer packet(test::test_device(), scene, on);
    KernelRenderer per_pixel(test::test_device(), scene, off);
    KernelRenderer flat(test::test_device(), flattened(scene), on);
    ASSERT_TRUE(packet.program().packets) << "instanced scenes trace packets when asked";
    ASSERT_FALSE(per_pixel.program().packets);
    const std::string& options = packet.program().options;
    EXPECT_NE(options.find("LUZ_HAS_INSTANCES=1"), std::string::npos) << options;
    EXPECT_EQ(options.find("LUZ_HAS_TRANSPARENT_SHADOWS") == std::string::npos, opaque) << options;
    KernelRenderStats sp, so, sf;
    const Image many = packet.render(&sp);
    const Image one = per_pixel.render(&so);
    const Image copies = flat.render(&sf);
    ASSERT_EQ(one.rgb.size(), many.rgb.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < one.rgb.size(); ++i)
        differ += std::memcmp(&one.rgb[i], &many.rgb[i], sizeof(float)) != 0;
    EXPECT_EQ(differ, 0u) << "of " << one.rgb.size() << " channel values\n  "
                          << test::save_comparison(
                                 "crosscheck", opaque ? "instances-packets-opaque" : "instances-packets", many, one);
    for (const KernelRenderStats* s : {&so, &sf}) {
        EXPECT_EQ(sp.rays.eye, s->rays.eye);
        EXPECT_EQ(sp.rays.eye_hit, s->rays.eye_hit);
        EXPECT_EQ(sp.rays.shadow, s->rays.shadow);
        EXPECT_EQ(sp.rays.reflected, s->rays.reflected);
        EXPECT_EQ(sp.rays.refracted, s->rays.refracted);
    }
    EXPECT_EQ(sp.bad_samples, 0u);
    EXPECT_GT(sp.rays.reflected, 0u);
    EXPECT_EQ(sp.rays.refracted > 0u, !opaque);
    // The flattened copies through the packet kernel: the bounds of the per-pixel comparison above.
    test::ImageThresholds t;
    t.min_psnr = 50.0;
    t.max_fraction_over = 0.01;
    EXPECT_TRUE(test::images_agree("crosscheck",
                                   opaque ? "instances-packets-opaque-vs-flattened" : "instances-packets-vs-flattened",
                                   many, copies, t));
}

INSTANTIATE_TEST_SUITE_P(Shadows, InstancePackets, ::testing::Bool(),
                         [](const auto& info) { return info.param ? "Opaque" : "Transparent"; });

}  // namespace
}  // namespace luz
