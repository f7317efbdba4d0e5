// What `luz verify`, `luz info` and `luz bench` print, as luz::api gives it through libluz.so
// (the public headers alone): verify's report (its worst pixels in order, the floors, the same
// verdict whether the API prepares the render or the caller does), a scene's info against what a
// Renderer prepares for it, the device choice, and the benchmark's validated results with the
// rays a plain render of the same scene traces.
#include <luz/luz.h>

#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

namespace {

using namespace luz::api;

Settings tiny() {
    Settings s;
    s.width = 40;
    s.height = 30;
    return s;
}

bool is_user_error(const std::function<void()>& f, const std::string& part) {
    try {
        f();
    } catch (const Error& e) {
        return e.user() && std::string(e.what()).find(part) != std::string::npos;
    }
    return false;
}

TEST(ApiReports, VerifyListsTheWorstPixelsInOrderWithTheirDecisions) {
    VerifyOptions o;
    o.pixels = 300;
    o.worst = 7;
    Stats stats;
    const VerifyResult v = verify(Scene::default_scene(), tiny(), o, &stats);
    EXPECT_TRUE(v.pass) << v.summary;
    EXPECT_EQ(v.sampled, 300u);
    ASSERT_EQ(v.worst.size(), 7u);
    // The first is the sample's maximum, where max_abs says it is; the rest follow in order.
    EXPECT_EQ(v.worst[0].error, v.max_abs);
    EXPECT_EQ(v.worst[0].x, v.worst_x);
    EXPECT_EQ(v.worst[0].y, v.worst_y);
    for (std::size_t i = 0; i < v.worst.size(); ++i) {
        const VerifyPixel& p = v.worst[i];
        if (i) {
            EXPECT_LE(p.error, v.worst[i - 1].error);
        }
        EXPECT_TRUE(p.x >= 0 && p.x < 40 && p.y >= 0 && p.y < 30);
        EXPECT_EQ(p.fragile, !p.cause.empty()) << "a fragile pixel names its decision, another none";
        EXPECT_FALSE(p.unexplained()) << "a passing verdict has no unexplained pixel";
    }
    EXPECT_TRUE(v.within_floors);
    EXPECT_LE(static_cast<double>(v.over), v.over_floor);
    EXPECT_GE(v.psnr, v.psnr_floor);
    EXPECT_GT(v.over_floor, 0.0);
    EXPECT_DOUBLE_EQ(v.fraction_over, static_cast<double>(v.over) / 300.0);
    EXPECT_GT(stats.total(), 0u);
    EXPECT_EQ(stats.engine, "kernels");
}

TEST(ApiReports, VerifyOnAPreparedRendererJudgesAsVerifyOnTheScene) {
    VerifyOptions o;
    o.pixels = 200;
    o.seed = 3;
    o.min_psnr = 500;  // over what float kernels reach: the same FAIL both ways
    const VerifyResult a = verify(Scene::default_scene(), tiny(), o);
    const Renderer renderer(Scene::default_scene(), tiny());
    const VerifyResult b = verify(renderer, o);
    const VerifyResult c = verify(renderer, o);  // and again on the same preparation
    for (const VerifyResult* r : {&b, &c}) {
        EXPECT_FALSE(r->pass);
        EXPECT_EQ(r->min_psnr, 500);
        EXPECT_EQ(r->summary, a.summary);
        EXPECT_EQ(r->max_abs, a.max_abs);
        EXPECT_EQ(r->fragile, a.fragile);
        ASSERT_EQ(r->worst.size(), a.worst.size());
        for (std::size_t i = 0; i < a.worst.size(); ++i) {
            EXPECT_EQ(r->worst[i].x, a.worst[i].x);
            EXPECT_EQ(r->worst[i].kernel, a.worst[i].kernel);
            EXPECT_EQ(r->worst[i].reference, a.worst[i].reference);
            EXPECT_EQ(r->worst[i].detail, a.worst[i].detail);
        }
    }
}

TEST(ApiReports, VerifyRefusesWhatItCannotJudge) {
    Settings cropped = tiny();
    cropped.crop = Crop{0, 0, 8, 8};
    const Renderer crop_renderer(Scene::default_scene(), cropped);
    EXPECT_TRUE(is_user_error([&] { verify(crop_renderer); }, "settings.crop"));
    Settings reference = tiny();
    reference.engine = Engine::Reference;
    const Renderer reference_renderer(Scene::default_scene(), reference);
    EXPECT_TRUE(is_user_error([&] { verify(reference_renderer); }, "settings.engine"));
    VerifyOptions o;
    o.worst = -1;
    EXPECT_TRUE(is_user_error([&] { verify(Scene::default_scene(), tiny(), o); }, "worst"));
}

TEST(ApiReports, InfoAgreesWithWhatARendererPrepares) {
    const Scene scene = apply(Scene::default_scene(), tiny());
    const SceneInfo info = luz::api::info(scene);
    EXPECT_EQ(info.primitives, 5u) << "the default scene: 4 spheres and a plane";
    ASSERT_FALSE(info.description.empty());
    for (const std::string& line : info.description)
        EXPECT_NE(line.rfind("scene: ", 0), 0u) << "Scene::source() names it";
    EXPECT_NE(info.description[0].find("40x30"), std::string::npos) << info.description[0];
    const Renderer renderer(scene);
    const Preparation& p = renderer.preparation();
    EXPECT_EQ(info.features, p.features);
    EXPECT_EQ(info.bvh_nodes, p.bvh_nodes);
    EXPECT_EQ(info.bvh_leaves, p.bvh_leaves);
    EXPECT_EQ(info.bvh_depth, p.bvh_depth);
    EXPECT_EQ(info.bvh_sah_cost, p.bvh_sah_cost);
    EXPECT_EQ(info.device_bytes, p.device_bytes);
    EXPECT_GT(info.host_scene_bytes, 0u);
    EXPECT_GT(info.host_layout_bytes, 0u);
    // The device adds its own options to the scene's: every one of the scene's is in the program's.
    std::size_t start = 0;
    while (start < info.build_options.size()) {
        const std::size_t end = info.build_options.find(' ', start);
        const std::string option = info.build_options.substr(start, end - start);
        EXPECT_NE(p.build_options.find(option), std::string::npos) << option << " not in " << p.build_options;
        start = end == std::string::npos ? end : end + 1;
    }
    EXPECT_NE(info.build_options.find("-DLUZ_HAS_SPHERES=1"), std::string::npos);
}

TEST(ApiReports, ChoosingDevices) {
    const std::vector<Device> all = devices();
    ASSERT_FALSE(all.empty());
    const Device first = choose_device("0");
    EXPECT_EQ(first.index, 0u);
    EXPECT_EQ(first.name, all[0].name);
    EXPECT_FALSE(first.driver.empty());
    EXPECT_EQ(choose_devices("all").size(), all.size());
    EXPECT_TRUE(is_user_error([] { choose_device("no such device"); }, "no such device"));
    EXPECT_TRUE(is_user_error([] { choose_devices("0,,0"); }, ""));
    if (all.size() > 1) {
        EXPECT_TRUE(is_user_error([] { choose_device("all"); }, "several devices"));
    }
}

TEST(ApiReports, BenchValidatesEachSceneAndCountsThePlainRendersRays) {
    BenchOptions o;
    o.device = "0";
    o.size = 24;
    o.repeat = 2;
    o.verify_pixels = 200;
    std::vector<std::string> announced;
    o.on_scene = [&](const BenchScene& b, const Device&) { announced.push_back(b.name); };
    const std::vector<BenchDevice> results = bench(o);
    ASSERT_EQ(results.size(), 1u);
    const BenchDevice& d = results[0];
    EXPECT_EQ(d.device.index, 0u);
    const std::vector<BenchScene> scenes = bench_scenes(24);
    ASSERT_EQ(d.scenes.size(), scenes.size());
    ASSERT_EQ(announced.size(), scenes.size());
    EXPECT_EQ(d.validated, scenes.size());
    EXPECT_GT(d.score, 0.0);
    for (std::size_t i = 0; i < scenes.size(); ++i) {
        const BenchSceneResult& r = d.scenes[i];
        EXPECT_EQ(r.scene.name, scenes[i].name);
        EXPECT_EQ(announced[i], scenes[i].name);
        EXPECT_TRUE(r.verdict.pass) << r.scene.name << ": " << r.verdict.summary;
        EXPECT_EQ(r.verdict.sampled, 200u);
        EXPECT_EQ(r.seconds, r.stats.render_seconds);
        // The same scene rendered plainly traces the rays the benchmark counted.
        const Scene scene = bench_scene(scenes[i], 24);
        EXPECT_EQ(scene.width(), 24);
        Stats plain;
        render(scene, {}, &plain);
        EXPECT_EQ(plain.total(), r.stats.total()) << r.scene.name;
        EXPECT_EQ(plain.eye_hit, r.stats.eye_hit) << r.scene.name;
    }
    BenchOptions bad;
    bad.size = 4;
    EXPECT_TRUE(is_user_error([&] { bench(bad); }, "size"));
    bad = {};
    bad.device = "no such device";
    EXPECT_TRUE(is_user_error([&] { bench(bad); }, "no such device"));
}

}  // namespace
