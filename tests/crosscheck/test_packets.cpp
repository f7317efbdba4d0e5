// The packet kernel (kernels/stages/packet.h, packet_trace.h: 4×4 blocks of samples traced
// together, the default on CPU devices) against the per-pixel kernel (--packets off): the same
// film bit for bit and the same ray counts of every kind, on scenes that exercise every path the
// packet code takes or hands back to the single-ray code: spheres and triangle leaves, cones and
// planes (lane by lane), screen-door masks (single-ray queries), Gouraud and transparent shadows
// (lane-by-lane shading), area lights (many shadow packets a hit), refraction and reflection
// (lanes whose ray trees differ), exact ties (the Cornell box's diagonal), SPD corner sampling,
// and image sizes and tiles that cut 4×4 blocks at the edges.
#include "util/device.h"
#include "util/image_check.h"
#include "util/scenes.h"

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

namespace luz {
namespace {

test::CatalogueScene catalogue_scene(const std::string& name, int width = 0, int height = 0) {
    for (test::CatalogueScene s : test::catalogue())
        if (s.name == name) {
            if (width > 0) {
                s.width = width;
                s.height = height > 0 ? height : width;
            }
            return s;
        }
    throw std::out_of_range(name);
}

RenderSettings packets(PacketMode mode, int tile = 0) {
    RenderSettings s = test::test_settings();
    s.kernel.packet_mode = mode;
    s.tile = tile;
    return s;
}

struct PacketCase {
    test::CatalogueScene scene;
    int tile = 0;  // 0: the renderer's own tile edge
};
void PrintTo(const PacketCase& c, std::ostream* os) { *os << c.scene.name << " tile " << c.tile; }

class Packets : public ::testing::TestWithParam<PacketCase> {};

TEST_P(Packets, RenderThePerPixelImageAndCountsBitForBit) {
    const Scene scene = test::load_catalogue_scene(GetParam().scene);
    KernelRenderStats one_stats, packet_stats;
    KernelRenderer per_pixel(test::test_device(), scene, packets(PacketMode::Off, GetParam().tile));
    KernelRenderer packet(test::test_device(), scene, packets(PacketMode::On, GetParam().tile));
    ASSERT_FALSE(per_pixel.program().packets);
    ASSERT_TRUE(packet.program().packets) << "the float kernels trace packets when asked";
    if (GetParam().scene.name.rfind("hard/ground-sphere", 0) == 0) {
        ASSERT_NE(packet.program().options.find("LUZ_SPHERE_FP64"), std::string::npos) << packet.program().options;
    }
    if (GetParam().scene.name.rfind("hard/ground-polygon", 0) == 0) {
        ASSERT_NE(packet.program().options.find("LUZ_TRIANGLE_FP64"), std::string::npos) << packet.program().options;
    }
    const Image one = per_pixel.render(&one_stats);
    const Image many = packet.render(&packet_stats);
    ASSERT_EQ(one.rgb.size(), many.rgb.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < one.rgb.size(); ++i)
        differ += std::memcmp(&one.rgb[i], &many.rgb[i], sizeof(float)) != 0;
    EXPECT_EQ(differ, 0u) << "of " << one.rgb.size() << " channel values\n  "
                          << test::save_comparison("crosscheck", "packets-" + test::identifier(GetParam().scene.name),
                                                   many, one);
    EXPECT_EQ(packet_stats.rays.eye, one_stats.rays.eye);
    EXPECT_EQ(packet_stats.rays.eye_hit, one_stats.rays.eye_hit);
    EXPECT_EQ(packet_stats.rays.shadow, one_stats.rays.shadow);
    EXPECT_EQ(packet_stats.rays.reflected, one_stats.rays.reflected);
    EXPECT_EQ(packet_stats.rays.refracted, one_stats.rays.refracted);
    EXPECT_EQ(packet_stats.bad_samples, one_stats.bad_samples);
    EXPECT_GT(one_stats.rays.shadow, 0u);
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, Packets,
    ::testing::Values(
        PacketCase{catalogue_scene("default")}, PacketCase{catalogue_scene("seed/02-diffuse", 101, 67), 13},
        PacketCase{catalogue_scene("seed/06-area-light", 96)}, PacketCase{catalogue_scene("seed/08-glass-tir", 96)},
        PacketCase{catalogue_scene("seed/10-filtered-transparency", 96)},
        PacketCase{catalogue_scene("seed/11-mask-transparency", 96)},
        PacketCase{catalogue_scene("seed/12-mesh-shading", 96)}, PacketCase{catalogue_scene("seed/13-textures", 96)},
        PacketCase{catalogue_scene("seed/14-cornell-box", 96)}, PacketCase{catalogue_scene("spd/balls_s3", 130), 30},
        PacketCase{catalogue_scene("spd/teapot_s3", 128)}, PacketCase{catalogue_scene("spd/tetra_s4", 128)},
        // spheres in double (LUZ_SPHERE_FP64): packet_sphere lane by lane through the same helper
        PacketCase{test::CatalogueScene{"hard/ground-sphere-1e6", "tests/scenes/hard/ground-sphere-1e6.json"}},
        // triangles in double (LUZ_TRIANGLE_FP64): packet_triangle lane by lane through the same helper
        PacketCase{test::CatalogueScene{"hard/ground-polygon-1e8", "tests/scenes/hard/ground-polygon-1e8.json"}},
        // an instance's triangles in double: each lane walks the instances alone (stages/instance_lanes.h)
        PacketCase{test::CatalogueScene{"hard/ground-instanced-1e8", "tests/scenes/hard/ground-instanced-1e8.json"}}),
    [](const ::testing::TestParamInfo<PacketCase>& p) {
        return test::identifier(p.param.scene.name) + (p.param.tile > 0 ? "_tile" + std::to_string(p.param.tile) : "");
    });

// Auto means packets on CPU devices only, never for the double kernels.
TEST(PacketMode, AutoFollowsTheDeviceType) {
    KernelConfig c;
    EXPECT_TRUE(packets_for(c, "cpu"));
    EXPECT_FALSE(packets_for(c, "gpu"));
    c.double_precision = true;
    EXPECT_FALSE(packets_for(c, "cpu"));
    c.double_precision = false;
    c.packet_mode = PacketMode::Off;
    EXPECT_FALSE(packets_for(c, "cpu"));
    c.packet_mode = PacketMode::On;
    EXPECT_TRUE(packets_for(c, "gpu"));
}

}  // namespace
}  // namespace luz
