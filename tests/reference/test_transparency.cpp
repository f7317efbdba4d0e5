// Transparency without refraction (docs/model.md): a layer in front of a lit sphere.
//   Interpolated  I = (1 − kt)·I1 + kt·I2      (kt = 0.5: the mean of the two colours)
//   Filtered      I = I1 + kt·Ot·I2
//   Mask          I = I1 or I2 pixel by pixel, the ordered pattern's density following kt
// I1 is the layer rendered opaque (its local colour and mirror ray), I2 the scene without it.
#include "builders.h"

namespace luz {
namespace {

// An 8×8 image of a red ball at the origin behind a layer z = 2 facing the camera. The light sits
// between the layer and the ball, so the layer's own shading (ambient only: the light is behind
// it) and the ball's lighting do not depend on each other.
Scene layered(Transparency mode, double kt, Color ot, bool with_layer = true) {
    Scene s;
    s.camera.eye = {0, 0, 6};
    s.camera.look_at = {0, 0, 0};
    s.camera.width = s.camera.height = 8;
    s.camera.fov_y_deg = 30;
    s.background = Color(0.1, 0.2, 0.4);
    s.ambient = Color(0.3);
    Material layer = test::plain(Color(0.2, 0.9, 0.4), Color(0.5));
    layer.kr = Color(0.25);
    layer.transparency = mode;
    layer.kt = kt;
    layer.ot = ot;
    s.materials = {test::plain(Color(0.2, 0.0, 0.0), Color(0.9, 0.1, 0.1), Color(0.5), 20), layer};
    s.spheres = {Sphere{{0, 0, 0}, 1.2, 0}};
    if (with_layer) s.planes = {test::plane({0, 0, 2}, {0, 0, 1}, 1)};
    s.lights = {test::point_light({0.8, 1.0, 1.7}, Color(1.0))};
    return s;
}

Image render(const Scene& s) { return ref::Renderer<double>(s).render(nullptr, 1); }

struct Layers {
    Image combined, front, behind;
};

Layers layers(Transparency mode, double kt, Color ot = Color(1.0)) {
    return {render(layered(mode, kt, ot)), render(layered(Transparency::None, kt, ot)),
            render(layered(mode, kt, ot, false))};
}

void expect_pixels(const Layers& l, auto&& want, double tol = 1e-6) {
    for (int y = 0; y < l.combined.height; ++y)
        for (int x = 0; x < l.combined.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const double i1 = l.front.pixel(x, y)[c], i2 = l.behind.pixel(x, y)[c];
                // The film is float: compare to float rounding of values near 1.
                EXPECT_NEAR(l.combined.pixel(x, y)[c], want(i1, i2, x, y, c), tol) << x << "," << y << " channel " << c;
            }
}

class Interpolated : public testing::TestWithParam<double> {};

TEST_P(Interpolated, IsTheKtMixOfTheLayerAndWhatIsBehind) {
    const double kt = GetParam();
    expect_pixels(layers(Transparency::Interpolated, kt),
                  [&](double i1, double i2, int, int, int) { return (1 - kt) * i1 + kt * i2; });
}

INSTANTIATE_TEST_SUITE_P(Kt, Interpolated, testing::Values(0.0, 0.25, 0.5, 0.9, 1.0));

TEST(Interpolated, HalfTransparentIsTheMeanOfTheTwoColours) {
    const Layers l = layers(Transparency::Interpolated, 0.5);
    // The centre pixels see the ball through the layer; the ball is not background there.
    EXPECT_GT(l.behind.pixel(4, 4)[0], 0.3f);
    expect_pixels(l, [](double i1, double i2, int, int, int) { return 0.5 * (i1 + i2); });
}

struct FilterCase {
    double kt;
    Color ot;
};

class Filtered : public testing::TestWithParam<FilterCase> {};

TEST_P(Filtered, AddsWhatIsBehindThroughTheFilterColour) {
    const FilterCase& f = GetParam();
    expect_pixels(layers(Transparency::Filtered, f.kt, f.ot),
                  [&](double i1, double i2, int, int, int c) { return i1 + f.kt * f.ot[c] * i2; });
}

INSTANTIATE_TEST_SUITE_P(Filters, Filtered,
                         testing::Values(FilterCase{0.5, Color(1.0)}, FilterCase{0.8, Color(1.0, 0.5, 0.0)},
                                         FilterCase{1.0, Color(0.0, 0.0, 1.0)}));

// The screen-door pattern of scene.h, written out again: pixel (x, y) drops the surface when
// (bayer4[y mod 4][x mod 4] + 0.5)/16 < kt.
bool dropped(int x, int y, double kt) {
    const int bayer4[4][4] = {{0, 8, 2, 10}, {12, 4, 14, 6}, {3, 11, 1, 9}, {15, 7, 13, 5}};
    return (bayer4[y % 4][x % 4] + 0.5) / 16.0 < kt;
}

class Mask : public testing::TestWithParam<double> {};

TEST_P(Mask, DrawsTheLayerOrWhatIsBehindPixelByPixel) {
    const double kt = GetParam();
    const Layers l = layers(Transparency::Mask, kt);
    int drops = 0;
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) drops += dropped(x, y, kt);
    // The pattern's density follows kt in steps of 1/16.
    EXPECT_NEAR(drops / 64.0, kt, 1.0 / 32.0);
    expect_pixels(
        l, [&](double i1, double i2, int x, int y, int) { return dropped(x, y, kt) ? i2 : i1; }, 0.0);
}

INSTANTIATE_TEST_SUITE_P(Kt, Mask, testing::Values(0.0, 0.25, 0.5, 0.7, 1.0));

TEST(Mask, ShadowsFollowThePatternOfTheEyeSample) {
    // A mask sheet between a light and the floor: the floor is lit in exactly the pixels where
    // the sheet is dropped, because the shadow rays belong to that pixel's eye sample.
    Scene s;
    s.camera.eye = {0, 5, 0.001};
    s.camera.look_at = {0, 0, 0};
    s.camera.width = s.camera.height = 8;
    s.camera.fov_y_deg = 20;
    Material sheet = test::plain(Color(0.0), Color(0.0));
    sheet.transparency = Transparency::Mask;
    sheet.kt = 0.5;
    s.materials = {test::plain(Color(0.0), Color(1.0)), sheet};
    s.planes = {test::plane({0, 0, 0}, {0, 1, 0}, 0)};
    Mesh m;
    m.material = 1;
    test::add_quad(m, {-9, 1, -9}, {-9, 1, 9}, {9, 1, 9}, {9, 1, -9});
    s.meshes = {m};
    s.lights = {test::point_light({0.3, 0.5, 0.2}, Color(1.0))};   // under the sheet: lights the floor
    s.lights.push_back(test::point_light({0, 3, 0}, Color(1.0)));  // above it: through the mask only
    // Seen from above, every pixel's eye ray meets the sheet first; where it is dropped, the floor.
    ref::Renderer<double> r(s);
    s.lights.pop_back();
    ref::Renderer<double> under_only(s);
    const Image img = r.render(nullptr, 1);
    const Image base = under_only.render(nullptr, 1);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            if (dropped(x, y, 0.5)) {
                EXPECT_GT(img.pixel(x, y)[0], base.pixel(x, y)[0]) << x << "," << y;  // the upper light too
            } else {
                EXPECT_EQ(img.pixel(x, y)[0], 0.0f) << x << "," << y;  // the black sheet itself
            }
        }
}

}  // namespace
}  // namespace luz
