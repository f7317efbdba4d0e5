// The first render of a feature set (device_program.h, ColdStart): the cached universal kernel
// stands in for a scene whose own kernels are not cached, and renders what they render; without
// it the own kernels are built, after the caller is told. Each test has a binary cache of its own.
#include "cl/device.h"
#include "render/renderer.h"
#include "scene/load.h"
#include "util/error.h"
#include "util/test_dir.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

namespace luz {
namespace {

namespace fs = std::filesystem;

const Context& pocl() {
    static Context ctx(choose_device("cpu"));
    return ctx;
}

// A fresh, empty binary cache for the running test (PoCL's own cache stays warm: these builds
// are usually its hits).
std::string fresh_cache() { return test::own_test_dir("cold-start", true).string(); }

RenderSettings settings_with_cache(const std::string& dir) {
    RenderSettings s;
    s.progress = false;
    s.cache.dir = dir;
    s.kernel.render_only = true;
    return s;
}

RenderSettings universal_settings(const std::string& dir) {
    RenderSettings s = settings_with_cache(dir);
    s.kernel.universal = true;
    return s;
}

// Falls back to the universal kernel and counts the announced builds.
RenderSettings cold_start_settings(const std::string& dir, int* announced) {
    RenderSettings s = settings_with_cache(dir);
    s.cold_start.universal_fallback = true;
    s.cold_start.before_build = [announced] { ++*announced; };
    return s;
}

Scene sized(Scene s, int w, int h) {
    s.camera.width = w;
    s.camera.height = h;
    return s;
}

Scene diffuse_scene() { return sized(load_scene(LUZ_SOURCE_DIR "/scenes/seed/02-diffuse.json"), 48, 36); }

bool identical(const Image& a, const Image& b) {
    return a.width == b.width && a.height == b.height &&
           std::memcmp(a.rgb.data(), b.rgb.data(), a.rgb.size() * sizeof(float)) == 0;
}

// One scene per sampling mode, which the universal kernel reads at run time.
struct SamplingCase {
    const char* name;
    Scene (*scene)();
};

class UniversalKernel : public ::testing::TestWithParam<SamplingCase> {};

TEST_P(UniversalKernel, RendersBitForBitWhatTheScenesOwnKernelRenders) {
    const Scene scene = GetParam().scene();
    const std::string cache = LUZ_TEST_OUTPUT_DIR "/kernel-cache";
    KernelRenderer own(pocl(), scene, settings_with_cache(cache));
    KernelRenderer universal(pocl(), scene, universal_settings(cache));
    ASSERT_EQ(own.program().kind, ProgramKind::Specialised);
    ASSERT_EQ(universal.program().kind, ProgramKind::Universal);
    KernelRenderStats a, b;
    EXPECT_TRUE(identical(own.render(&a), universal.render(&b)));
    EXPECT_EQ(a.rays.eye, b.rays.eye);
    EXPECT_EQ(a.rays.shadow, b.rays.shadow);
    EXPECT_EQ(a.rays.reflected, b.rays.reflected);
    EXPECT_EQ(a.rays.refracted, b.rays.refracted);
}

INSTANTIATE_TEST_SUITE_P(Sampling, UniversalKernel,
                         ::testing::Values(SamplingCase{"stratified_default",
                                                        [] { return sized(default_scene(), 48, 36); }},
                                           SamplingCase{"centre_diffuse", diffuse_scene},
                                           SamplingCase{"spd_corners_balls",
                                                        [] {
                                                            Scene s = load_scene(LUZ_SOURCE_DIR
                                                                                 "/tests/scenes/spd/balls_s3.nff");
                                                            apply_spd_profile(s);
                                                            return sized(s, 40, 30);
                                                        }}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(ColdStart, WithoutTheUniversalKernelTheScenesOwnIsBuiltAfterSayingSo) {
    const std::string cache = fresh_cache();
    int announced = 0;
    const KernelRenderer r(pocl(), diffuse_scene(), cold_start_settings(cache, &announced));
    EXPECT_EQ(announced, 1);
    EXPECT_EQ(r.program().kind, ProgramKind::Specialised);
    EXPECT_FALSE(r.program().build.from_cache);
    EXPECT_TRUE(fs::exists(r.program().build.cache_file));
    EXPECT_TRUE(r.program().deferred_entry.empty());
    ASSERT_FALSE(r.program().universal_entry_missing.empty()) << "the universal kernel is wanted for next time";
    EXPECT_FALSE(fs::exists(r.program().universal_entry_missing));
}

TEST(ColdStart, TheCachedUniversalKernelStandsInAndTheOwnIsLeftForLater) {
    const std::string cache = fresh_cache();
    const KernelRenderer warm(pocl(), sized(default_scene(), 8, 8), universal_settings(cache));
    int announced = 0;
    const KernelRenderer r(pocl(), diffuse_scene(), cold_start_settings(cache, &announced));
    EXPECT_EQ(announced, 0) << "nothing was compiled";
    EXPECT_EQ(r.program().kind, ProgramKind::Universal);
    EXPECT_TRUE(r.program().build.from_cache);
    EXPECT_EQ(r.program().build.cache_file, warm.program().build.cache_file);
    EXPECT_TRUE(r.program().universal_entry_missing.empty());
    ASSERT_FALSE(r.program().deferred_entry.empty());
    EXPECT_FALSE(fs::exists(r.program().deferred_entry));

    // What a background builder does: the scene's own kernels into the cache; the next render uses them.
    const KernelRenderer builder(pocl(), diffuse_scene(), settings_with_cache(cache));
    EXPECT_EQ(builder.program().build.cache_file, r.program().deferred_entry);
    const KernelRenderer next(pocl(), diffuse_scene(), cold_start_settings(cache, &announced));
    EXPECT_EQ(next.program().kind, ProgramKind::Specialised);
    EXPECT_TRUE(next.program().build.from_cache);
    EXPECT_TRUE(next.program().deferred_entry.empty());
    EXPECT_EQ(announced, 0);
}

TEST(ColdStart, ACorruptOwnEntryIsDeletedAndTheUniversalKernelStandsIn) {
    const std::string cache = fresh_cache();
    const KernelRenderer warm(pocl(), sized(default_scene(), 8, 8), universal_settings(cache));
    int announced = 0;
    const std::string own_entry =
        KernelRenderer(pocl(), diffuse_scene(), settings_with_cache(cache)).program().build.cache_file;
    std::ofstream(own_entry, std::ios::binary | std::ios::trunc) << "not a program";
    const KernelRenderer r(pocl(), diffuse_scene(), cold_start_settings(cache, &announced));
    EXPECT_EQ(r.program().kind, ProgramKind::Universal);
    EXPECT_EQ(r.program().deferred_entry, own_entry);
    EXPECT_FALSE(fs::exists(own_entry));
    ASSERT_EQ(r.program().build.warnings.size(), 1u);
    EXPECT_THAT(r.program().build.warnings[0], ::testing::HasSubstr("was bad"));
}

// A speed or precision experiment computes something else: only its own kernels will do.
TEST(ColdStart, TheUniversalKernelNeverStandsInForAnExperiment) {
    const std::string cache = fresh_cache();
    const KernelRenderer warm(pocl(), sized(default_scene(), 8, 8), universal_settings(cache));
    int announced = 0;
    RenderSettings fast = cold_start_settings(cache, &announced);
    fast.kernel.fast_math = true;
    const KernelRenderer r(pocl(), diffuse_scene(), fast);
    EXPECT_EQ(r.program().kind, ProgramKind::Specialised);
    EXPECT_EQ(announced, 1);
    EXPECT_THAT(r.program().options, ::testing::HasSubstr("-cl-fast-relaxed-math"));
}

TEST(ColdStart, ARenderOnlyProgramHasNoStageKernels) {
    const KernelRenderer r(pocl(), diffuse_scene(), settings_with_cache(LUZ_TEST_OUTPUT_DIR "/kernel-cache"));
    EXPECT_NE(r.kernel(KernelId::Render), nullptr);
    EXPECT_NE(r.kernel(KernelId::ResolveCorners), nullptr);
    EXPECT_THROW(r.kernel(KernelId::Closest), InternalError);
}

}  // namespace
}  // namespace luz
