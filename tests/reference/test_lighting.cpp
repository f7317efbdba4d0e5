// The local illumination model on a lit plane, whose answer is known in closed form:
// ambient + Lambert, the Phong lobe about the mirror direction, Blinn's halfway vector, f(d).
#include "builders.h"

#include "lighting.h"

#include <cmath>

namespace luz {
namespace {

using test::radians;

// A horizontal plane y = 0 (normal +y) with one material and one light; the shading point is
// the origin, seen along `view` (unit, from the point towards the viewer).
struct LitPlane {
    Scene scene;
    glm::dvec3 view{0, 1, 0};

    Color shade() const {
        ref::Renderer<double> r(scene);
        const ref::Ray<double> ray = test::ray_towards(glm::dvec3(0.0), 4.0 * view);
        const auto hit = r.intersect(ray, 0, 0);
        EXPECT_TRUE(hit.has_value());
        if (!hit) return Color(-1.0);
        return r.shade_local(ray, *hit, 0, 0, nullptr);
    }
};

LitPlane lit_plane(const Material& m, const Light& light, Color ambient) {
    LitPlane p;
    p.scene.materials = {m};
    p.scene.planes = {test::plane({0, 0, 0}, {0, 1, 0}, 0)};
    p.scene.lights = {light};
    p.scene.ambient = ambient;
    return p;
}

// The direction at `theta` from the normal +y, tilted towards +x (or towards -x for negative θ).
glm::dvec3 at_angle(double theta_rad) { return {std::sin(theta_rad), std::cos(theta_rad), 0.0}; }

// Relative agreement to a few roundings of double: "exactly" up to arithmetic.
void expect_colour(const Color& got, const Color& want, double rel = 1e-14) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], rel * std::max(1.0, std::abs(want[c]))) << "channel " << c;
}

// ---- Ka·Ia + Kd·Il·cos θ -------------------------------------------------------------------
struct LambertCase {
    double theta_deg;
    bool directional;
    Color ka, kd, ia, il;
};

class Lambert : public testing::TestWithParam<LambertCase> {};

TEST_P(Lambert, PlaneGivesAmbientPlusCosineLaw) {
    const LambertCase& c = GetParam();
    const glm::dvec3 towards_light = at_angle(radians(c.theta_deg));
    const Light light =
        c.directional ? test::directional_light(-towards_light, c.il) : test::point_light(3.0 * towards_light, c.il);
    LitPlane p = lit_plane(test::plain(c.ka, c.kd), light, c.ia);
    const Color want = c.ka * c.ia + c.kd * c.il * std::cos(radians(c.theta_deg));
    expect_colour(p.shade(), want);

    // The same through the whole pipeline: a one-pixel camera whose centre ray hits the origin.
    p.scene.camera.eye = {0, 4, 0};
    p.scene.camera.look_at = {0, 0, 0};
    p.scene.camera.up = {0, 0, -1};
    p.scene.camera.width = p.scene.camera.height = 1;
    ref::Renderer<double> r(p.scene);
    ref::RayCounts counts;
    expect_colour(r.render_pixel(0, 0, &counts), want);
    EXPECT_EQ(counts.eye, 1u);
    EXPECT_EQ(counts.eye_hit, 1u);
    EXPECT_EQ(counts.shadow, 1u);
}

INSTANTIATE_TEST_SUITE_P(HeadOnAnd60, Lambert,
                         testing::Values(LambertCase{0, false, Color(0.1), Color(0.7), Color(0.2), Color(1.0)},
                                         LambertCase{60, false, Color(0.1), Color(0.7), Color(0.2), Color(1.0)},
                                         LambertCase{0, true, Color(0.1), Color(0.7), Color(0.2), Color(1.0)},
                                         LambertCase{60, true, Color(0.1), Color(0.7), Color(0.2), Color(1.0)},
                                         LambertCase{-60, false, Color(0.3, 0.2, 0.1), Color(0.2, 0.5, 0.9),
                                                     Color(0.5, 1.0, 0.25), Color(2.0, 0.5, 1.0)},
                                         LambertCase{60, true, Color(0.0), Color(1.0, 0.0, 0.5), Color(0.0),
                                                     Color(0.3, 0.6, 0.9)},
                                         LambertCase{89, false, Color(0.1), Color(0.7), Color(0.2), Color(1.0)}));

TEST(Lambert, LightBehindThePlaneCastsNoShadowRay) {
    LitPlane p = lit_plane(test::plain(Color(0.1), Color(0.7)), test::point_light({0, -3, 0}, Color(1.0)), Color(0.5));
    ref::Renderer<double> r(p.scene);
    const ref::Ray<double> ray = test::ray_towards(glm::dvec3(0.0), {0, 4, 0});
    const auto hit = r.intersect(ray, 0, 0);
    ASSERT_TRUE(hit);
    ref::RayCounts counts;
    expect_colour(r.shade_local(ray, *hit, 0, 0, &counts), Color(0.05));
    EXPECT_EQ(counts.shadow, 0u);
}

// ---- the Phong lobe ------------------------------------------------------------------------
struct LobeCase {
    double ns;
    double light_deg;  // angle of L from N
};

class PhongLobe : public testing::TestWithParam<LobeCase> {};

// Kd = Ka = 0, Ks = 1, Il = 1, a directional light at `light_deg`: the value is <R,V>^ns.
LitPlane specular_plane(const LobeCase& c, SpecularModel model) {
    Material m = test::plain(Color(0.0), Color(0.0), Color(1.0), c.ns);
    m.specular = model;
    return lit_plane(m, test::directional_light(-at_angle(radians(c.light_deg)), Color(1.0)), Color(0.0));
}

TEST_P(PhongLobe, PeaksAtTheMirrorDirectionAndHalvesWhereCosNsSays) {
    const LobeCase& c = GetParam();
    LitPlane p = specular_plane(c, SpecularModel::Phong);
    const double mirror = -c.light_deg;  // R is L mirrored about N: the other side of the normal
    p.view = at_angle(radians(mirror));
    expect_colour(p.shade(), Color(1.0));

    // Off the mirror direction in the plane of incidence the value falls as cos^ns of the angle,
    // and is below the peak everywhere else.
    const double half = std::acos(std::pow(0.5, 1.0 / c.ns));  // where cos^ns = 1/2
    for (double sign : {-1.0, 1.0}) {
        const double view_deg = mirror + sign * half * 180.0 / test::pi;
        if (std::abs(view_deg) >= 89.0) continue;  // the viewer would be below the surface
        p.view = at_angle(radians(view_deg));
        expect_colour(p.shade(), Color(0.5), 1e-12);
    }
    for (double off = -80; off <= 80; off += 2.5) {
        const double view_deg = mirror + off;
        if (off == 0 || std::abs(view_deg) >= 89.0) continue;
        p.view = at_angle(radians(view_deg));
        EXPECT_LT(p.shade().r, 1.0) << "view at " << view_deg;
        expect_colour(p.shade(), Color(std::pow(std::cos(radians(off)), c.ns)), 1e-12);
    }
    // The lobe is round about R: a view turned out of the plane of incidence by the half angle
    // gives half too.
    const glm::dvec3 r = at_angle(radians(mirror));
    const glm::dvec3 side(0, 0, 1);  // perpendicular to R and in no particular relation to N
    p.view = std::cos(half) * r + std::sin(half) * side;
    if (p.view.y > 0.02) expect_colour(p.shade(), Color(0.5), 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Exponents, PhongLobe,
                         testing::Values(LobeCase{1, 0}, LobeCase{3.0827, 30}, LobeCase{10, 0}, LobeCase{10, 45},
                                         LobeCase{100, 60}, LobeCase{1000, 20}));

// ---- Blinn against Phong -------------------------------------------------------------------
class BlinnPhong : public testing::TestWithParam<LobeCase> {};

TEST_P(BlinnPhong, AgreeWhereHIsNAndRIsV) {
    const LobeCase& c = GetParam();
    LitPlane phong = specular_plane(c, SpecularModel::Phong);
    LitPlane blinn = specular_plane(c, SpecularModel::Blinn);
    phong.view = blinn.view = at_angle(radians(-c.light_deg));  // V = R, so H = N
    expect_colour(blinn.shade(), phong.shade());
    expect_colour(blinn.shade(), Color(1.0));
}

TEST_P(BlinnPhong, InThePlaneOfIncidenceBlinnSeesHalfTheAngle) {
    // With V at β from R in the plane of incidence, the angle between N and H is β/2:
    // Phong gives cos^ns(β), Blinn cos^ns(β/2) — the two models differ away from the mirror.
    const LobeCase& c = GetParam();
    LitPlane phong = specular_plane(c, SpecularModel::Phong);
    LitPlane blinn = specular_plane(c, SpecularModel::Blinn);
    for (double beta : {5.0, 15.0, 25.0}) {
        const double view_deg = -c.light_deg - beta;
        if (std::abs(view_deg) >= 89.0) continue;
        phong.view = blinn.view = at_angle(radians(view_deg));
        expect_colour(phong.shade(), Color(std::pow(std::cos(radians(beta)), c.ns)), 1e-12);
        expect_colour(blinn.shade(), Color(std::pow(std::cos(radians(beta / 2)), c.ns)), 1e-12);
    }
}

INSTANTIATE_TEST_SUITE_P(Exponents, BlinnPhong,
                         testing::Values(LobeCase{1, 0}, LobeCase{3.0827, 30}, LobeCase{10, 45}, LobeCase{100, 60}));

// ---- attenuation ---------------------------------------------------------------------------
struct AttenuationCase {
    Attenuation a;
    double d;
    double f;  // the expected min(1, 1/(a0 + a1·d + a2·d²)), written out by hand
};

class AttenuationAt : public testing::TestWithParam<AttenuationCase> {};

TEST_P(AttenuationAt, ScalesTheLightByF) {
    const AttenuationCase& c = GetParam();
    Light light = test::point_light({0, c.d, 0}, Color(1.0, 0.5, 2.0));
    light.attenuation = c.a;
    LitPlane p = lit_plane(test::plain(Color(0.0), Color(0.5)), light, Color(0.0));
    expect_colour(p.shade(), c.f * Color(0.5, 0.25, 1.0));
}

INSTANTIATE_TEST_SUITE_P(Distances, AttenuationAt,
                         testing::Values(AttenuationCase{{1, 0, 0}, 7.0, 1.0},   // none
                                         AttenuationCase{{0, 0, 1}, 2.0, 0.25},  // inverse square
                                         AttenuationCase{{0, 0, 1}, 0.5, 1.0},   // clamped at 1 near the light
                                         AttenuationCase{{0, 1, 0}, 10.0, 0.1},  // a0 = 0, linear
                                         AttenuationCase{{0.5, 0.25, 0.125}, 2.0, 1.0 / 1.5},
                                         AttenuationCase{{1, 0.5, 0.25}, 4.0, 1.0 / 7.0},
                                         AttenuationCase{{0, 0, 0}, 3.0, 1.0}));  // 1/0: f = 1

TEST(Attenuation, DirectionalLightsAreNotAttenuated) {
    Light light = test::directional_light({0, -1, 0}, Color(1.0));
    light.attenuation = {0, 0, 1};  // ignored for directional lights (scene.h)
    LitPlane p = lit_plane(test::plain(Color(0.0), Color(0.5)), light, Color(0.0));
    expect_colour(p.shade(), Color(0.5));
}

// ---- degenerate cases: finite values -------------------------------------------------------
TEST(Degenerate, ZeroExponentGivesAConstantHighlight) {
    // pow(0, 0) = 1: with ns = 0 the highlight is Ks·Il wherever the light is in front.
    for (SpecularModel model : {SpecularModel::Phong, SpecularModel::Blinn}) {
        Material m = test::plain(Color(0.0), Color(0.5), Color(0.25), 0.0);
        m.specular = model;
        LitPlane p = lit_plane(m, test::directional_light(-at_angle(radians(60)), Color(1.0)), Color(0.0));
        p.view = at_angle(radians(10));  // far from the mirror direction (-60°)
        expect_colour(p.shade(), Color(0.5 * 0.5 + 0.25));
    }
}

TEST(Degenerate, HalfwayVectorOfOppositeDirectionsIsNoHighlight) {
    using V = ref::Vec3<double>;
    const V n(0, 1, 0), l = glm::normalize(V(1, 1, 0));
    EXPECT_EQ(ref::specular(SpecularModel::Blinn, n, l, -l, 0.0), 0.0);
    EXPECT_EQ(ref::specular(SpecularModel::Blinn, n, l, -l, 10.0), 0.0);
    EXPECT_TRUE(std::isfinite(ref::specular(SpecularModel::Phong, n, l, -l, 0.0)));

    // End to end: a Gouraud vertex whose normal faces a light placed exactly opposite its viewer
    // (L = −V at that vertex). The front of the face is seen, so the normal is not turned: the
    // light is in front of it (<N,L> > 0), a shadow ray is cast, and Blinn's halfway vector
    // L + V = 0 must give no highlight rather than NaN.
    Scene s;
    Material m = test::plain(Color(0.1), Color(0.5), Color(1.0), 0.0);
    m.specular = SpecularModel::Blinn;
    m.shading = MeshShading::Gouraud;
    s.materials = {m};
    Mesh tri = test::triangle_mesh({-10, 0, 0}, {5, 0, -5}, {5, 0, 5}, 0);
    const glm::dvec3 n0 = glm::normalize(glm::dvec3(-1, 0.05, 0));
    test::add_vertex_normals(tri, n0, {0, 1, 0}, {0, 1, 0});
    s.meshes = {tri};
    const glm::dvec3 eye(0, 0.1, 0), target(0, 0, 0);
    const glm::dvec3 v0 = glm::normalize(eye - tri.positions[0]);
    ASSERT_GT(glm::dot(n0, -v0), 0.0);  // n0 faces the light at −V
    s.lights = {test::point_light(tri.positions[0] - 5.0 * v0, Color(1.0))};
    s.ambient = Color(1.0);
    ref::Renderer<double> r(s);
    const ref::Ray<double> ray = test::ray_towards(target, eye);
    const auto hit = r.intersect(ray, 0, 0);
    ASSERT_TRUE(hit);
    ref::RayCounts counts;
    const Color c = r.shade_local(ray, *hit, 0, 0, &counts);
    EXPECT_GE(counts.shadow, 1u);
    EXPECT_TRUE(std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b));
    EXPECT_GE(c.r, 0.1);
}

TEST(Degenerate, LightOnTheSurfaceIsSkipped) {
    LitPlane p = lit_plane(test::plain(Color(0.2), Color(0.7)), test::point_light({0, 0, 0}, Color(1.0)), Color(1.0));
    ref::Renderer<double> r(p.scene);
    const ref::Ray<double> ray = test::ray_towards(glm::dvec3(0.0), {0, 4, 0});
    const auto hit = r.intersect(ray, 0, 0);
    ASSERT_TRUE(hit);
    ref::RayCounts counts;
    const Color c = r.shade_local(ray, *hit, 0, 0, &counts);
    expect_colour(c, Color(0.2));
    EXPECT_EQ(counts.shadow, 0u);  // d = 0: no shadow ray (scene.h)
}

TEST(Degenerate, ZeroConstantAttenuationNearTheLightIsFinite) {
    Light light = test::point_light({0, 1e-300, 0}, Color(1.0));
    light.attenuation = {0, 0, 1};
    LitPlane p = lit_plane(test::plain(Color(0.0), Color(0.5)), light, Color(0.0));
    const Color c = p.shade();
    EXPECT_TRUE(std::isfinite(c.r));
    EXPECT_LE(c.r, 0.5);
}

}  // namespace
}  // namespace luz
