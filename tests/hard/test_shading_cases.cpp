// Hard shading cases, each on the kernels and on the reference:
//   - grazing light: <N,L> -> 0 from both sides (the light 10^-k rad above and below the tangent
//     plane), and exactly in it; grazing view: <N,V> -> 0, from above and below the surface;
//   - refraction just below, at and above the critical angle asin(1/1.5) (± 1e-6 rad), a ray
//     along the normal, rays leaving the glass, and nested media (glass in water);
//   - degenerate input: zero-area triangles, collinear polygon vertices, zero normals in a `pp`
//     patch, ns = 0, 1, 1e4, 1e6, H = L + V with L = −V, a light on the surface (d = 0),
//     attenuation with a0 = 0.
// Every render asserts a finite film and no bad sample (hard_support.h).
#include "hard_support.h"

#include "lighting.h"        // reference/: specular()
#include "shade/lighting.h"  // kernels/: specular_term(), compiled as C++
#include "util/bounds.h"
#include "util/crosscheck.h"
#include "util/flip_floors.h"
#include "util/reference_samples.h"
#include "verify/fragility.h"

#include "scene/features.h"
#include "util/error.h"

#include <cmath>
#include <sstream>

namespace luz {
namespace {

using V3 = glm::dvec3;
constexpr double kU = 1.0 / 16777216.0;

// A 1×1 image whose one ray is the camera's forward direction, from eye towards look_at.
Camera one_ray(V3 eye, V3 look_at, V3 up = {0, 0, -1}) {
    Camera c;
    c.eye = eye;
    c.look_at = look_at;
    c.up = up;
    c.fov_y_deg = 10;
    c.width = 1;
    c.height = 1;
    return c;
}

struct OneSample {
    Color kernel, reference;
    test::SampleCounts k, r;
};

// The one work-item of the scene through both engines (colour and ray counts).
OneSample trace_one(const Scene& scene) {
    KernelRenderer kr(test::test_device(), scene, test::test_settings());
    const Image ki = test::checked_render(kr);
    const test::StageRunner st(kr);
    const test::SampleRegion reg = st.render_samples(0, 0, 1, 1);
    const ref::Renderer<double> rd(scene);
    const test::ReferenceSamples rs = test::render_reference_samples(rd, 1);
    OneSample s;
    s.kernel = Color(ki.rgb[0], ki.rgb[1], ki.rgb[2]);
    s.reference = Color(rs.image.rgb[0], rs.image.rgb[1], rs.image.rgb[2]);
    s.k = {reg.count(LUZ_COUNT_EYE, 0, 0),       reg.count(LUZ_COUNT_EYE_HIT, 0, 0),
           reg.count(LUZ_COUNT_SHADOW, 0, 0),    reg.count(LUZ_COUNT_REFLECTED, 0, 0),
           reg.count(LUZ_COUNT_REFRACTED, 0, 0), 0};
    s.r = rs.at(0, 0);
    s.r.invalid = 0;
    EXPECT_TRUE(std::isfinite(s.kernel.r) && std::isfinite(s.kernel.g) && std::isfinite(s.kernel.b));
    return s;
}

double max3(const Color& c) { return std::max({c.r, c.g, c.b}); }

// ---- grazing light ---------------------------------------------------------------------------

class GrazingLight : public ::testing::TestWithParam<double> {};

// The floor y = 0 seen at 45° at its origin; a point light 10 units away at angle θ above (θ > 0)
// or below (θ < 0) the tangent plane, or in it (θ = 0: <N,L> is exactly 0 in both engines).
// <N,L> = sin θ; its float error is a few ulps (|Δ<N,L>| <= γ(8) + the hit point's rounding over
// the distance, ~1e-6): beyond that both engines must agree on lit or not (the shadow-ray count)
// and on the colour to γ(64); within it, either answer, but finite and consistent.
TEST_P(GrazingLight, BothSidesOfTheTangentPlane) {
    const double theta = GetParam();
    Scene s;
    s.materials.push_back(test::diffuse(Color(0.8), Color(0.2)));
    s.ambient = Color(0.25);
    s.planes.push_back(test::make_plane({0, 0, 0}, {0, 1, 0}, 0));
    s.lights.push_back(test::point_light(10.0 * V3(std::cos(theta), std::sin(theta), 0), Color(1.0)));
    s.camera = one_ray({0, 2, 2}, {0, 0, 0}, {0, 1, 0});
    validate_scene(s);
    const OneSample o = trace_one(s);
    const double band = 1e-6;
    const double ambient = 0.2 * 0.25;
    if (std::fabs(theta) > band) {
        EXPECT_EQ(o.k.shadow, o.r.shadow) << theta;
        EXPECT_EQ(o.k.shadow, theta > 0 ? 1u : 0u) << theta;
        EXPECT_NEAR(o.kernel.r, o.reference.r, 64 * kU * (ambient + 0.8) + 1e-7) << theta;
    } else {
        EXPECT_LE(o.k.shadow, 1u);
        EXPECT_NEAR(o.kernel.r, ambient, 0.8 * 2 * band) << theta;  // at most Kd·Il·<N,L> above ambient
    }
    if (theta == 0) {  // exactly in the plane: <N,L> = 0 exactly, no shadow ray, ambient only
        EXPECT_EQ(o.k.shadow, 0u);
        EXPECT_EQ(o.r.shadow, 0u);
        EXPECT_FLOAT_EQ(float(o.kernel.r), float(ambient));
        EXPECT_FLOAT_EQ(float(o.reference.r), float(ambient));
    }
    std::printf("theta %+.0e: kernel %.9g (%u shadow rays), reference %.9g (%u)\n", theta, o.kernel.r, o.k.shadow,
                o.reference.r, o.r.shadow);
}

INSTANTIATE_TEST_SUITE_P(Angles, GrazingLight,
                         ::testing::Values(1e-1, 1e-3, 1e-5, 1e-7, 0.0, -1e-7, -1e-5, -1e-3, -1e-1),
                         [](const ::testing::TestParamInfo<double>& p) {
                             char b[32];
                             std::snprintf(b, sizeof b, "%s%.0e",
                                           p.param < 0   ? "below_"
                                           : p.param > 0 ? "above_"
                                                         : "in_plane",
                                           std::fabs(p.param));
                             std::string n = p.param == 0 ? "in_plane" : b;
                             for (char& c : n)
                                 if (c == '-' || c == '+' || c == '.') c = '_';
                             return n;
                         });

// ---- grazing view ----------------------------------------------------------------------------

class GrazingView : public ::testing::TestWithParam<double> {};

// The eye 10 units away at angle φ above (φ > 0) or below (φ < 0) the floor, looking at its
// origin; a directional light from above, so the floor's colour is the same everywhere: however
// far the grazing hit point moves with the eye ray's rounding, both engines must give it (the
// underside, two-sided, lit by nothing but ambient: <N,L> < 0 once N is turned to the viewer).
TEST_P(GrazingView, BothSidesOfTheSurface) {
    const double phi = GetParam();
    Scene s;
    s.materials.push_back(test::diffuse(Color(0.8), Color(0.2)));
    s.ambient = Color(0.25);
    s.planes.push_back(test::make_plane({0, 0, 0}, {0, 1, 0}, 0));
    Light d;
    d.kind = LightKind::Directional;
    d.direction = glm::normalize(V3(0.3, -1, 0.2));
    d.intensity = Color(1.0);
    s.lights.push_back(d);
    s.camera = one_ray(10.0 * V3(0, std::sin(phi), std::cos(phi)), {0, 0, 0}, {0, 1, 0});
    validate_scene(s);
    const OneSample o = trace_one(s);
    EXPECT_EQ(o.k.eye_hit, 1u);
    EXPECT_EQ(o.r.eye_hit, 1u);
    EXPECT_EQ(o.k.shadow, o.r.shadow);
    EXPECT_NEAR(o.kernel.r, o.reference.r, 64 * kU * (0.05 + 0.8)) << phi;
    std::printf("phi %+.0e: kernel %.9g, reference %.9g\n", phi, o.kernel.r, o.reference.r);
}

INSTANTIATE_TEST_SUITE_P(Angles, GrazingView, ::testing::Values(1e-1, 1e-3, 1e-5, 1e-6, -1e-6, -1e-5, -1e-3, -1e-1),
                         [](const ::testing::TestParamInfo<double>& p) {
                             char b[32];
                             std::snprintf(b, sizeof b, "%s%.0e", p.param < 0 ? "below_" : "above_",
                                           std::fabs(p.param));
                             std::string n = b;
                             for (char& c : n)
                                 if (c == '-' || c == '+' || c == '.') c = '_';
                             return n;
                         });

// ---- refraction ------------------------------------------------------------------------------

Mesh box(V3 lo, V3 hi, int material) {
    Mesh m;
    for (int i = 0; i < 8; ++i) m.positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
    m.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                   {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    m.material = material;
    return m;
}

Material glass(double ior, double ior_outside = 1.0) {
    Material m;
    m.ka = Color(0.0);
    m.kd = Color(0.0);
    m.ks = Color(0.0);
    m.transparency = Transparency::Refractive;
    m.kt = 1.0;
    m.ior = ior;
    m.ior_outside = ior_outside;
    return m;
}

// The eye inside a glass box (ior 1.5) looking at its top face at incidence θ from the normal.
Scene inside_glass(double theta) {
    Scene s;
    s.materials.push_back(glass(1.5));
    s.background = Color(0.2, 0.5, 0.9);
    s.max_depth = 6;
    s.meshes.push_back(box({-3, -1, -3}, {3, 1, 3}, 0));
    s.camera = one_ray({0, 0, 0}, {std::sin(theta), std::cos(theta), 0}, {0, 0, 1});
    validate_scene(s);
    return s;
}

class CriticalAngle : public ::testing::TestWithParam<double> {};

// Leaving glass (η = 1.5) at θ: the radicand k = 1 − η²·sin²θ crosses 0 at θc = asin(1/1.5);
// dk/dθ = −η²·sin 2θ = −2.24 there, so 1e-6 rad moves k by 2.2e-6, beyond the float band of k
// (|Δk| <= 2η²·|cos θ|·(α + α_n) + γ(8), ~5e-7 for the camera ray's 1e-7 rad): below θc both
// engines refract, above both reflect totally, with the same counts and colour. At θc itself
// the decision is within the band, and the fragility probe must say so; each engine may take
// either branch there, but what it gives must be one of the two answers that 1e-6 rad either
// side give (counts identical, colour within 1e-5): a third answer is a bug the band does not
// excuse.
TEST_P(CriticalAngle, BothEnginesDecideAlike) {
    const double theta_c = std::asin(1 / 1.5), offset = GetParam();
    const Scene s = inside_glass(theta_c + offset);
    const OneSample o = trace_one(s);
    if (offset != 0) {
        EXPECT_EQ(o.k, o.r) << "offset " << offset;
        EXPECT_NEAR(max3(glm::abs(o.kernel - o.reference)), 0.0, 1e-5);
        if (offset < 0)
            EXPECT_GE(o.k.refracted, 1u);  // leaves through the top face
        else
            EXPECT_EQ(o.k.refracted, 0u);  // reflected totally, face after face
    } else {
        EXPECT_TRUE(FragilityProbe(s).pixel(0, 0).fragile()) << "at θc the TIR radicand is within its float band";
        const OneSample refracts = trace_one(inside_glass(theta_c - 1e-6)),
                        reflects = trace_one(inside_glass(theta_c + 1e-6));
        auto one_of_the_two = [&](const test::SampleCounts& counts, const Color& colour) {
            return (counts == refracts.r && max3(glm::abs(colour - refracts.reference)) <= 1e-5) ||
                   (counts == reflects.r && max3(glm::abs(colour - reflects.reference)) <= 1e-5);
        };
        EXPECT_TRUE(one_of_the_two(o.k, o.kernel))
            << "kernels: refracted " << o.k.refracted << ", colour " << o.kernel.b;
        EXPECT_TRUE(one_of_the_two(o.r, o.reference))
            << "reference: refracted " << o.r.refracted << ", colour " << o.reference.b;
    }
    std::printf("theta_c %+.0e: kernel reflected %u refracted %u colour %.6g; reference %u %u %.6g\n", offset,
                o.k.reflected, o.k.refracted, o.kernel.b, o.r.reflected, o.r.refracted, o.reference.b);
}

INSTANTIATE_TEST_SUITE_P(Offsets, CriticalAngle, ::testing::Values(-1e-6, 0.0, 1e-6),
                         [](const ::testing::TestParamInfo<double>& p) {
                             return std::string(p.param < 0 ? "below" : p.param > 0 ? "above" : "at");
                         });

TEST(Refraction, RayAlongTheNormalGoesStraightThrough) {
    const OneSample o = trace_one(inside_glass(0.0));
    EXPECT_EQ(o.k, o.r);
    EXPECT_GE(o.k.refracted, 1u);
    EXPECT_NEAR(max3(glm::abs(o.kernel - o.reference)), 0.0, 1e-6);
    EXPECT_NEAR(o.kernel.b, 0.9, 1e-6) << "kt = 1, no local colour: the background straight through";
}

// A glass ball (ior 1.5 inside, 1.33 outside) in a water ball (1.33), lit and over a floor: the
// image cross-check (every pixel over 1/255 explained, 50 dB).
TEST(Refraction, NestedMediaAgreeWithTheReference) {
    Scene s;
    s.materials = {test::diffuse(Color(0.7, 0.6, 0.5)), glass(1.33), glass(1.5, 1.33)};
    s.materials[1].kt = 0.9;
    s.materials[2].kt = 0.9;
    s.ambient = Color(0.2);
    s.background = Color(0.3, 0.4, 0.6);
    s.max_depth = 8;
    s.planes.push_back(test::make_plane({0, -1.2, 0}, {0, 1, 0}, 0));
    Sphere water, ball;
    water.centre = {0, 0, 0};
    water.radius = 1.1;
    water.material = 1;
    ball.centre = {0.2, 0.1, 0.1};
    ball.radius = 0.5;
    ball.material = 2;
    s.spheres = {water, ball};
    s.lights.push_back(test::point_light({3, 5, 4}, Color(1.0)));
    s.camera.eye = {0, 0.8, 4};
    s.camera.look_at = {0, 0, 0};
    s.camera.width = 96;
    s.camera.height = 72;
    validate_scene(s);
    const test::CrossCheck x = test::cross_check(test::test_device(), s, test::test_settings(), {}, true);
    EXPECT_EQ(test::non_finite_values(x.kernel), 0u);
    EXPECT_EQ(x.stats.bad_samples, 0u);
    EXPECT_TRUE(x.unexplained_pixels.empty()) << x.unexplained_pixels.size() << " unexplained; " << x.metrics.summary();
    EXPECT_TRUE(test::within_band_floor(x.over, x.fragile_pixels))
        << x.over << " pixels over 1/255, " << x.fragile_pixels << " fragile";
    EXPECT_TRUE(x.unexplained_counts.empty());
    EXPECT_GE(x.metrics.psnr, 50.0) << x.metrics.summary();
    EXPECT_GT(x.stats.rays.refracted, 0u);
    std::printf("nested media: %s, %zu over (%s), %zu fragile\n", x.metrics.summary().c_str(), x.over,
                test::format_causes(x.over_causes).c_str(), x.fragile_pixels);
}

// ---- degenerate input ------------------------------------------------------------------------

TEST(Degenerate, LoadersRepairAndBothEnginesRender) {
    for (const char* file : {"tests/scenes/hard/degenerate.json", "tests/scenes/hard/zero_normal_patch.nff"}) {
        const Scene s = load_scene(test::source_path(file));
        const test::CrossCheck x = test::cross_check(test::test_device(), s, test::test_settings(), {}, true);
        EXPECT_EQ(test::non_finite_values(x.kernel), 0u) << file;
        EXPECT_EQ(test::non_finite_values(x.reference), 0u) << file;
        EXPECT_EQ(x.stats.bad_samples, 0u) << file;
        EXPECT_EQ(x.ref_totals.invalid, 0u) << file;
        EXPECT_TRUE(x.unexplained_pixels.empty()) << file << ": " << x.metrics.summary();
        EXPECT_TRUE(test::within_band_floor(x.over, x.fragile_pixels))
            << file << ": " << x.over << " over 1/255, " << x.fragile_pixels << " fragile";
        std::printf("%s: %zu triangles, %zu warnings; %s\n", file, s.triangle_count(), s.warnings.size(),
                    x.metrics.summary().c_str());
    }
    const Scene d = load_scene(test::source_path("tests/scenes/hard/degenerate.json"));
    EXPECT_FALSE(d.warnings.empty()) << "the zero-area triangles are reported";
    EXPECT_EQ(d.meshes[0].triangles.size(), 1u) << "of the mesh's three triangles, two have no area";
}

TEST(Degenerate, AllCollinearPolygonIsAUserError) {
    EXPECT_THROW(
        parse_json_scene(R"({"objects": [{"type": "polygon", "vertices": [[0,0,0], [1,0,0], [2,0,0], [3,0,0]]}]})",
                         "line.json", "/"),
        UserError);
}

class SpecularExponent : public ::testing::TestWithParam<double> {};

// The float error of the highlight's cosine c at one eye sample, from the error model of
// host/verify/fragility.h (docs/crosscheck.md, "The fragility probe"): the eye ray is off by
// (ε, α) = (u·|eye|, γ(12)), its hit point by ε_p = (ε + α·t)/|cos θ| + γ(16)·t + γ(2)·|p|, a
// sphere's normal by α_n = ε_p/r + γ(8)·|p|/r, the direction to the light by ε_p/d. Phong's
// R = 2<N,L>N − L is then off by 4α_n + 3ε_p/d, V = −D by α; Blinn's H = (L + V)/|L + V| by
// (ε_p/d + α)/|L + V|; and computing c itself costs γ(16).
double cosine_error(const Scene& s, const ref::Hit<double>& h, const V3& d, const V3& eye, SpecularModel model) {
    const double alpha = test::bounds::gamma(12),
                 eps = kU * std::max({std::fabs(eye.x), std::fabs(eye.y), std::fabs(eye.z)});
    const double r = s.spheres[std::size_t(h.index)].radius,
                 mag = std::max({std::fabs(h.point.x), std::fabs(h.point.y), std::fabs(h.point.z)});
    const double cos_theta = std::fabs(glm::dot(d, h.geometric_normal));
    const double eps_p = (eps + alpha * h.t) / std::max(cos_theta, 1e-3) + 16 * kU * h.t + 2 * kU * mag;
    const double alpha_n = eps_p / r + 8 * kU * mag / r;
    const V3 to_light = s.lights[0].position - h.point;
    const double dist = glm::length(to_light);
    if (model == SpecularModel::Phong) return 4 * alpha_n + 3 * eps_p / dist + alpha + 16 * kU;
    const double sum = glm::length(to_light / dist - d);  // |L + V|
    return alpha_n + (eps_p / dist + alpha) / std::max(sum, 1e-6) + 16 * kU;
}

// How far the kernels' colour of the eye sample `ray` (pixel (x, y)) may be from the
// reference's: the highlight Ks·Il·c^ns moves by as much as c^ns does over c's error interval
// [c − δ, c + δ] (so a sharp highlight is ill-conditioned in float by nature, and its bound says
// so only where it is sharp), the diffuse term by Kd·Il·(α_n + ε_p/d) <= Kd·Il·δ, and the
// colour's own arithmetic by γ(64)·M (M = Ka·Ia + Il·(Kd + Ks)). The scene: Kd 0.3, Ks 0.8,
// Ka·Ia 0.01, one light of intensity 1.
double colour_bound(const Scene& s, const ref::Renderer<double>& rd, const ref::Ray<double>& ray, int x, int y,
                    double ns) {
    double bound = 64 * kU * (0.1 * 0.1 + 1.0 * (0.3 + 0.8));
    const auto h = rd.intersect(ray, x, y);
    if (!h) return bound;
    const Material& mat = s.materials[std::size_t(h->material)];
    const V3 n = h->geometric_normal, l = glm::normalize(s.lights[0].position - h->point), v = -ray.direction;
    const double c = mat.specular == SpecularModel::Phong ? glm::dot(2 * glm::dot(n, l) * n - l, v)
                                                          : glm::dot(n, glm::normalize(l + v));
    const double delta = cosine_error(s, *h, ray.direction, s.camera.eye, mat.specular);
    const double e = std::max(ns, 1.0), hi = std::pow(std::clamp(c + delta, 0.0, 1.0), e),
                 mid = std::pow(std::clamp(c, 0.0, 1.0), e), lo = std::pow(std::clamp(c - delta, 0.0, 1.0), e);
    if (ns > 0) bound += 0.8 * std::max(hi - mid, mid - lo);  // at ns = 0, c^0 = 1 whatever c
    return bound + 0.3 * delta;
}

// The point of a sphere where the light's mirror direction points at the eye: the highlight's
// centre (c = 1 for Phong and Blinn alike, N halfway between L and V).
V3 highlight_centre(const Sphere& sp, const V3& light, const V3& eye) {
    V3 n = glm::normalize(glm::normalize(light - sp.centre) + glm::normalize(eye - sp.centre));
    for (int i = 0; i < 50; ++i) {
        const V3 p = sp.centre + sp.radius * n;
        n = glm::normalize(glm::normalize(light - p) + glm::normalize(eye - p));
    }
    return sp.centre + sp.radius * n;
}

// ns = 0, 1, 1e4, 1e6: no overflow in either engine, and at every pixel, and at each
// highlight's centre (which no pixel of a sharp highlight hits), the colours agree within the
// derived bound above.
TEST_P(SpecularExponent, NoOverflowAndAgreement) {
    const double ns = GetParam();
    Scene s;
    Material m = test::diffuse(Color(0.3, 0.2, 0.1));
    m.ks = Color(0.8);
    m.ns = ns;
    s.materials = {m};
    Material blinn = m;
    blinn.specular = SpecularModel::Blinn;
    s.materials.push_back(blinn);
    s.ambient = Color(0.1);
    Sphere a, b;
    a.centre = {-1.1, 0, 0};
    b.centre = {1.1, 0, 0};
    b.material = 1;
    s.spheres = {a, b};
    s.lights.push_back(test::point_light({0, 3, 6}, Color(1.0)));
    s.camera.eye = {0, 0, 5};
    s.camera.width = 96;
    s.camera.height = 48;
    validate_scene(s);
    KernelRenderer kr(test::test_device(), s, test::test_settings());
    const Image k = test::checked_render(kr);
    const ref::Renderer<double> rd(s);
    const Image r = test::checked_reference(rd);
    double worst = 0, worst_ratio = 0;
    std::size_t over = 0;
    std::ostringstream bad;
    auto check = [&](const float* kp, const float* rp, double bound, const std::string& where) {
        for (int c = 0; c < 3; ++c) {
            const double e = std::fabs(double(kp[c]) - double(rp[c]));
            worst = std::max(worst, e);
            worst_ratio = std::max(worst_ratio, e / bound);
            if (e > bound && ++over <= 5)
                bad << "\n  " << where << " channel " << c << ": kernel " << kp[c] << ", reference " << rp[c]
                    << ", bound " << bound;
        }
    };
    for (int y = 0; y < k.height; ++y)
        for (int x = 0; x < k.width; ++x)
            check(k.pixel(x, y), r.pixel(x, y), colour_bound(s, rd, rd.camera_ray(x + 0.5, y + 0.5), x, y, ns),
                  (std::ostringstream() << "(" << x << ", " << y << ")").str());
    std::ostringstream peaks;
    for (const Sphere& sp : s.spheres) {
        Scene one = s;
        one.camera = one_ray(s.camera.eye, highlight_centre(sp, s.lights[0].position, s.camera.eye), {0, 1, 0});
        const OneSample o = trace_one(one);
        const ref::Renderer<double> ro(one);
        const float kc[3] = {float(o.kernel.r), float(o.kernel.g), float(o.kernel.b)};
        const float rc[3] = {float(o.reference.r), float(o.reference.g), float(o.reference.b)};
        const double bound = colour_bound(one, ro, ro.camera_ray(0.5, 0.5), 0, 0, ns);
        check(kc, rc, bound, sp.material ? "Blinn highlight" : "Phong highlight");
        peaks << (sp.material ? "; Blinn" : "; Phong") << " peak: kernel " << kc[0] << ", reference " << rc[0]
              << ", bound " << bound;
    }
    EXPECT_EQ(over, 0u) << "ns " << ns << ": channels over their bound:" << bad.str();
    std::printf("ns %g: largest difference %.3g, worst difference/bound %.3g%s\n", ns, worst, worst_ratio,
                peaks.str().c_str());
}

INSTANTIATE_TEST_SUITE_P(Exponents, SpecularExponent, ::testing::Values(0.0, 1.0, 1e4, 1e6),
                         [](const ::testing::TestParamInfo<double>& p) {
                             char b[32];
                             std::snprintf(b, sizeof b, "ns_%g", p.param);
                             std::string n = b;
                             for (char& c : n)
                                 if (c == '+' || c == '.') c = '_';
                             return n;
                         });

// H = L + V with L = −V: no halfway vector. Both engines' specular terms give 0 for Blinn (and a
// finite value for Phong), never NaN, for every ns. (At ns = 0 Phong's cosine here is negative,
// where the engines differ by convention: SpecularExponent/ns_0 has that case.)
TEST(Degenerate, HalfwayVectorOfOppositeDirections) {
    const V3 n(0, 0, 1), v = glm::normalize(V3(0.3, 0.2, 0.9)), l = -v;
    for (const double ns : {0.0, 1.0, 32.0, 1e6}) {
        const double rb = ref::specular(SpecularModel::Blinn, n, l, v, ns),
                     rp = ref::specular(SpecularModel::Phong, n, l, v, ns);
        const float kb = specular_term(LUZ_SPEC_BLINN, float(ns), make_float3(0, 0, 1),
                                       make_float3(float(l.x), float(l.y), float(l.z)),
                                       make_float3(float(v.x), float(v.y), float(v.z)));
        const float kp = specular_term(LUZ_SPEC_PHONG, float(ns), make_float3(0, 0, 1),
                                       make_float3(float(l.x), float(l.y), float(l.z)),
                                       make_float3(float(v.x), float(v.y), float(v.z)));
        EXPECT_EQ(rb, 0.0) << ns;
        EXPECT_EQ(kb, 0.0f) << ns;
        EXPECT_TRUE(std::isfinite(rp) && std::isfinite(kp)) << ns;
        if (ns > 0) {
            EXPECT_NEAR(kp, rp, 1e-6 * std::max(1.0, ns)) << ns;
        }
    }
}

// A light exactly at the shaded point (d = 0): it lights nothing and casts no shadow ray, with
// and without a0 = 0 attenuation (whose f(0) would be 1/0); a light just off the surface with
// a0 = 0: f = min(1, 1/(a1·d)) = 1.
TEST(Degenerate, LightOnTheSurface) {
    for (const double height : {0.0, 1e-3}) {
        for (const Attenuation a : {Attenuation{1, 0, 0}, Attenuation{0, 1, 0}}) {
            Scene s;
            s.materials.push_back(test::diffuse(Color(0.8), Color(0.2)));
            s.ambient = Color(0.25);
            s.planes.push_back(test::make_plane({0, 0, 0}, {0, 1, 0}, 0));
            Light l = test::point_light({0, height, 0}, Color(1.0));
            l.attenuation = a;
            s.lights.push_back(l);
            s.camera = one_ray({0, 5, 0}, {0, 0, 0});  // the one ray hits (0, 0, 0) exactly
            validate_scene(s);
            const OneSample o = trace_one(s);
            EXPECT_EQ(o.k.shadow, o.r.shadow) << height << " a0 " << a.a0;
            EXPECT_EQ(o.k.shadow, height > 0 ? 1u : 0u);
            const double expected = 0.2 * 0.25 + (height > 0 ? 0.8 : 0.0);  // <N,L> = 1, f = 1
            EXPECT_NEAR(o.kernel.r, expected, 1e-6) << height << " a0 " << a.a0;
            EXPECT_NEAR(o.reference.r, expected, 1e-7) << height << " a0 " << a.a0;  // stored as float
        }
    }
}

}  // namespace
}  // namespace luz
