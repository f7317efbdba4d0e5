// Several devices rendering one image (render/device_set.h): the image and every ray count equal
// the single-device render's bit for bit, on every example and SPD scene at two tile sizes; a
// device that fails mid-render has its tiles re-run on the others; Ctrl-C stops all of them.
// ctest runs this with POCL_DEVICES="pthread pthread" (two PoCL CPU devices); with fewer CPU
// devices the first one is used twice (two contexts and queues on one device), which still
// exercises the hand-out and the assembly.
#include "cl/device.h"
#include "cl/error.h"
#include "render/device_set.h"
#include "util/device.h"
#include "util/scenes.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>

namespace luz {
namespace {

std::vector<DeviceInfo> two_cpu_devices() {
    std::vector<DeviceInfo> cpus;
    for (const DeviceInfo& d : list_devices())
        if (d.type == "cpu") cpus.push_back(d);
    if (cpus.empty()) throw std::runtime_error("no CPU OpenCL device");
    if (cpus.size() == 1) cpus.push_back(cpus.front());
    cpus.resize(2);
    return cpus;
}

// Differing float values (by their bits), and a few of them for the message.
std::size_t differing(const Image& a, const Image& b, std::string* where = nullptr) {
    if (a.width != b.width || a.height != b.height) return a.rgb.size() + b.rgb.size();
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.rgb.size(); ++i)
        if (std::memcmp(&a.rgb[i], &b.rgb[i], sizeof(float)) != 0 && ++n <= 3 && where)
            *where += " value " + std::to_string(i) + ": " + std::to_string(a.rgb[i]) + " vs " +
                      std::to_string(b.rgb[i]) + ";";
    return n;
}

void expect_same_counts(const KernelRenderStats& a, const KernelRenderStats& b) {
    EXPECT_EQ(a.rays.eye, b.rays.eye);
    EXPECT_EQ(a.rays.eye_hit, b.rays.eye_hit);
    EXPECT_EQ(a.rays.shadow, b.rays.shadow);
    EXPECT_EQ(a.rays.reflected, b.rays.reflected);
    EXPECT_EQ(a.rays.refracted, b.rays.refracted);
    EXPECT_EQ(a.bad_samples, b.bad_samples);
}

struct Case {
    test::CatalogueScene scene;
    int tile;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.scene.name << " tile " << c.tile; }

// Every catalogue scene at 96×72 (SPD: 96×96): 12 tiles of 24 and 4 of 64 to share between
// the devices, every feature's code on both, at a twentieth of the catalogue sizes' cost (the
// full sizes made this suite 12 minutes of the CI's budget; the one-device cross-checks keep
// them).
test::CatalogueScene small(test::CatalogueScene s) {
    s.width = 96;
    s.height = s.spd ? 96 : 72;
    return s;
}

std::vector<Case> cases() {
    std::vector<Case> out;
    // 24: tiles that cut the packet kernel's 4×4 blocks and the SPD film's odd edge; 64: the
    // CPU default.
    for (const test::CatalogueScene& s : test::catalogue())
        for (int tile : {24, 64}) out.push_back(Case{small(s), tile});
    return out;
}

class MultiDevice : public ::testing::TestWithParam<Case> {};

// The single device at its own default tile edge against two devices at the case's: any tile
// size, any device count, the same bits.
TEST_P(MultiDevice, ImageAndRayCountsEqualOneDevice) {
    const Scene scene = test::load_catalogue_scene(GetParam().scene);
    const RenderSettings one_settings = test::test_settings();
    KernelRenderStats one_stats, many_stats;
    const Image one = DeviceSet({two_cpu_devices().front()}, scene, one_settings).render(&one_stats);

    RenderSettings s = test::test_settings();
    s.tile = GetParam().tile;
    DeviceSet set(two_cpu_devices(), scene, s);
    ASSERT_EQ(set.size(), 2u);
    const Image many = set.render(&many_stats);
    std::string where;
    EXPECT_EQ(differing(one, many, &where), 0u) << where;
    expect_same_counts(one_stats, many_stats);
    EXPECT_FALSE(many_stats.cancelled);
    EXPECT_TRUE(many_stats.warnings.empty());

    // The split adds up to the totals.
    ASSERT_EQ(many_stats.devices.size(), 2u);
    std::size_t tiles = 0;
    std::uint64_t rays = 0;
    for (const DeviceTally& d : many_stats.devices) {
        tiles += d.tiles;
        rays += d.rays.total();
        EXPECT_FALSE(d.failed);
        EXPECT_LE(d.seconds, many_stats.render_seconds);
    }
    EXPECT_EQ(tiles, many_stats.tiles_total);
    EXPECT_EQ(many_stats.tiles_done, many_stats.tiles_total);
    EXPECT_EQ(rays, many_stats.rays.total());
}

INSTANTIATE_TEST_SUITE_P(Catalogue, MultiDevice, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& p) {
                             return test::identifier(p.param.scene.name) + "_tile" + std::to_string(p.param.tile);
                         });

test::CatalogueScene catalogue_scene(const std::string& name) {
    for (const test::CatalogueScene& s : test::catalogue())
        if (s.name == name) return s;
    throw std::out_of_range(name);
}

// The second device's fourth tile fails as an OpenCL call would: the first device renders the
// rest, the image and counts are still the single device's, and the warning names the device.
TEST(MultiDeviceFailure, AFailedDevicesTilesAreRerunOnTheOthers) {
    const Scene scene = test::load_catalogue_scene(catalogue_scene("spd/tetra_s4"));
    KernelRenderStats one_stats;
    RenderSettings s = test::test_settings();
    s.tile = 32;
    const Image one = DeviceSet({two_cpu_devices().front()}, scene, s).render(&one_stats);

    const Context* failing = nullptr;
    std::atomic<int> taken{0};
    s.before_tile = [&](const Context& device, std::size_t) {
        if (&device == failing && ++taken == 4)
            throw ClError("clEnqueueNDRangeKernel", CL_OUT_OF_RESOURCES, "luz_render");
    };
    DeviceSet set(two_cpu_devices(), scene, s);
    failing = &set.device(1).context();
    KernelRenderStats stats;
    const Image many = set.render(&stats);
    EXPECT_GE(taken.load(), 4) << "the failing device took its fourth tile";
    EXPECT_EQ(differing(one, many), 0u);
    expect_same_counts(one_stats, stats);
    EXPECT_FALSE(stats.cancelled);
    ASSERT_EQ(stats.devices.size(), 2u);
    EXPECT_FALSE(stats.devices[0].failed);
    EXPECT_TRUE(stats.devices[1].failed);
    EXPECT_LE(stats.devices[1].tiles, 3u) << "at most the three tiles before the failure finished";
    EXPECT_EQ(stats.devices[0].tiles + stats.devices[1].tiles, stats.tiles_total);
    ASSERT_EQ(stats.warnings.size(), 1u);
    EXPECT_NE(stats.warnings[0].find(set.device(1).context().device_info().name), std::string::npos)
        << stats.warnings[0];
    EXPECT_NE(stats.warnings[0].find("CL_OUT_OF_RESOURCES"), std::string::npos) << stats.warnings[0];
}

// With every device failed the render is an error: the OpenCL one.
TEST(MultiDeviceFailure, NoDeviceLeftIsTheError) {
    const Scene scene = test::load_catalogue_scene(catalogue_scene("spd/tetra_s4"));
    RenderSettings s = test::test_settings();
    s.tile = 32;
    s.before_tile = [](const Context&, std::size_t tile) {
        if (tile >= 2) throw ClError("clEnqueueNDRangeKernel", CL_OUT_OF_RESOURCES, "luz_render");
    };
    DeviceSet set(two_cpu_devices(), scene, s);
    EXPECT_THROW(set.render(), ClError);
}

// Ctrl-C's flag, set after the first finished tile: both devices stop after their tiles in
// flight; each pixel is the uninterrupted render's or black (a scene of one sample per pixel:
// SPD corners would average a finished tile's corners with black ones).
TEST(MultiDeviceCancel, StopsEveryDevice) {
    const Scene scene = test::load_catalogue_scene(catalogue_scene("seed/12-mesh-shading"));
    std::atomic<bool> cancel{false};
    RenderSettings s = test::test_settings();
    s.tile = 16;
    KernelRenderStats full_stats;
    const Image full = DeviceSet(two_cpu_devices(), scene, s).render(&full_stats);
    s.cancel = &cancel;
    s.on_tile_done = [&](std::size_t, std::size_t) { cancel.store(true); };
    KernelRenderStats stats;
    const Image part = DeviceSet(two_cpu_devices(), scene, s).render(&stats);
    EXPECT_TRUE(stats.cancelled);
    EXPECT_GT(stats.tiles_done, 0u);
    EXPECT_LT(stats.tiles_done, stats.tiles_total / 2) << "at most the tiles in flight finish";
    EXPECT_LT(stats.rays.total(), full_stats.rays.total());
    ASSERT_EQ(part.rgb.size(), full.rgb.size());
    std::size_t wrong = 0, rendered = 0;
    for (std::size_t i = 0; i < part.rgb.size(); ++i) {
        rendered += part.rgb[i] != 0.0f;
        wrong += part.rgb[i] != 0.0f && part.rgb[i] != full.rgb[i];
    }
    EXPECT_GT(rendered, 0u);
    EXPECT_EQ(wrong, 0u);
}

}  // namespace
}  // namespace luz
