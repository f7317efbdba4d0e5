// Kernel images against the double reference, for every example scene and every SPD scene
// (tests/util/scenes.h), with the ray counts sample by sample.
//
// For each scene, asserted:
//   - no NaN or Inf in either film, no bad kernel sample, no invalid reference sample;
//   - PSNR over the image >= the target (60 dB, 50 dB with refraction) or the scene's stated
//     threshold, and the fraction of pixels over 1/255 within the scene's bound;
//   - every pixel over 1/255 is *fragile* (host/verify/fragility.h): its reference ray tree has a
//     decision within the float kernels' derived error of its boundary. A pixel over 1/255 that
//     is not is a kernel bug, whatever the metrics say;
//   - ray counts: eye and eye_hit identical; shadow, reflected and refracted identical for every
//     work-item (a pixel, or a corner under SpdCorners) except fragile ones.
// The references are rendered here by reference/ (nothing is stored). The SPD scenes render at
// their 512×512 (513×513 corners), the default scene at 320×240 instead of 640×480.
#include "util/crosscheck.h"
#include "util/device.h"
#include "util/flip_floors.h"
#include "util/image_check.h"
#include "util/mutations.h"
#include "util/scenes.h"

#include "scene/features.h"

#include <gtest/gtest.h>

#include <map>
#include <sstream>

namespace luz {
namespace {

struct Limits {
    double min_psnr = 0;            // 0: the target (60 dB, or 50 dB when the scene refracts)
    double max_fraction_over = 0.01;
    const char* why = "";           // where a scene has its own threshold: the reason
};

// Per-scene thresholds where the target does not hold or a scene has more fragile pixels than
// 1 %; docs/crosscheck.md explains each from the stage checks.
const std::map<std::string, Limits>& special_limits() {
    static const std::map<std::string, Limits> m = {
        // The eye rays of the image diagonal pass exactly through the floor/right-wall edge (camera
        // at height 1 and x = 0, the edge at x = 1, y = 0): floor and wall are hit at exactly the
        // same t. Both engines give the tie to the floor (the smaller scene index), but the hit
        // point is a corner point: where the reference's double point lies one ulp behind the
        // wall, the wall blocks its shadow ray and the kernels' float point is lit. 23 pixels of
        // 57,600, each a full-strength error: 38.5 dB.
        {"seed/14-cornell-box", {35.0, 0.001, "diagonal pixels hit the floor/wall corner edge exactly"}},
        // 7,381 spheres, most of them smaller than a pixel, with four levels of inter-reflection:
        // 0.5 % of the corner rays meet a silhouette within the float band at depth 2 to 5.
        {"spd/balls_s4", {60.0, 0.02, "inter-reflected silhouettes of sub-pixel spheres"}},
    };
    return m;
}

}  // namespace
}  // namespace luz

namespace luz::test {
void PrintTo(const CatalogueScene& s, std::ostream* os) { *os << s.name; }
}  // namespace luz::test

namespace luz {
namespace {

class ImageCrossCheck : public ::testing::TestWithParam<test::CatalogueScene> {};

TEST_P(ImageCrossCheck, KernelsAgreeWithTheReference) {
    const test::CatalogueScene& cs = GetParam();
    const Scene scene = test::load_catalogue_scene(cs);
    Limits limits;
    if (auto it = special_limits().find(cs.name); it != special_limits().end()) limits = it->second;
    if (limits.min_psnr == 0) limits.min_psnr = analyse_features(scene).refraction ? 50.0 : 60.0;

    const test::CrossCheck x = test::cross_check(test::test_device(), scene, test::test_settings());
    const std::string stem = test::identifier(cs.name);

    // Films: nothing non-finite anywhere.
    EXPECT_EQ(test::non_finite_values(x.kernel), 0u);
    EXPECT_EQ(test::non_finite_values(x.reference), 0u);
    EXPECT_EQ(x.stats.bad_samples, 0u);
    EXPECT_EQ(x.ref_totals.invalid, 0u);

    // Metrics against the scene's thresholds.
    test::ImageThresholds t;
    t.min_psnr = limits.min_psnr;
    t.max_fraction_over = limits.max_fraction_over;
    EXPECT_TRUE(test::images_agree("crosscheck", stem, x.kernel, x.reference, t)) << limits.why;

    // Every pixel over 1/255 is explained by a fragile decision.
    std::ostringstream list;
    for (std::size_t i = 0; i < x.unexplained_pixels.size() && i < 10; ++i)
        list << "\n  (" << x.unexplained_pixels[i].x << ", " << x.unexplained_pixels[i].y << ") " << x.unexplained_pixels[i].what;
    EXPECT_TRUE(x.unexplained_pixels.empty()) << x.unexplained_pixels.size() << " of " << x.over
                                              << " pixels over 1/255 have no fragile decision:" << list.str() << "\n  "
                                              << test::save_comparison("crosscheck", stem, x.kernel, x.reference);

    // Ray counts: eye and eye_hit identical, the others identical wherever nothing is fragile.
    for (const std::string& m : x.count_mismatches) ADD_FAILURE() << m;
    EXPECT_EQ(x.stats.rays.eye, x.ref_totals.eye);
    EXPECT_EQ(x.stats.rays.eye_hit, x.ref_totals.eye_hit);
    std::ostringstream counts;
    for (std::size_t i = 0; i < x.unexplained_counts.size() && i < 10; ++i)
        counts << "\n  (" << x.unexplained_counts[i].x << ", " << x.unexplained_counts[i].y << ") " << x.unexplained_counts[i].what;
    EXPECT_TRUE(x.unexplained_counts.empty()) << x.unexplained_counts.size() << " of " << x.differing_items
                                              << " work-items whose counts differ have no fragile decision:" << counts.str();

    std::printf("%s: %s; over 1/255: %zu (%s); work-items with other counts: %zu (%s); shadow %+lld reflected %+lld refracted %+lld\n",
                cs.name.c_str(), x.metrics.summary().c_str(), x.over, test::format_causes(x.over_causes).c_str(), x.differing_items,
                test::format_causes(x.count_causes).c_str(),
                static_cast<long long>(x.stats.rays.shadow) - static_cast<long long>(x.ref_totals.shadow),
                static_cast<long long>(x.stats.rays.reflected) - static_cast<long long>(x.ref_totals.reflected),
                static_cast<long long>(x.stats.rays.refracted) - static_cast<long long>(x.ref_totals.refracted));
}

INSTANTIATE_TEST_SUITE_P(Catalogue, ImageCrossCheck, ::testing::ValuesIn(test::catalogue()),
                         [](const ::testing::TestParamInfo<test::CatalogueScene>& p) { return test::identifier(p.param.name); });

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

}  // namespace
}  // namespace luz

namespace luz {
namespace {

// The cross-check must fail on a broken kernel: each deliberate bug (tests/util/mutations.h) on
// the scene where it shows leaves pixels over 1/255 that no fragile decision explains, and, by
// itself, more pixels over 1/255 than half the fragile ones (the band floor of
// tests/util/flip_floors.h), however many of them the probe would excuse one by one. This is
// what keeps the fragility probe from explaining real bugs away.
class BrokenKernels : public ::testing::TestWithParam<test::Mutation> {};

TEST_P(BrokenKernels, CrossCheckFailsOnThem) {
    const test::Mutation& m = GetParam();
    const std::string dir = test::broken_kernels(m);
    test::CatalogueScene cs;
    for (const test::CatalogueScene& c : test::catalogue())
        if (c.name == m.scene) cs = c;
    ASSERT_FALSE(cs.name.empty()) << m.scene;
    const Scene scene = test::load_catalogue_scene(cs);
    ::setenv("LUZ_KERNEL_DIR", dir.c_str(), 1);
    test::CrossCheck x;
    try {
        x = test::cross_check(test::test_device(), scene, test::test_settings(), {}, true);
    } catch (...) {
        ::unsetenv("LUZ_KERNEL_DIR");
        throw;
    }
    ::unsetenv("LUZ_KERNEL_DIR");
    EXPECT_GT(x.unexplained_pixels.size(), 0u) << m.name << " (" << m.what << ") on " << m.scene << ": " << x.metrics.summary();
    EXPECT_FALSE(test::within_band_floor(x.over, x.fragile_pixels))
        << m.name << ": " << x.over << " pixels over 1/255 with " << x.fragile_pixels << " fragile (floor " << test::band_floor(x.fragile_pixels) << ")";
    std::printf("%s on %s: %zu pixels over 1/255, %zu unexplained, %zu excused one by one; %zu fragile pixels, floor %.0f; %s\n", m.name.c_str(),
                m.scene.c_str(), x.over, x.unexplained_pixels.size(), x.over - x.unexplained_pixels.size(), x.fragile_pixels,
                test::band_floor(x.fragile_pixels), x.metrics.summary().c_str());
}

INSTANTIATE_TEST_SUITE_P(Mutations, BrokenKernels, ::testing::ValuesIn(test::mutations()),
                         [](const ::testing::TestParamInfo<test::Mutation>& p) { return p.param.name; });

}  // namespace
}  // namespace luz
