// Camera rays of every sampling mode (scene.h "Camera"), and the pixel loop: render() and
// render_pixel() agree bit for bit, the thread count changes nothing, the counters add up.
#include "builders.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace luz {
namespace {

using test::radians;

Scene camera_scene(int w, int h, double fov, PixelSampling sampling, int n = 1) {
    Scene s;
    s.camera.eye = {1, 2, 3};
    s.camera.look_at = {1, 2, -7};
    s.camera.up = {0.3, 1, 0};  // not perpendicular to the view direction: only a hint
    s.camera.width = w;
    s.camera.height = h;
    s.camera.fov_y_deg = fov;
    s.camera.sampling = sampling;
    s.camera.samples_per_axis = n;
    return s;
}

double angle_between(glm::dvec3 a, glm::dvec3 b) {
    return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0));
}

struct FrustumCase {
    int w, h;
    double fov;
};

class CameraRays : public testing::TestWithParam<FrustumCase> {};

TEST_P(CameraRays, SpanTheVerticalFieldOfViewAndTheAspect) {
    const FrustumCase& c = GetParam();
    ref::Renderer<double> r(camera_scene(c.w, c.h, c.fov, PixelSampling::Centre));
    const glm::dvec3 forward(0, 0, -1);
    // right = normalize(cross(d, up)), u = cross(right, d)
    const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(0.3, 1, 0)));
    const glm::dvec3 up = glm::cross(right, forward);
    const double tan_half = std::tan(radians(c.fov) / 2), aspect = double(c.w) / c.h;

    const auto centre = r.camera_ray(c.w / 2.0, c.h / 2.0);
    EXPECT_EQ(glm::dvec3(centre.origin), glm::dvec3(1, 2, 3));
    EXPECT_NEAR(angle_between(centre.direction, forward), 0.0, 1e-12);
    // The top edge is fov/2 above the centre, along u; y runs down the image.
    const auto top = r.camera_ray(c.w / 2.0, 0.0);
    EXPECT_NEAR(angle_between(top.direction, forward), radians(c.fov) / 2, 1e-12);
    EXPECT_GT(glm::dot(glm::dvec3(top.direction), up), 0.0);
    const auto bottom = r.camera_ray(c.w / 2.0, double(c.h));
    EXPECT_LT(glm::dot(glm::dvec3(bottom.direction), up), 0.0);
    // The right edge: atan(aspect·tan(fov/2)) to the right.
    const auto right_edge = r.camera_ray(double(c.w), c.h / 2.0);
    EXPECT_NEAR(angle_between(right_edge.direction, forward), std::atan(aspect * tan_half), 1e-12);
    EXPECT_GT(glm::dot(glm::dvec3(right_edge.direction), right), 0.0);
    // A general point: the direction of d + x·right + y·u.
    const double sx = 0.3 * c.w, sy = 0.8 * c.h;
    const glm::dvec3 want =
        forward + ((2 * sx / c.w - 1) * aspect * tan_half) * right + ((1 - 2 * sy / c.h) * tan_half) * up;
    EXPECT_NEAR(angle_between(r.camera_ray(sx, sy).direction, want), 0.0, 1e-12);
    EXPECT_NEAR(glm::length(glm::dvec3(r.camera_ray(sx, sy).direction)), 1.0, 1e-15);
}

INSTANTIATE_TEST_SUITE_P(Frusta, CameraRays,
                         testing::Values(FrustumCase{512, 512, 45}, FrustumCase{640, 360, 30}, FrustumCase{10, 20, 90},
                                         FrustumCase{1, 1, 1}, FrustumCase{300, 200, 170}));

// A scene with something to see everywhere: a tilted checker plane and a mask surface, so that
// neighbouring samples differ and the mask address matters.
Scene busy_scene(PixelSampling sampling, int n = 1) {
    Scene s = camera_scene(13, 9, 50, sampling, n);
    Texture checker;
    checker.kind = TextureKind::Checker;
    checker.colour_a = Color(1, 0.5, 0.2);
    checker.colour_b = Color(0.1, 0.2, 0.9);
    checker.scale = 3;
    s.textures = {checker};
    Material floor = test::plain(Color(0.3), Color(0.7));
    floor.texture = 0;
    Material screen = test::plain(Color(0.5, 0.1, 0.1), Color(0.3));
    screen.transparency = Transparency::Mask;
    screen.kt = 0.4;
    s.materials = {floor, screen};
    s.planes = {test::plane({0, 0, -5}, {0.2, 1, 0.6}, 0)};
    s.spheres = {Sphere{{1.5, 2.2, -3}, 0.8, 1}};
    s.lights = {test::point_light({3, 6, 0}, Color(0.8))};
    s.ambient = Color(0.2);
    s.background = Color(0.05, 0.1, 0.2);
    return s;
}

struct ModeCase {
    PixelSampling sampling;
    int n;
};

class PixelLoop : public testing::TestWithParam<ModeCase> {};

TEST_P(PixelLoop, RenderPixelIsRendersPixelAndThreadsChangeNothing) {
    const ModeCase& c = GetParam();
    const Scene s = busy_scene(c.sampling, c.n);
    ref::Renderer<double> r(s);
    ref::RayCounts one, many;
    const Image a = r.render(&one, 1);
    const Image b = r.render(&many, 3);
    EXPECT_EQ(a.rgb, b.rgb);
    EXPECT_EQ(one.total(), many.total());
    EXPECT_EQ(one.shadow, many.shadow);
    EXPECT_EQ(one.eye_hit, many.eye_hit);
    const int w = s.camera.width, h = s.camera.height;
    const std::uint64_t eye = c.sampling == PixelSampling::SpdCorners   ? std::uint64_t(w + 1) * (h + 1)
                              : c.sampling == PixelSampling::Stratified ? std::uint64_t(w) * h * c.n * c.n
                                                                        : std::uint64_t(w) * h;
    EXPECT_EQ(one.eye, eye);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const Color p = r.render_pixel(x, y);
            for (int k = 0; k < 3; ++k) EXPECT_EQ(a.pixel(x, y)[k], float(p[k])) << x << "," << y;
        }
}

// Ctrl-C's flag, set from the row hook once the first row has finished, on two threads: each
// thread finishes the row it holds and takes no other. The rows done are the first ones, each
// exactly as an uninterrupted render makes it; the rows below them are black. A flag that stays
// clear changes nothing.
TEST_P(PixelLoop, CancelStopsAtARowAndSaysSo) {
    const ModeCase& c = GetParam();
    const Scene s = busy_scene(c.sampling, c.n);
    ref::Renderer<double> r(s);
    const Image full = r.render(nullptr, 2);
    std::atomic<bool> stop{false};
    std::atomic<int> rows_finished{0};
    bool cancelled = false;
    ref::RayCounts counts;
    const Image part = r.render(&counts, 2, &stop, &cancelled, [&](int) {
        ++rows_finished;
        stop.store(true);
    });
    EXPECT_TRUE(cancelled);
    // Rows of samples: pixel rows, or rows of corners (a pixel needs its two corner rows).
    const bool corners = c.sampling == PixelSampling::SpdCorners;
    const int sample_rows = rows_finished.load();
    const int pixel_rows = corners ? sample_rows - 1 : sample_rows;
    EXPECT_GE(sample_rows, 1);
    EXPECT_LE(sample_rows, 2) << "each of the two threads finishes the row it holds, and no other";
    ASSERT_LT(pixel_rows, s.camera.height);
    const int w = s.camera.width;
    const std::uint64_t eye_per_row = corners ? std::uint64_t(w + 1) : std::uint64_t(w) * c.n * c.n;
    EXPECT_EQ(counts.eye, eye_per_row * std::uint64_t(sample_rows));
    for (int y = 0; y < s.camera.height; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < 3; ++k)
                EXPECT_EQ(part.pixel(x, y)[k], y < pixel_rows ? full.pixel(x, y)[k] : 0.0f) << x << "," << y;

    std::atomic<bool> go{false};
    const Image all = r.render(nullptr, 2, &go, &cancelled);
    EXPECT_FALSE(cancelled);
    EXPECT_EQ(all.rgb, full.rgb);
}

TEST_P(PixelLoop, PixelsAreTheMeanOfTheirSamples) {
    const ModeCase& c = GetParam();
    const Scene s = busy_scene(c.sampling, c.n);
    ref::Renderer<double> r(s);
    for (const auto& [x, y] : {std::pair{0, 0}, std::pair{6, 4}, std::pair{12, 8}, std::pair{3, 7}}) {
        Color want(0.0);
        if (c.sampling == PixelSampling::Centre) {
            want = r.trace(r.camera_ray(x + 0.5, y + 0.5), 1, Color(1.0), x, y, nullptr);
        } else if (c.sampling == PixelSampling::SpdCorners) {
            // Each corner is its own eye sample, addressed by the corner (the mask pattern).
            for (const auto& [i, j] :
                 {std::pair{x, y}, std::pair{x + 1, y}, std::pair{x, y + 1}, std::pair{x + 1, y + 1}})
                want += 0.25 * r.trace(r.camera_ray(i, j), 1, Color(1.0), i, j, nullptr);
        } else {
            for (int j = 0; j < c.n; ++j)
                for (int i = 0; i < c.n; ++i)
                    want +=
                        r.trace(r.camera_ray(x + (i + 0.5) / c.n, y + (j + 0.5) / c.n), 1, Color(1.0), x, y, nullptr);
            want /= double(c.n * c.n);
        }
        const Color got = r.render_pixel(x, y);
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-15) << x << "," << y;
    }
}

// Named by mode (GoogleTest would print the struct's bytes).
INSTANTIATE_TEST_SUITE_P(Modes, PixelLoop,
                         testing::Values(ModeCase{PixelSampling::Centre, 1}, ModeCase{PixelSampling::SpdCorners, 1},
                                         ModeCase{PixelSampling::Stratified, 1},
                                         ModeCase{PixelSampling::Stratified, 3}),
                         [](const testing::TestParamInfo<ModeCase>& p) {
                             return p.param.sampling == PixelSampling::Centre ? std::string("centre")
                                    : p.param.sampling == PixelSampling::SpdCorners
                                        ? std::string("spd_corners")
                                        : "stratified_" + std::to_string(p.param.n);
                         });

TEST(PixelLoop, ImageRowsRunDownwards) {
    // A ball above the view's centre appears in the top half of the image.
    Scene s = camera_scene(8, 8, 40, PixelSampling::Centre);
    s.camera.up = {0, 1, 0};
    s.materials = {test::plain(Color(1.0), Color(0.0))};
    s.ambient = Color(1.0);
    s.spheres = {Sphere{{1, 2 + 2.0, -7}, 1.0, 0}};
    const Image img = ref::Renderer<double>(s).render(nullptr, 1);
    EXPECT_EQ(img.pixel(4, 1)[0], 1.0f);
    EXPECT_EQ(img.pixel(4, 6)[0], 0.0f);
}

}  // namespace
}  // namespace luz
