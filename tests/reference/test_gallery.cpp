// Every example scene through the reference, and the gallery of docs/reference.md: flat /
// Gouraud / Phong, the transparency modes, hard and soft shadows side by side. The images go to
// LUZ_TEST_OUTPUT_DIR/reference/ for a person to look at; the assertions check what each
// picture is meant to show.
#include "builders.h"

#include "scene/load.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace luz {
namespace {

// Images of equal height, left to right.
Image side_by_side(const std::vector<Image>& images) {
    int width = 0;
    for (const Image& i : images) width += i.width;
    Image out(width, images.front().height);
    int x0 = 0;
    for (const Image& i : images) {
        for (int y = 0; y < i.height; ++y)
            for (int x = 0; x < i.width; ++x)
                for (int k = 0; k < 3; ++k) out.pixel(x0 + x, y)[k] = i.pixel(x, y)[k];
        x0 += i.width;
    }
    return out;
}

Image render_checked(const Scene& s, ref::RayCounts* counts = nullptr) {
    ref::RayCounts c;
    const Image img = ref::Renderer<double>(s).render(&c);
    EXPECT_EQ(c.invalid, 0u) << s.source;
    EXPECT_TRUE(test::all_finite(img)) << s.source;
    if (counts) *counts = c;
    return img;
}

// ---- the example scenes -------------------------------------------------------------------
std::vector<std::string> example_scenes() {
    std::vector<std::string> out;
    for (const auto& e : std::filesystem::directory_iterator(std::string(LUZ_SOURCE_DIR) + "/scenes/seed"))
        if (e.path().extension() == ".json") out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
}

class ExampleScene : public testing::TestWithParam<std::string> {};

TEST_P(ExampleScene, RendersWithoutInvalidSamples) {
    const Scene s = load_scene(std::string(LUZ_SOURCE_DIR) + "/scenes/seed/" + GetParam());
    ref::RayCounts c;
    const Image img = render_checked(s, &c);
    write_image(test::output_path("example-" + GetParam() + ".png"), img);
    EXPECT_GT(c.eye_hit, 0u);
    const std::uint64_t per_pixel = s.camera.sampling == PixelSampling::Stratified
                                        ? std::uint64_t(s.camera.samples_per_axis) * s.camera.samples_per_axis
                                        : 1;
    if (s.camera.sampling != PixelSampling::SpdCorners) {
        EXPECT_EQ(c.eye, std::uint64_t(s.camera.width) * s.camera.height * per_pixel);
    }
}

INSTANTIATE_TEST_SUITE_P(Seed, ExampleScene, testing::ValuesIn(example_scenes()),
                         [](const testing::TestParamInfo<std::string>& i) {
                             std::string n = i.param.substr(0, i.param.find('.'));
                             for (char& ch : n)
                                 if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                             return n;
                         });

// What the default scene's comment (scenes/default.json) promises to show, pixel by pixel
// through the reference's own eye-ray hits: the sky, the checkered floor in both colours, a red
// plastic and a gold sphere, a mirror and a glass ball that show the world around them, two
// lights.
TEST(ExampleScene, TheDefaultScene) {
    Scene s = default_scene();
    s.camera.width = 320;  // half size: the same picture, a quarter of the rays
    s.camera.height = 240;
    const ref::Renderer<double> r(s);
    ref::RayCounts counts;
    const Image img = render_checked(s, &counts);
    write_image(test::output_path("example-default.png"), img);
    EXPECT_GT(counts.reflected, 0u);
    EXPECT_GT(counts.refracted, 0u);
    EXPECT_GT(counts.shadow, counts.eye_hit) << "two lights: more than one shadow ray per eye hit";
    // Per object, the mean colour of the pixels whose centre ray hits it.
    std::vector<Color> sum(s.spheres.size() + 1, Color(0.0));
    std::vector<int> n(s.spheres.size() + 1, 0);
    int floor_light = 0, floor_dark = 0, sky = 0, sky_exact = 0;
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const Color c(img.pixel(x, y)[0], img.pixel(x, y)[1], img.pixel(x, y)[2]);
            const auto h = r.intersect(r.camera_ray(x + 0.5, y + 0.5), x, y);
            if (!h) {
                ++sky;
                sky_exact += glm::length(glm::dvec3(c.r, c.g, c.b) - glm::dvec3(0.55, 0.7, 0.9)) < 1e-6;
                continue;
            }
            const std::size_t k = h->kind == ref::Kind::Plane ? s.spheres.size() : std::size_t(h->index);
            sum[k] += c;
            ++n[k];
            if (k == s.spheres.size()) (c.g > 0.5 ? floor_light : floor_dark) += 1;
        }
    auto mean = [&](std::size_t k) { return sum[k] / double(std::max(1, n[k])); };
    EXPECT_GT(sky, img.width * img.height / 5) << "the upper part of the frame is sky";
    EXPECT_GT(sky_exact, sky * 9 / 10) << "sky pixels are the background colour (stratified edge pixels aside)";
    EXPECT_GT(floor_light, n[s.spheres.size()] / 5) << "light checker squares";
    EXPECT_GT(floor_dark, n[s.spheres.size()] / 5) << "dark checker squares (and shadows)";
    for (std::size_t k = 0; k < s.spheres.size(); ++k) EXPECT_GT(n[k], 500) << "sphere " << k << " is in view";
    const Color red = mean(0), mirror = mean(1), glass = mean(2), gold = mean(3);
    EXPECT_GT(red.r, 3 * red.g) << "red plastic";
    EXPECT_GT(red.r, 3 * red.b);
    EXPECT_GT(gold.r, 1.5 * gold.b) << "gold";
    EXPECT_GT(gold.g, 1.3 * gold.b);
    // Their own local colour is dark (mirror: Ka 0.02, Kd 0.05; glass: none): what they show is
    // the world, reflected and refracted.
    EXPECT_GT(mirror.g, 0.25) << "the mirror reflects the sky and the floor";
    EXPECT_GT(glass.g, 0.25) << "the glass ball shows what lies behind it";
}

// ---- gallery: transparency modes ----------------------------------------------------------
// A lit red ball behind a pale blue layer, for each mode at kt = 0.5.
Scene layer_over_ball(Transparency mode) {
    Scene s;
    s.camera.eye = {0, 0.5, 5};
    s.camera.look_at = {0, 0.3, 0};
    s.camera.width = 160;
    s.camera.height = 160;
    s.camera.fov_y_deg = 40;
    s.ambient = Color(0.25);
    s.background = Color(0.15, 0.15, 0.2);
    Material layer = test::plain(Color(0.3, 0.4, 0.8), Color(0.4, 0.5, 0.9));
    layer.transparency = mode;
    layer.kt = mode == Transparency::None ? 0.0 : 0.5;
    layer.ot = Color(1.0, 0.55, 0.55);  // a pink filter: it passes the red ball, tinted
    layer.ior = 1.5;
    Texture checker;
    checker.kind = TextureKind::Checker;
    checker.colour_a = Color(0.9);
    checker.colour_b = Color(0.4);
    checker.scale = 2;
    s.textures = {checker};
    Material floor = test::plain(Color(0.6), Color(0.7));
    floor.texture = 0;
    s.materials = {floor, test::plain(Color(0.6, 0.1, 0.1), Color(0.8, 0.1, 0.1), Color(0.5), 40), layer};
    s.planes = {test::plane({0, -0.6, 0}, {0, 1, 0}, 0)};
    s.spheres = {Sphere{{0, 0, -0.5}, 0.6, 1}};
    Mesh slab;  // a thick slab, so refraction shows: front face, back face
    slab.material = 2;
    test::add_quad(slab, {-0.9, -0.6, 1.0}, {0.9, -0.6, 1.0}, {0.9, 1.2, 1.0}, {-0.9, 1.2, 1.0});
    test::add_quad(slab, {-0.9, -0.6, 0.6}, {-0.9, 1.2, 0.6}, {0.9, 1.2, 0.6}, {0.9, -0.6, 0.6});
    s.meshes = {slab};
    s.lights = {test::point_light({2, 3, 3}, Color(0.9))};
    return s;
}

TEST(Gallery, TransparencyModesSideBySide) {
    std::vector<Image> panels;
    for (Transparency t : {Transparency::None, Transparency::Interpolated, Transparency::Filtered,
                           Transparency::Refractive, Transparency::Mask})
        panels.push_back(render_checked(layer_over_ball(t)));
    write_image(test::output_path("gallery-transparency.png"), side_by_side(panels));
    // Through the layer's centre: opaque shows no red ball; every other mode lets it through
    // (the mask in some pixels of any 4×4 block).
    auto red_excess = [](const Image& i, int x, int y) { return i.pixel(x, y)[0] - i.pixel(x, y)[2]; };
    EXPECT_LT(red_excess(panels[0], 80, 80), 0.0f);
    EXPECT_GT(red_excess(panels[1], 80, 80), red_excess(panels[0], 80, 80) + 0.1f);
    float best_mask = -1;
    for (int y = 78; y < 82; ++y)
        for (int x = 78; x < 82; ++x) best_mask = std::max(best_mask, red_excess(panels[4], x, y));
    EXPECT_GT(best_mask, 0.1f);
    // Each mode gives its own picture.
    for (std::size_t a = 0; a < panels.size(); ++a)
        for (std::size_t b = a + 1; b < panels.size(); ++b) EXPECT_NE(panels[a].rgb, panels[b].rgb) << a << " " << b;
}

// ---- gallery: hard and soft shadows -------------------------------------------------------
// A ball over a floor, lit by a point light or a square light of the same centre and power.
Scene ball_shadow(int samples) {
    Scene s;
    s.camera.eye = {0, 4, 4};
    s.camera.look_at = {0, 0, 0};
    s.camera.width = 160;
    s.camera.height = 160;
    s.camera.fov_y_deg = 40;
    s.ambient = Color(0.1);
    s.materials = {test::plain(Color(0.8), Color(0.8)), test::plain(Color(0.2, 0.6, 0.3), Color(0.2, 0.6, 0.3))};
    s.planes = {test::plane({0, 0, 0}, {0, 1, 0}, 0)};
    s.spheres = {Sphere{{0, 0.8, 0}, 0.5, 1}};
    if (samples == 0) {
        s.lights = {test::point_light({0, 3, 0}, Color(1.0))};
    } else {
        Light l;
        l.kind = LightKind::Rectangle;
        l.position = {-0.75, 3, -0.75};
        l.edge_u = {1.5, 0, 0};
        l.edge_v = {0, 0, 1.5};
        l.samples = samples;
        l.intensity = Color(1.0);
        s.lights = {l};
    }
    return s;
}

// Pixels along the image's middle row that are neither in the umbra nor fully lit: the width of
// the shadow's edge, in pixels.
int penumbra_pixels(const Scene& s) {
    const Image img = render_checked(s);
    Scene open = s;
    open.spheres.clear();
    const Image lit = render_checked(open);
    const int y = img.height / 2;
    int n = 0;
    for (int x = 0; x < img.width; ++x) {
        const float v = img.pixel(x, y)[0], full = lit.pixel(x, y)[0];
        const float umbra = 0.1f * 0.8f;  // ambient only: Ka·Ia, sRGB aside (the film is linear)
        if (v > umbra + 1e-4f && v < full - 1e-4f) ++n;
    }
    return n;
}

TEST(Gallery, HardAndSoftShadowsSideBySide) {
    std::vector<Image> panels;
    for (int n : {0, 4, 16, 64}) panels.push_back(render_checked(ball_shadow(n)));
    write_image(test::output_path("gallery-shadows.png"), side_by_side(panels));
    // A point light's shadow edge is at most a pixel wide on each side; the square light's
    // penumbra spans many pixels.
    EXPECT_LE(penumbra_pixels(ball_shadow(0)), 2);
    EXPECT_GE(penumbra_pixels(ball_shadow(64)), 10);
}

// ---- gallery: flat, Gouraud, Phong ---------------------------------------------------------
// A coarse sphere (an octahedron subdivided twice, normals at the vertices).
Mesh coarse_sphere(glm::dvec3 c, double r, int material) {
    std::vector<glm::dvec3> v = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    std::vector<glm::ivec3> f = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                 {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    for (int level = 0; level < 2; ++level) {
        std::vector<glm::ivec3> next;
        for (const auto& t : f) {
            int m[3];
            for (int k = 0; k < 3; ++k) {
                v.push_back(
                    glm::normalize(v[static_cast<std::size_t>(t[k])] + v[static_cast<std::size_t>(t[(k + 1) % 3])]));
                m[k] = static_cast<int>(v.size()) - 1;
            }
            next.push_back({t[0], m[0], m[2]});
            next.push_back({m[0], t[1], m[1]});
            next.push_back({m[2], m[1], t[2]});
            next.push_back({m[0], m[1], m[2]});
        }
        f = next;
    }
    Mesh mesh;
    mesh.material = material;
    for (const auto& p : v) {
        mesh.positions.push_back(c + r * p);
        mesh.normals.push_back(p);
    }
    mesh.triangles = f;
    mesh.triangle_normals = f;
    return mesh;
}

TEST(Gallery, FlatGouraudPhongSideBySide) {
    std::vector<Image> panels;
    for (MeshShading shading : {MeshShading::Flat, MeshShading::Gouraud, MeshShading::Phong}) {
        Scene s;
        s.camera.eye = {0, 0.5, 3.5};
        s.camera.look_at = {0, 0, 0};
        s.camera.width = s.camera.height = 160;
        s.camera.fov_y_deg = 35;
        s.ambient = Color(0.15);
        Material m = test::plain(Color(0.2, 0.3, 0.6), Color(0.3, 0.45, 0.85), Color(0.7), 60);
        m.shading = shading;
        s.materials = {m};
        s.meshes = {coarse_sphere({0, 0, 0}, 1.0, 0)};
        s.lights = {test::point_light({-2, 3, 4}, Color(1.0))};
        panels.push_back(render_checked(s));
    }
    write_image(test::output_path("gallery-mesh-shading.png"), side_by_side(panels));
    // Flat faces are uniform up to the highlight's and the light's variation across them; smooth
    // shading has no steps between faces: compare the largest jump between neighbouring pixels
    // inside the sphere's disc.
    auto largest_step = [](const Image& i) {
        float worst = 0;
        for (int y = 60; y < 100; ++y)
            for (int x = 60; x < 100; ++x) worst = std::max(worst, std::abs(i.pixel(x + 1, y)[2] - i.pixel(x, y)[2]));
        return worst;
    };
    EXPECT_GT(largest_step(panels[0]), 2 * largest_step(panels[2]));
    EXPECT_GT(largest_step(panels[0]), 2 * largest_step(panels[1]));
    // Phong keeps the highlight that Gouraud, sampling it at the vertices only, loses. The true
    // sphere's brightest pixel is the highlight's peak, Ka·Ia + Il·(Kd·<N,L> + Ks) at the mirror
    // point: interpolated normals come within a pixel's change of normal of it (ns 60: a few %);
    // the vertices nearest the mirror point are ~10° from it, where <R,V>^60 is below 0.1, so
    // Gouraud's peak lacks most of Ks·Il = 0.7.
    Scene truth;
    truth.camera.eye = {0, 0.5, 3.5};
    truth.camera.look_at = {0, 0, 0};
    truth.camera.width = truth.camera.height = 160;
    truth.camera.fov_y_deg = 35;
    truth.ambient = Color(0.15);
    truth.materials = {test::plain(Color(0.2, 0.3, 0.6), Color(0.3, 0.45, 0.85), Color(0.7), 60)};
    truth.spheres = {Sphere{{0, 0, 0}, 1.0, 0}};
    truth.lights = {test::point_light({-2, 3, 4}, Color(1.0))};
    auto brightest = [](const Image& i) { return *std::max_element(i.rgb.begin(), i.rgb.end()); };
    const float peak = brightest(render_checked(truth));
    EXPECT_NEAR(brightest(panels[2]), peak, 0.05f * peak) << "Phong shading keeps the highlight";
    EXPECT_LT(brightest(panels[1]), peak - 0.5f * 0.7f) << "Gouraud shading loses it";
}

}  // namespace
}  // namespace luz
