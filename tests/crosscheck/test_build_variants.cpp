// The kernel builds `luz render` offers beside the default one (KernelConfig, the flags of the
// same names), each on the scenes that exercise what it changes:
//   --brute-force  every primitive for every ray: the BVH's image bit for bit, the same counts
//                  (both visit the hits in different orders; the tie rule decides equal t);
//   --double       the kernels in double: the image cross-check's bounds (catalogue_agreement.h),
//                  and no more pixels over 1/255 than the float kernels within counting noise
//                  (what float costs); on SPD teapot_s12 every ray decided as the reference does;
//   --fast-math    -cl-fast-relaxed-math: the image cross-check's bounds, and no more pixels
//                  over 1/255 than the default kernels within counting noise. The tolerance and
//                  why it is the default kernels' own: docs/crosscheck.md, "Build variants".
#include "util/catalogue_agreement.h"
#include "util/crosscheck.h"
#include "util/device.h"
#include "util/flip_floors.h"
#include "util/image_check.h"
#include "util/scenes.h"

#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

namespace luz {
namespace {

test::CatalogueScene catalogue_scene(const std::string& name, int size = 0) {
    for (test::CatalogueScene s : test::catalogue())
        if (s.name == name) {
            if (size > 0) s.width = s.height = size;
            return s;
        }
    throw std::out_of_range(name);
}

RenderSettings with(void (*configure)(KernelConfig&)) {
    RenderSettings s = test::test_settings();
    configure(s.kernel);
    return s;
}

// ---- --brute-force ---------------------------------------------------------------------------

class BruteForce : public ::testing::TestWithParam<test::CatalogueScene> {};

TEST_P(BruteForce, RendersTheBvhImageBitForBit) {
    const Scene scene = test::load_catalogue_scene(GetParam());
    KernelRenderStats bvh_stats, brute_stats;
    const Image bvh = KernelRenderer(test::test_device(), scene, test::test_settings()).render(&bvh_stats);
    const Image brute = KernelRenderer(test::test_device(), scene, with([](KernelConfig& c) { c.brute_force = true; }))
                            .render(&brute_stats);
    ASSERT_EQ(bvh.rgb.size(), brute.rgb.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < bvh.rgb.size(); ++i)
        differ += std::memcmp(&bvh.rgb[i], &brute.rgb[i], sizeof(float)) != 0;
    EXPECT_EQ(differ, 0u) << "of " << bvh.rgb.size() << " channel values\n  "
                          << test::save_comparison("crosscheck", "brute-force-" + test::identifier(GetParam().name),
                                                   brute, bvh);
    EXPECT_EQ(brute_stats.rays.eye_hit, bvh_stats.rays.eye_hit);
    EXPECT_EQ(brute_stats.rays.shadow, bvh_stats.rays.shadow);
    EXPECT_EQ(brute_stats.rays.reflected, bvh_stats.rays.reflected);
    EXPECT_EQ(brute_stats.rays.refracted, bvh_stats.rays.refracted);
    EXPECT_EQ(brute_stats.bad_samples, 0u);
}

// Every primitive kind, meshes smooth and flat, exact ties (the Cornell box's diagonal) and many
// spheres; balls_s3 at 128×128: brute force tests its 820 spheres for every ray. (Each scene is
// a program to build: measured identical on 02-diffuse, 13-textures and tetra_s4 too.)
INSTANTIATE_TEST_SUITE_P(Scenes, BruteForce,
                         ::testing::Values(catalogue_scene("default"), catalogue_scene("seed/08-glass-tir"),
                                           catalogue_scene("seed/12-mesh-shading"),
                                           catalogue_scene("seed/14-cornell-box"),
                                           catalogue_scene("spd/balls_s3", 128)),
                         [](const ::testing::TestParamInfo<test::CatalogueScene>& p) {
                             return test::identifier(p.param.name);
                         });

// ---- --double --------------------------------------------------------------------------------

class DoublePrecision : public ::testing::TestWithParam<test::CatalogueScene> {};

TEST_P(DoublePrecision, AgreesWithTheReferenceAtLeastAsWellAsFloat) {
    const test::CatalogueScene& cs = GetParam();
    const Scene scene = test::load_catalogue_scene(cs);
    const test::CrossCheck d =
        test::cross_check(test::test_device(), scene, with([](KernelConfig& c) { c.double_precision = true; }));
    const test::CrossCheck f = test::cross_check(test::test_device(), scene, test::test_settings());
    test::expect_catalogue_agreement(test::identifier(cs.name) + "_double", cs.name, scene, d);
    EXPECT_TRUE(test::within_precision_floor(d.over, f.over))
        << cs.name << ": " << d.over << " pixels over 1/255 in double, " << f.over << " in float";
    EXPECT_TRUE(test::within_precision_floor(d.differing_items, f.differing_items))
        << cs.name << ": " << d.differing_items << " work-items with other counts in double, " << f.differing_items
        << " in float";
    // README ("SPD ray statistics"): the double kernels make teapot_s12's counts identical.
    if (cs.name == "spd/teapot_s12") {
        EXPECT_EQ(d.differing_items, 0u) << "work-items whose counts differ from the reference's";
    }
    std::printf("%s: double %s, %zu over 1/255, %zu work-items with other counts; float %s, %zu, %zu\n",
                cs.name.c_str(), d.metrics.summary().c_str(), d.over, d.differing_items, f.metrics.summary().c_str(),
                f.over, f.differing_items);
}

INSTANTIATE_TEST_SUITE_P(Scenes, DoublePrecision,
                         ::testing::Values(catalogue_scene("default"), catalogue_scene("seed/08-glass-tir"),
                                           catalogue_scene("spd/balls_s3"), catalogue_scene("spd/teapot_s12")),
                         [](const ::testing::TestParamInfo<test::CatalogueScene>& p) {
                             return test::identifier(p.param.name);
                         });

// ---- --fast-math -----------------------------------------------------------------------------

class FastMath : public ::testing::TestWithParam<test::CatalogueScene> {};

TEST_P(FastMath, WithinTheDefaultKernelsBounds) {
    const test::CatalogueScene& cs = GetParam();
    const Scene scene = test::load_catalogue_scene(cs);
    const test::CrossCheck fast =
        test::cross_check(test::test_device(), scene, with([](KernelConfig& c) { c.fast_math = true; }));
    const test::CrossCheck plain = test::cross_check(test::test_device(), scene, test::test_settings());
    test::expect_catalogue_agreement(test::identifier(cs.name) + "_fast_math", cs.name, scene, fast);
    EXPECT_TRUE(test::within_precision_floor(fast.over, plain.over))
        << cs.name << ": " << fast.over << " pixels over 1/255 with fast math, " << plain.over << " without";
    EXPECT_TRUE(test::within_precision_floor(fast.differing_items, plain.differing_items))
        << cs.name << ": " << fast.differing_items << " work-items with other counts with fast math, "
        << plain.differing_items << " without";
    std::printf("%s: fast math %s, %zu over 1/255, %zu work-items with other counts; default %s, %zu, %zu\n",
                cs.name.c_str(), fast.metrics.summary().c_str(), fast.over, fast.differing_items,
                plain.metrics.summary().c_str(), plain.over, plain.differing_items);
}

// Where fast math could break what the bounds assume: watertight shared edges (contraction),
// axis-parallel rays (the Cornell box's centre column), cones, refraction, textures (the most
// pixels over 1/255 gained: 14 against 4), many spheres. docs/crosscheck.md has all 21 scenes.
INSTANTIATE_TEST_SUITE_P(Scenes, FastMath,
                         ::testing::Values(catalogue_scene("default"), catalogue_scene("seed/08-glass-tir"),
                                           catalogue_scene("seed/12-mesh-shading"), catalogue_scene("seed/13-textures"),
                                           catalogue_scene("seed/14-cornell-box"), catalogue_scene("spd/balls_s3")),
                         [](const ::testing::TestParamInfo<test::CatalogueScene>& p) {
                             return test::identifier(p.param.name);
                         });

}  // namespace
}  // namespace luz
