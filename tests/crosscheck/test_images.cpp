// Kernel images against the double reference, for every example scene and every SPD scene
// (tests/util/scenes.h), with the ray counts sample by sample: what tests/util/catalogue_agreement.h
// asserts (finite films, the PSNR target or the scene's stated threshold, the share of pixels over
// 1/255, every such pixel and every work-item whose counts differ explained by a fragile
// decision). The references are rendered here by reference/ (nothing is stored). The SPD scenes
// render at their 512×512 (513×513 corners), the default scene at 320×240 instead of 640×480.
#include "util/catalogue_agreement.h"
#include "util/crosscheck.h"
#include "util/device.h"
#include "util/flip_floors.h"
#include "util/image_check.h"
#include "util/mutations.h"
#include "util/scenes.h"

#include <gtest/gtest.h>

namespace luz {
namespace {

class ImageCrossCheck : public ::testing::TestWithParam<test::CatalogueScene> {};

TEST_P(ImageCrossCheck, KernelsAgreeWithTheReference) {
    const test::CatalogueScene& cs = GetParam();
    const Scene scene = test::load_catalogue_scene(cs);
    const test::CrossCheck x = test::cross_check(test::test_device(), scene, test::test_settings());
    test::expect_catalogue_agreement(test::identifier(cs.name), cs.name, scene, x);
    std::printf(
        "%s: %s; over 1/255: %zu (%s); work-items with other counts: %zu (%s); shadow %+lld reflected %+lld refracted "
        "%+lld\n",
        cs.name.c_str(), x.metrics.summary().c_str(), x.over, test::format_causes(x.over_causes).c_str(),
        x.differing_items, test::format_causes(x.count_causes).c_str(),
        static_cast<long long>(x.stats.rays.shadow) - static_cast<long long>(x.ref_totals.shadow),
        static_cast<long long>(x.stats.rays.reflected) - static_cast<long long>(x.ref_totals.reflected),
        static_cast<long long>(x.stats.rays.refracted) - static_cast<long long>(x.ref_totals.refracted));
}

INSTANTIATE_TEST_SUITE_P(Catalogue, ImageCrossCheck, ::testing::ValuesIn(test::catalogue()),
                         [](const ::testing::TestParamInfo<test::CatalogueScene>& p) {
                             return test::identifier(p.param.name);
                         });

// The helper the test above relies on makes exactly the reference's own image and totals.
TEST(ReferenceSamples, MatchRenderBitForBit) {
    for (const char* name : {"seed/12-mesh-shading", "spd/tetra_s4", "default"}) {
        for (const test::CatalogueScene& cs : test::catalogue()) {
            if (cs.name != name) continue;
            Scene scene = test::load_catalogue_scene(cs);
            if (cs.spd) {
                scene.camera.width = 96;
                scene.camera.height = 96;
            }
            const ref::Renderer<double> r(scene);
            ref::RayCounts totals;
            const Image image = r.render(&totals);
            const test::ReferenceSamples s = test::render_reference_samples(r);
            EXPECT_EQ(s.image.rgb, image.rgb) << name;
            EXPECT_EQ(s.totals.total(), totals.total()) << name;
            EXPECT_EQ(s.totals.eye_hit, totals.eye_hit) << name;
        }
    }
}

// The cross-check must fail on a broken kernel: each deliberate bug (tests/util/mutations.h) on
// the scene where it shows leaves pixels over 1/255 that no fragile decision explains, and, by
// itself, more pixels over 1/255 than half the fragile ones (the band floor of
// tests/util/flip_floors.h), however many of them the probe would excuse one by one. This is
// what keeps the fragility probe from explaining real bugs away.
class BrokenKernels : public ::testing::TestWithParam<test::Mutation> {};

TEST_P(BrokenKernels, CrossCheckFailsOnThem) {
    const test::Mutation& m = GetParam();
    const std::string dir = test::broken_kernels(m);
    const Scene scene = test::load_mutation_scene(m);
    ::setenv("LUZ_KERNEL_DIR", dir.c_str(), 1);
    test::CrossCheck x;
    try {
        x = test::cross_check(test::test_device(), scene, test::test_settings(), {}, true);
    } catch (...) {
        ::unsetenv("LUZ_KERNEL_DIR");
        throw;
    }
    ::unsetenv("LUZ_KERNEL_DIR");
    EXPECT_GT(x.unexplained_pixels.size(), 0u)
        << m.name << " (" << m.what << ") on " << m.scene << ": " << x.metrics.summary();
    EXPECT_FALSE(test::within_band_floor(x.over, x.fragile_pixels))
        << m.name << ": " << x.over << " pixels over 1/255 with " << x.fragile_pixels << " fragile (floor "
        << test::band_floor(x.fragile_pixels) << ")";
    std::printf(
        "%s on %s: %zu pixels over 1/255, %zu unexplained, %zu excused one by one; %zu fragile pixels, floor %.0f; "
        "%s\n",
        m.name.c_str(), m.scene.c_str(), x.over, x.unexplained_pixels.size(), x.over - x.unexplained_pixels.size(),
        x.fragile_pixels, test::band_floor(x.fragile_pixels), x.metrics.summary().c_str());
}

INSTANTIATE_TEST_SUITE_P(Mutations, BrokenKernels, ::testing::ValuesIn(test::mutations()),
                         [](const ::testing::TestParamInfo<test::Mutation>& p) { return p.param.name; });

}  // namespace
}  // namespace luz
