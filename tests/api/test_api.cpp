// luz::api through libluz.so alone (the public header, nothing of the engine): Settings::crop
// gives the full render's pixels bit for bit, on both engines; the Renderer's preparation and a
// second render; the cancel flag; bad settings as user errors naming them.
#include <luz/luz.h>

#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <string>

namespace {

using namespace luz::api;

// The default scene (a mirror, glass, a textured floor: every tile kind of work) at a size whose
// tiles of 16 samples the crops below cut across.
Settings small() {
    Settings s;
    s.width = 80;
    s.height = 60;
    s.kernel.tile = 16;
    s.alpha = true;
    return s;
}

// The crop's pixels of the full image, RGBA, compared as bits.
void expect_region(const Image& full, const Image& region, const Crop& c) {
    ASSERT_EQ(region.width, c.x1 - c.x0);
    ASSERT_EQ(region.height, c.y1 - c.y0);
    std::size_t differing = 0;
    for (int y = c.y0; y < c.y1; ++y)
        for (int x = c.x0; x < c.x1; ++x) {
            const float* a = &full.rgba[(static_cast<std::size_t>(y) * full.width + x) * 4];
            const float* b = &region.rgba[(static_cast<std::size_t>(y - c.y0) * region.width + (x - c.x0)) * 4];
            differing += std::memcmp(a, b, 4 * sizeof(float)) != 0;
        }
    EXPECT_EQ(differing, 0u) << "pixels of the crop that differ from the full render's";
}

TEST(Api, CropIsTheFullRendersRegionBitForBit) {
    const Scene scene = Scene::default_scene();
    for (int samples : {1, 2}) {
        Settings s = small();
        s.samples = samples;
        Stats full_stats;
        const Image full = render(scene, s, &full_stats);
        EXPECT_EQ(full_stats.pixels, 80u * 60u);
        const Crop c{13, 7, 61, 45};  // corners inside tiles, neither edge on a tile's
        s.crop = c;
        Stats crop_stats;
        const Image region = render(scene, s, &crop_stats);
        expect_region(full, region, c);
        EXPECT_EQ(crop_stats.pixels, 48u * 38u);
        EXPECT_LT(crop_stats.total(), full_stats.total()) << "the kernels trace the region's tiles only";
    }
}

TEST(Api, TwoCropsThatSplitTheFrameSumToItsRayCounts) {
    const Scene scene = Scene::default_scene();
    Settings s = small();
    Stats full, top, bottom;
    render(scene, s, &full);
    s.crop = Crop{0, 0, 80, 25};
    render(scene, s, &top);
    s.crop = Crop{0, 25, 80, 60};
    render(scene, s, &bottom);
    EXPECT_EQ(top.eye + bottom.eye, full.eye);
    EXPECT_EQ(top.eye_hit + bottom.eye_hit, full.eye_hit);
    EXPECT_EQ(top.shadow + bottom.shadow, full.shadow);
    EXPECT_EQ(top.reflected + bottom.reflected, full.reflected);
    EXPECT_EQ(top.refracted + bottom.refracted, full.refracted);
}

TEST(Api, ReferenceCropIsItsFullRendersRegion) {
    const Scene scene = Scene::default_scene();
    Settings s = small();
    s.width = 40, s.height = 30;
    s.engine = Engine::Reference;
    s.threads = 2;
    Stats full_stats;
    const Image full = render(scene, s, &full_stats);
    EXPECT_EQ(full_stats.engine, "reference");
    const Crop c{5, 3, 31, 22};
    s.crop = c;
    Stats crop_stats;
    expect_region(full, render(scene, s, &crop_stats), c);
    EXPECT_EQ(crop_stats.pixels, 40u * 30u) << "the reference renders the frame, then cuts the region";
    expect_region(full, render_reference(scene, s, nullptr, 1), c);
}

TEST(Api, ACropOutsideTheFrameOrEmptyIsAUserErrorNamingIt) {
    const Scene scene = Scene::default_scene();
    for (const Crop& c : {Crop{0, 0, 81, 10}, Crop{-1, 0, 10, 10}, Crop{10, 10, 10, 20}, Crop{0, 30, 80, 20}}) {
        Settings s = small();
        s.crop = c;
        try {
            render(scene, s);
            ADD_FAILURE() << "no error for the crop " << c.x0 << "," << c.y0 << "," << c.x1 << "," << c.y1;
        } catch (const Error& e) {
            EXPECT_TRUE(e.user());
            EXPECT_EQ(std::string(e.what()).rfind("settings.crop: the region ", 0), 0u) << e.what();
        }
    }
    Settings s = small();
    s.crop = Crop{0, 0, 10, 10};
    try {
        verify(scene, s);
        ADD_FAILURE() << "verify took a crop";
    } catch (const Error& e) {
        EXPECT_TRUE(e.user());
        EXPECT_NE(std::string(e.what()).find("settings.crop"), std::string::npos) << e.what();
    }
}

TEST(Api, ARendererSaysWhatItPreparedAndRendersAgainTheSameImage) {
    const Renderer renderer(Scene::default_scene(), small());
    const Preparation& p = renderer.preparation();
    ASSERT_EQ(p.devices.size(), 1u);
    EXPECT_FALSE(p.devices[0].name.empty());
    EXPECT_EQ(p.devices[0].kernel, "specialised");
    EXPECT_FALSE(p.features.empty());
    EXPECT_GT(p.bvh_primitives, 0u);
    EXPECT_NE(p.kernel_source.find("luz_render"), std::string::npos);
    EXPECT_GT(p.device_bytes, 0u);
    Stats a, b;
    const Image first = renderer.render(&a);
    const Image second = renderer.render(&b);
    ASSERT_EQ(first.rgba.size(), second.rgba.size());
    EXPECT_EQ(std::memcmp(first.rgba.data(), second.rgba.data(), first.rgba.size() * sizeof(float)), 0);
    EXPECT_EQ(a.total(), b.total());
    EXPECT_EQ(a.kernel, "specialised");
    EXPECT_EQ(a.tiles_done, a.tiles_total);
    EXPECT_EQ(a.tiles_total, 5u * 4u) << "80x60 in tiles of 16";
}

TEST(Api, TheCancelFlagStopsTheRender) {
    std::atomic<bool> cancel{false};
    Settings s = small();
    s.cancel = &cancel;
    const Renderer renderer(Scene::default_scene(), s);
    Stats whole;
    renderer.render(&whole);
    EXPECT_FALSE(whole.cancelled);
    cancel = true;
    Stats stopped;
    renderer.render(&stopped);
    EXPECT_TRUE(stopped.cancelled);
    EXPECT_LT(stopped.tiles_done, stopped.tiles_total);
    // With a progress callback as well, the flag is looked at after each tile.
    cancel = false;
    s.progress = [&cancel](std::size_t done, std::size_t) {
        if (done == 3) cancel = true;
        return true;
    };
    Stats watched;
    render(Scene::default_scene(), s, &watched);
    EXPECT_TRUE(watched.cancelled);
    EXPECT_LT(watched.tiles_done, watched.tiles_total);
}

}  // namespace
