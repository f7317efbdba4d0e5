// Textures (scene.h): Ka and Kd multiplied by the texel colour at the hit's uv; image textures
// filtered bilinearly between texel centres with repeat wrapping; the checkerboard; the uv of
// each shape.
#include "builders.h"

#include <cmath>

namespace luz {
namespace {

// Four distinct texels of a 2×2 image, row 0 at the top (v = 1).
const Color top_left(1, 0, 0), top_right(0, 1, 0), bottom_left(0, 0, 1), bottom_right(1, 1, 1);

Texture two_by_two() {
    Texture t;
    t.kind = TextureKind::Image;
    t.width = t.height = 2;
    for (const Color& c : {top_left, top_right, bottom_left, bottom_right})
        for (int k = 0; k < 3; ++k) t.texels.push_back(float(c[k]));
    return t;
}

// A plane y = 0 with u along +x and v along −z (v_axis = normal × u_axis), Ka = 1 under Ia = 1
// and no lights, so the colour is the texture.
Scene textured_plane(const Texture& t) {
    Scene s;
    Material m = test::plain(Color(1.0), Color(0.0));
    m.texture = 0;
    s.materials = {m};
    s.textures = {t};
    Plane p;
    p.point = {0, 0, 0};
    p.normal = {0, 1, 0};
    p.u_axis = {1, 0, 0};
    p.v_axis = {0, 0, -1};
    s.planes = {p};
    s.ambient = Color(1.0);
    return s;
}

Color colour_at_uv(const Scene& s, double u, double v) {
    ref::Renderer<double> r(s);
    const glm::dvec3 target(u, 0, -v);
    const auto ray = test::ray_towards(target, target + glm::dvec3(0.1, 1, 0.2));
    const auto hit = r.intersect(ray, 0, 0);
    EXPECT_TRUE(hit);
    if (!hit) return Color(-1);
    EXPECT_NEAR(hit->uv.x, u, 1e-12);
    EXPECT_NEAR(hit->uv.y, v, 1e-12);
    return r.shade_local(ray, *hit, 0, 0, nullptr);
}

struct TexelCase {
    double u, v;
    Color want;
};

class Bilinear : public testing::TestWithParam<TexelCase> {};

TEST_P(Bilinear, FiltersBetweenTexelCentresAndWraps) {
    const TexelCase& c = GetParam();
    const Color got = colour_at_uv(textured_plane(two_by_two()), c.u, c.v);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], c.want[k], 1e-12) << "channel " << k;
}

INSTANTIATE_TEST_SUITE_P(
    Points, Bilinear,
    testing::Values(TexelCase{0.25, 0.75, top_left},  // texel centres are exact
                    TexelCase{0.75, 0.75, top_right}, TexelCase{0.25, 0.25, bottom_left},
                    TexelCase{0.75, 0.25, bottom_right},
                    TexelCase{0.5, 0.75, 0.5 * (top_left + top_right)},  // between two centres
                    TexelCase{0.5, 0.5, 0.25 * (top_left + top_right + bottom_left + bottom_right)},
                    TexelCase{0.0, 0.75, 0.5 * (top_left + top_right)},          // the left edge wraps
                    TexelCase{0.25, 1.0, 0.5 * (top_left + bottom_left)},        // the top edge wraps
                    TexelCase{0.375, 0.75, 0.75 * top_left + 0.25 * top_right},  // a quarter of the way
                    TexelCase{3.25, -1.25, top_left},                            // repeat: whole periods
                    TexelCase{-0.75, 0.75, top_left}));

TEST(Checker, EvenSquaresGetColourA) {
    Texture t;
    t.kind = TextureKind::Checker;
    t.colour_a = Color(0.9, 0.8, 0.7);
    t.colour_b = Color(0.1, 0.2, 0.3);
    t.scale = 2.0;  // squares of side 1/2
    const Scene s = textured_plane(t);
    struct Point {
        double u, v;
        bool a;
    };
    for (const Point p :
         {Point{0.1, 0.1, true}, Point{0.6, 0.1, false}, Point{0.6, 0.6, true}, Point{-0.1, 0.1, false},
          Point{-0.1, -0.1, true}, Point{2.3, -0.7, true} /* 4 + (−2) */, Point{2.3, -0.3, false} /* 4 + (−1) */}) {
        const Color got = colour_at_uv(s, p.u, p.v);
        const Color want = p.a ? t.colour_a : t.colour_b;
        for (int k = 0; k < 3; ++k) EXPECT_EQ(got[k], want[k]) << p.u << "," << p.v;
    }
}

TEST(Textures, MultiplyAmbientAndDiffuseButNotSpecular) {
    Texture t;
    t.kind = TextureKind::Checker;
    t.colour_a = Color(0.5, 0.25, 1.0);
    t.colour_b = t.colour_a;
    Scene s = textured_plane(t);
    s.materials[0] = test::plain(Color(0.2), Color(0.6), Color(0.3), 1.0);
    s.materials[0].texture = 0;
    s.lights = {test::directional_light({0, -1, 0}, Color(1.0))};
    // Seen and lit head-on: ambient 0.2·tex + diffuse 0.6·tex + specular 0.3 (R = V).
    ref::Renderer<double> r(s);
    const auto ray = test::ray_towards({0, 0, 0}, {0, 2, 0});
    const auto hit = r.intersect(ray, 0, 0);
    ASSERT_TRUE(hit);
    const Color got = r.shade_local(ray, *hit, 0, 0, nullptr);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], 0.8 * t.colour_a[k] + 0.3, 1e-14);
}

TEST(Textures, SphereUvFollowsSceneH) {
    Scene s;
    s.materials = {test::plain(Color(1.0), Color(0.0))};
    s.spheres = {Sphere{{1, 2, 3}, 2.0, 0}};
    ref::Renderer<double> r(s);
    struct Case {
        glm::dvec3 n;
        double u, v;
    };
    // u = 0.5 + atan2(n.x, n.z)/(2π), v = 0.5 + asin(n.y)/π
    for (const Case c : {Case{{0, 0, 1}, 0.5, 0.5}, Case{{1, 0, 0}, 0.75, 0.5}, Case{{-1, 0, 0}, 0.25, 0.5},
                         Case{{0, 1, 0}, 0.5, 1.0}, Case{glm::normalize(glm::dvec3(0, -1, 1)), 0.5, 0.25}}) {
        const glm::dvec3 on = glm::dvec3(1, 2, 3) + 2.0 * c.n;
        const auto hit = r.intersect(test::ray_towards(on, on + 3.0 * c.n), 0, 0);
        ASSERT_TRUE(hit);
        EXPECT_NEAR(hit->uv.x, c.u, 1e-12);
        EXPECT_NEAR(hit->uv.y, c.v, 1e-12);
    }
}

TEST(Textures, MeshUvInterpolatesOrFallsBackToBarycentrics) {
    // Two meshes, one triangle each: the first without uvs at z = 0, the second with uvs at z = −1.
    Scene s;
    s.materials = {test::plain(Color(1.0), Color(0.0))};
    Mesh plain_mesh = test::triangle_mesh({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0);
    Mesh uv_mesh = test::triangle_mesh({0, 0, -1}, {1, 0, -1}, {0, 1, -1}, 0);
    uv_mesh.uvs = {{0.2, 0.3}, {0.6, 0.3}, {0.2, 0.9}};
    uv_mesh.triangle_uvs = {{0, 1, 2}};
    s.meshes = {plain_mesh, uv_mesh};
    ref::Renderer<double> r(s);

    auto ray = test::ray_towards({0.25, 0.5, 0}, {0.25, 0.5, 2});
    auto hit = r.intersect(ray, 0, 0);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->index, 0);
    EXPECT_NEAR(hit->u, 0.25, 1e-15);  // barycentric of p1
    EXPECT_NEAR(hit->v, 0.5, 1e-15);   // of p2
    EXPECT_NEAR(hit->uv.x, 0.25, 1e-15);
    EXPECT_NEAR(hit->uv.y, 0.5, 1e-15);

    ray.origin.z = -0.5;  // past the first mesh: the second (index 1, meshes flattened in order)
    hit = r.intersect(ray, 0, 0);
    ASSERT_TRUE(hit);
    EXPECT_EQ(hit->index, 1);
    EXPECT_NEAR(hit->uv.x, 0.2 + 0.25 * 0.4, 1e-15);
    EXPECT_NEAR(hit->uv.y, 0.3 + 0.5 * 0.6, 1e-15);
}

TEST(Textures, ConeUvRunsFromBaseToApex) {
    Scene s;
    s.materials = {test::plain(Color(1.0), Color(0.0))};
    Cone c;
    c.base = {0, 0, 0};
    c.apex = {0, 4, 0};
    c.base_radius = 1;
    c.apex_radius = 0.5;
    s.cones = {c};
    ref::Renderer<double> r(s);
    const auto hit = r.intersect(test::ray_towards({0, 1, 0}, {5, 1, 0}), 0, 0);
    ASSERT_TRUE(hit);
    EXPECT_NEAR(hit->point.x, 0.875, 1e-15);  // r(s) = 1 − 0.5·s/4 at s = 1
    EXPECT_EQ(hit->uv.x, 0.0);
    EXPECT_NEAR(hit->uv.y, 0.25, 1e-15);
}

}  // namespace
}  // namespace luz
