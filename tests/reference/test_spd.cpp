// SPD ray statistics: the standard-size scenes under the SPD testing profile (513×513 corner
// rays, depth 5, no cut-off) against the table of ../shared/scenes/spd/README.md (copied below),
// to within 1 %. The scene files are the copies in tests/scenes/spd (CC0, see its README).
//
// What we found (docs/reference.md, "SPD statistics"): every count comes out 0.06–0.47 % above
// the table because scene.h makes the image *edges* span NFF's `angle`, whereas the tracer that
// produced the table made the angle span the centres of the outermost pixels of the 512-pixel
// image, as the NFF specification defines it (a frustum 512/511 wider); with that frustum the
// counts agree to within 0.12 %. The test keeps scene.h's convention.
#include "builders.h"

#include "scene/load.h"

#include <cstdio>

namespace luz {
namespace {

struct SpdTable {
    const char* file;
    std::uint64_t eye_hit, reflected, refracted, shadow;
};

class SpdStatistics : public testing::TestWithParam<SpdTable> {};

void expect_within_one_percent(const char* what, std::uint64_t got, std::uint64_t want) {
    if (want == 0) {
        EXPECT_EQ(got, 0u) << what;
        return;
    }
    const double off = (double(got) - double(want)) / double(want);
    EXPECT_LT(std::abs(off), 0.01) << what << ": " << got << " against " << want;
}

TEST_P(SpdStatistics, RayCountsMatchThePublishedTable) {
    const SpdTable& t = GetParam();
    Scene scene = load_scene(std::string(LUZ_SOURCE_DIR) + "/tests/scenes/spd/" + t.file);
    apply_spd_profile(scene);
    ref::Renderer<double> renderer(scene);
    ref::RayCounts c;
    const Image image = renderer.render(&c);
    write_image(test::output_path(std::string(t.file) + ".png"), image);
    std::printf("%s: eye %llu, eye_hit %llu, reflected %llu, refracted %llu, shadow %llu, invalid %llu\n", t.file,
                (unsigned long long)c.eye, (unsigned long long)c.eye_hit, (unsigned long long)c.reflected,
                (unsigned long long)c.refracted, (unsigned long long)c.shadow, (unsigned long long)c.invalid);

    EXPECT_EQ(c.eye, 513u * 513u);
    EXPECT_EQ(c.invalid, 0u);
    expect_within_one_percent("eye rays that hit", c.eye_hit, t.eye_hit);
    expect_within_one_percent("reflected rays", c.reflected, t.reflected);
    expect_within_one_percent("refracted rays", c.refracted, t.refracted);
    expect_within_one_percent("shadow rays", c.shadow, t.shadow);
}

// The SPD Readme's statistics for the standard sizes (513×513 eye rays).
INSTANTIATE_TEST_SUITE_P(StandardSizes, SpdStatistics,
                         testing::Values(SpdTable{"balls_s4.nff", 263169, 175095, 0, 954368},
                                         SpdTable{"teapot_s12.nff", 161120, 225248, 0, 407656},
                                         SpdTable{"tetra_s6.nff", 49788, 0, 0, 46112}),
                         [](const testing::TestParamInfo<SpdTable>& i) {
                             std::string name = i.param.file;
                             return name.substr(0, name.find('.'));
                         });

}  // namespace
}  // namespace luz
