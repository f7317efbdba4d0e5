#include "util/catalogue_agreement.h"

#include "util/image_check.h"

#include "scene/features.h"

#include <gtest/gtest.h>

#include <map>
#include <sstream>

namespace luz::test {

namespace {

struct Limits {
    double min_psnr = 0;  // 0: the target (60 dB, or 50 dB when the scene refracts)
    double max_fraction_over = 0.01;
    const char* why = "";  // where a scene has its own threshold: the reason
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

void expect_catalogue_agreement(const std::string& stem, const std::string& catalogue_name, const Scene& scene,
                                const CrossCheck& x) {
    Limits limits;
    if (auto it = special_limits().find(catalogue_name); it != special_limits().end()) limits = it->second;
    if (limits.min_psnr == 0) limits.min_psnr = analyse_features(scene).refraction ? 50.0 : 60.0;

    // Films: nothing non-finite anywhere.
    EXPECT_EQ(non_finite_values(x.kernel), 0u) << stem;
    EXPECT_EQ(non_finite_values(x.reference), 0u) << stem;
    EXPECT_EQ(x.stats.bad_samples, 0u) << stem;
    EXPECT_EQ(x.ref_totals.invalid, 0u) << stem;

    // Metrics against the scene's thresholds.
    ImageThresholds t;
    t.min_psnr = limits.min_psnr;
    t.max_fraction_over = limits.max_fraction_over;
    EXPECT_TRUE(images_agree("crosscheck", stem, x.kernel, x.reference, t)) << limits.why;

    // Every pixel over 1/255 is explained by a fragile decision.
    std::ostringstream list;
    for (std::size_t i = 0; i < x.unexplained_pixels.size() && i < 10; ++i)
        list << "\n  (" << x.unexplained_pixels[i].x << ", " << x.unexplained_pixels[i].y << ") "
             << x.unexplained_pixels[i].what;
    EXPECT_TRUE(x.unexplained_pixels.empty()) << stem << ": " << x.unexplained_pixels.size() << " of " << x.over
                                              << " pixels over 1/255 have no fragile decision:" << list.str() << "\n  "
                                              << save_comparison("crosscheck", stem, x.kernel, x.reference);

    // Ray counts: eye and eye_hit identical, the others identical wherever nothing is fragile.
    for (const std::string& m : x.count_mismatches) ADD_FAILURE() << stem << ": " << m;
    EXPECT_EQ(x.stats.rays.eye, x.ref_totals.eye) << stem;
    EXPECT_EQ(x.stats.rays.eye_hit, x.ref_totals.eye_hit) << stem;
    std::ostringstream counts;
    for (std::size_t i = 0; i < x.unexplained_counts.size() && i < 10; ++i)
        counts << "\n  (" << x.unexplained_counts[i].x << ", " << x.unexplained_counts[i].y << ") "
               << x.unexplained_counts[i].what;
    EXPECT_TRUE(x.unexplained_counts.empty())
        << stem << ": " << x.unexplained_counts.size() << " of " << x.differing_items
        << " work-items whose counts differ have no fragile decision:" << counts.str();
}

}  // namespace luz::test
