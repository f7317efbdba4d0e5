// The shade stage (luz_stage_shade: local shading with its shadow rays) against the reference's
// shade_local on identical hit records: the reference's hits, rounded to float, fed to both.
// One scene per material feature: Phong and Blinn at several exponents, attenuation, each light
// kind (point, directional, rectangle and sphere area lights), checker and image textures, flat,
// Gouraud and Phong mesh shading, transparent occluders in shadows (interpolated, filtered,
// refractive) and screen-door ones.
//
// The derived tolerance per sample (docs/crosscheck.md, "Shading"): the kernels shade a point, a
// normal and texture coordinates that differ from the reference's by their float rounding, so
//   |kernel − reference| <= (the reference's own change for a hit moved by that rounding: eye rays
//                             moved across by γ(8)·(|p| + t), the largest of four)
//                          + γ(64)·M  (the float evaluation of the terms; M = Ka·Ia + Σ f·Il·(Kd + Ks))
//                          + Σ Ks·f·Il·spec·ns·γ(16)/c   (c^ns amplifies the cosine's rounding ns-fold)
// per channel, except at samples the fragility probe (depth 1) calls fragile: a terminator, a
// shadow edge or a checker edge within the float band, where a decision may flip. Shadow-ray
// counts are identical over the samples that are not fragile.
#include "stage_scenes.h"

#include "util/device.h"
#include "util/rays.h"
#include "util/stages.h"
#include "verify/fragility.h"

#include "world.h"  // reference/: light sample points

#include "reference/reference.h"
#include "scene/load.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <map>
#include <sstream>

namespace luz {
namespace {

using V3 = glm::dvec3;
constexpr double u = 1.0 / 16777216.0;
constexpr double gamma(int n) { return n * u / (1 - n * u); }

Material mat(Color kd, Color ks = Color(0.0), double ns = 1, SpecularModel model = SpecularModel::Phong) {
    Material m;
    m.ka = kd * 0.3;
    m.kd = kd;
    m.ks = ks;
    m.ns = ns;
    m.specular = model;
    return m;
}

Light point(V3 p, Color i, Attenuation a = {}) {
    Light l;
    l.kind = LightKind::Point;
    l.position = p;
    l.intensity = i;
    l.attenuation = a;
    return l;
}

Plane floor_plane(int material) {
    Plane p;
    p.point = {0, 0, 0};
    p.normal = {0, 1, 0};
    p.u_axis = {1, 0, 0};
    p.v_axis = glm::cross(p.normal, p.u_axis);
    p.material = material;
    return p;
}

Sphere ball(V3 c, double r, int m) {
    Sphere s;
    s.centre = c;
    s.radius = r;
    s.material = m;
    return s;
}

// A base: camera, ambient, a floor of material 0 and three balls of materials 1..3.
Scene base(const std::vector<Material>& balls) {
    Scene s;
    s.camera.eye = {0, 2.5, 7};
    s.camera.look_at = {0, 0.7, 0};
    s.camera.fov_y_deg = 45;
    s.camera.width = 96;
    s.camera.height = 72;
    s.ambient = Color(0.2);
    s.materials.push_back(mat(Color(0.6, 0.55, 0.5)));
    for (const Material& m : balls) s.materials.push_back(m);
    s.planes.push_back(floor_plane(0));
    for (std::size_t i = 0; i < balls.size(); ++i)
        s.spheres.push_back(ball({-2.2 + 2.2 * double(i), 0.9, 0}, 0.9, int(i) + 1));
    return s;
}

const std::vector<std::string>& feature_names() {
    static const std::vector<std::string> names = {
        "phong",        "blinn",   "attenuation",   "directional",  "rectangle_light",
        "sphere_light", "checker", "image_texture", "mesh_shading", "transparent_shadows",
        "mask"};
    return names;
}

Scene feature_scene(const std::string& name) {
    Scene s;
    if (name == "phong" || name == "blinn") {
        const SpecularModel m = name == "phong" ? SpecularModel::Phong : SpecularModel::Blinn;
        s = base({mat(Color(0.7, 0.1, 0.1), Color(0.6), 1, m), mat(Color(0.1, 0.6, 0.1), Color(0.6), 20, m),
                  mat(Color(0.1, 0.2, 0.7), Color(0.8), 200, m)});
        s.lights = {point({4, 6, 5}, Color(0.9)), point({-5, 4, 3}, Color(0.3, 0.35, 0.5))};
    } else if (name == "attenuation") {
        s = base({mat(Color(0.7), Color(0.4), 30), mat(Color(0.7), Color(0.4), 30), mat(Color(0.7), Color(0.4), 30)});
        s.lights = {point({-2.2, 3, 2}, Color(2.0), {1, 0.3, 0.1}), point({2.2, 3, 2}, Color(1.5), {0.2, 0.0, 0.3}),
                    point({0, 2.5, 2.5}, Color(0.8), {0, 1, 0})};
    } else if (name == "directional") {
        s = base({mat(Color(0.6, 0.4, 0.2), Color(0.5), 40), mat(Color(0.6), Color(0.3), 10)});
        Light d;
        d.kind = LightKind::Directional;
        d.direction = glm::normalize(V3(-0.4, -1, -0.3));
        d.intensity = Color(0.8);
        s.lights = {d};
    } else if (name == "rectangle_light" || name == "sphere_light") {
        s = base({mat(Color(0.6), Color(0.4), 25), mat(Color(0.5, 0.6, 0.7), Color(0.2), 60)});
        Light l;
        l.samples = 16;
        l.intensity = Color(1.2, 1.0, 0.8);
        if (name == "rectangle_light") {
            l.kind = LightKind::Rectangle;
            l.position = {-1, 4, -1};
            l.edge_u = {2, 0, 0};
            l.edge_v = {0, 0, 2};
        } else {
            l.kind = LightKind::Sphere;
            l.position = {2, 3.5, 2};
            l.radius = 0.8;
        }
        l.attenuation = {1, 0.05, 0.01};
        s.lights = {l};
    } else if (name == "checker" || name == "image_texture") {
        s = base({mat(Color(0.8), Color(0.3), 20), mat(Color(0.8))});
        Texture t;
        if (name == "checker") {
            t.kind = TextureKind::Checker;
            t.colour_a = Color(0.9);
            t.colour_b = Color(0.2, 0.1, 0.1);
            t.scale = 2;
        } else {
            t.kind = TextureKind::Image;
            t.width = 8;
            t.height = 4;
            for (int i = 0; i < t.width * t.height; ++i)
                for (int c = 0; c < 3; ++c) t.texels.push_back(float(0.2 + 0.7 * (((i * 7 + c * 3) % 11) / 10.0)));
        }
        s.textures.push_back(t);
        for (Material& m : s.materials) m.texture = 0;
        // A textured quad with uvs.
        Mesh q;
        q.positions = {{-3, 0.01, 1.5}, {3, 0.01, 1.5}, {3, 2.5, -2}, {-3, 2.5, -2}};
        q.uvs = {{0, 0}, {1.5, 0}, {1.5, 1.2}, {0, 1.2}};
        q.triangles = {{0, 1, 2}, {0, 2, 3}};
        q.triangle_uvs = q.triangles;
        q.material = 2;
        s.meshes.push_back(q);
        s.lights = {point({3, 6, 5}, Color(0.9))};
    } else if (name == "mesh_shading") {
        s = base({});
        for (MeshShading sh : {MeshShading::Flat, MeshShading::Gouraud, MeshShading::Phong}) {
            Material m = mat(Color(0.6, 0.5, 0.3), Color(0.5), 30);
            m.shading = sh;
            s.materials.push_back(m);
        }
        for (int i = 0; i < 3; ++i) {
            Mesh m = test::icosphere({-2.2 + 2.2 * i, 1.0, 0}, 1.0, 1);
            m.material = i + 1;
            s.meshes.push_back(m);
        }
        s.lights = {point({4, 6, 5}, Color(0.9)), point({-4, 3, 4}, Color(0.3))};
    } else if (name == "transparent_shadows" || name == "mask") {
        s = base({mat(Color(0.7))});
        // Occluders between the light and the floor.
        Material a = mat(Color(0.5, 0.2, 0.2));
        if (name == "mask") {
            a.transparency = Transparency::Mask;
            a.kt = 0.5;
            s.materials.push_back(a);
        } else {
            Material interp = a, filt = a, refr = a;
            interp.transparency = Transparency::Interpolated;
            interp.kt = 0.5;
            filt.transparency = Transparency::Filtered;
            filt.kt = 0.7;
            filt.ot = Color(1.0, 0.5, 0.2);
            refr.transparency = Transparency::Refractive;
            refr.kt = 0.8;
            s.materials.push_back(interp);
            s.materials.push_back(filt);
            s.materials.push_back(refr);
        }
        const int first = 2;
        for (int i = 0; i < (name == "mask" ? 1 : 3); ++i) {
            Mesh q;
            const double x = -2.5 + 1.8 * i;
            q.positions = {{x, 2.2, -1}, {x + 1.5, 2.2, -1}, {x + 1.5, 2.2, 1.5}, {x, 2.2, 1.5}};
            q.triangles = {{0, 1, 2}, {0, 2, 3}};
            q.material = first + i;
            s.meshes.push_back(q);
        }
        s.lights = {point({0.5, 7, 1}, Color(1.0))};
    }
    validate_scene(s);
    return test::float_exact(s);
}

class ShadingCrossCheck : public ::testing::TestWithParam<std::string> {};

double max3(const Color& c) { return std::max({c.r, c.g, c.b}); }

TEST_P(ShadingCrossCheck, ShadeStageAgreesOnIdenticalHits) {
    const Scene scene = feature_scene(GetParam());
    const KernelRenderer kr(test::test_device(), scene, test::stage_settings());
    const test::StageRunner st(kr);
    const FragilityProbe probe(scene);
    const ref::Renderer<double>& rd = probe.reference();
    std::vector<ref::LightPoint<double>> lights;
    for (const Light& l : scene.lights)
        for (const auto& p : ref::sample_light<double>(l)) lights.push_back(p);

    struct Sample {
        ref::Ray<double> ray;
        ref::Hit<double> hit;
        int px, py;
        bool fragile;
        Color colour;
        std::uint64_t shadow;
        double tol;
    };
    std::vector<Sample> samples;
    std::vector<LuzRay> rays;
    std::vector<LuzHit> hits;
    std::vector<int2> pixels;
    std::size_t fragile = 0;
    std::map<std::string, int> causes;
    const Camera& c = scene.camera;
    for (int y = 0; y < c.height; ++y)
        for (int x = 0; x < c.width; ++x) {
            const ref::Ray<double> eye = rd.camera_ray(x + 0.5, y + 0.5);
            const test::TestRay tr = test::make_ray(eye.origin, eye.direction);
            ref::Ray<double> ray;
            ray.origin = tr.o;
            ray.direction = tr.d;
            const std::optional<ref::Hit<double>> h = rd.intersect(ray, x, y);
            if (!h) continue;
            Sample s{ray, *h, x, y, false, Color(0.0), 0, 0.0};
            const Verdict v = probe.sample(x + 0.5, y + 0.5, x, y, 1);
            s.fragile = v.fragile();
            if (s.fragile) {
                ++fragile;
                ++causes[cause_name(v.cause)];
            }
            ref::RayCounts counts;
            s.colour = rd.shade_local(ray, *h, x, y, &counts);
            s.shadow = counts.shadow;
            // The tolerance: the reference's own change for hits moved by the float rounding.
            const double move = gamma(8) * (glm::length(h->point) + h->t);
            V3 a, b;
            {
                const V3 helper = std::fabs(ray.direction.x) < 0.9 ? V3(1, 0, 0) : V3(0, 1, 0);
                a = glm::normalize(glm::cross(ray.direction, helper));
                b = glm::cross(ray.direction, a);
            }
            double change = 0;
            for (const V3& w : {a, -a, b, -b}) {
                ref::Ray<double> moved = ray;
                moved.origin += move * w;
                const std::optional<ref::Hit<double>> hm = rd.intersect(moved, x, y);
                if (!hm || hm->kind != h->kind || hm->index != h->index) continue;  // an edge: the probe's business
                change = std::max(change, max3(glm::abs(rd.shade_local(moved, *hm, x, y, nullptr) - s.colour)));
            }
            const Material& m = scene.materials[std::size_t(h->material)];
            double magnitude = max3(m.ka * scene.ambient), spec_amp = 0;
            const double side = glm::dot(ray.direction, h->geometric_normal) > 0 ? -1.0 : 1.0;
            const V3 n = side * h->shading_normal, view = -ray.direction;
            for (const auto& lp : lights) {
                magnitude += max3(lp.intensity) * (max3(m.kd) + max3(m.ks));
                if (!(m.ns > 0) || !(max3(m.ks) > 0)) continue;
                const V3 l = lp.at_infinity ? lp.position : glm::normalize(lp.position - h->point);
                const double cosine = m.specular == SpecularModel::Phong ? glm::dot(2 * glm::dot(n, l) * n - l, view)
                                                                         : glm::dot(n, glm::normalize(l + view));
                if (cosine > 0)
                    spec_amp +=
                        max3(lp.intensity) * max3(m.ks) * m.ns * std::pow(cosine, std::max(m.ns - 1, 0.0)) * gamma(16);
            }
            const bool gouraud = h->kind == ref::Kind::Triangle && m.shading == MeshShading::Gouraud;
            if (gouraud) spec_amp = magnitude * std::max(1.0, m.ns) * gamma(16);  // at the vertices: bounded by c <= 1
            s.tol = change + gamma(64) * magnitude + spec_amp;
            samples.push_back(s);
            rays.push_back(tr.device());
            LuzHit lh;
            lh.t = float(h->t);
            lh.u = float(h->u);
            lh.v = float(h->v);
            lh.prim = st.device_prim(static_cast<int>(h->kind), h->index);
            hits.push_back(lh);
            pixels.push_back(int2{x, y});
        }
    ASSERT_FALSE(samples.empty());
    const test::ShadeResult k = st.shade(rays, hits, &pixels);
    std::size_t failures = 0;
    double worst_ratio = 0, worst_error = 0;
    std::ostringstream bad;
    bad.precision(9);
    std::vector<LuzRay> steady_rays;
    std::vector<LuzHit> steady_hits;
    std::vector<int2> steady_pixels;
    std::uint64_t steady_shadow = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const Sample& s = samples[i];
        const Color kc(k.colours[i].x, k.colours[i].y, k.colours[i].z);
        EXPECT_TRUE(std::isfinite(kc.r) && std::isfinite(kc.g) && std::isfinite(kc.b));
        if (s.fragile) continue;
        steady_rays.push_back(rays[i]);
        steady_hits.push_back(hits[i]);
        steady_pixels.push_back(pixels[i]);
        steady_shadow += s.shadow;
        // The colours are stored as float: half an ulp of each.
        const double err = max3(glm::abs(kc - s.colour));
        const double tol = s.tol + u * max3(glm::abs(s.colour));
        worst_error = std::max(worst_error, err);
        if (tol > 0) worst_ratio = std::max(worst_ratio, err / tol);
        if (err > tol && ++failures <= 8)
            bad << "\n  pixel (" << s.px << ", " << s.py << ") kind " << int(s.hit.kind) << " index " << s.hit.index
                << ": kernel " << kc.r << " " << kc.g << " " << kc.b << ", reference " << s.colour.r << " "
                << s.colour.g << " " << s.colour.b << ", error " << err << " > " << tol;
    }
    EXPECT_EQ(failures, 0u) << GetParam() << ":" << bad.str();
    // Shadow rays: the same number over the samples with no fragile decision.
    const test::ShadeResult steady = st.shade(steady_rays, steady_hits, &steady_pixels);
    EXPECT_EQ(steady.counters[LUZ_COUNT_SHADOW], steady_shadow);
    std::string cause_line;
    for (const auto& [cause, n] : causes) cause_line += " " + cause + ": " + std::to_string(n) + ";";
    std::printf(
        "%s: %zu hits, %zu fragile (%s ), worst error %.3g, worst error/tolerance %.3g; shadow rays %u kernel, %llu "
        "reference\n",
        GetParam().c_str(), samples.size(), fragile, cause_line.c_str(), worst_error, worst_ratio,
        steady.counters[LUZ_COUNT_SHADOW], static_cast<unsigned long long>(steady_shadow));
}

INSTANTIATE_TEST_SUITE_P(Features, ShadingCrossCheck, ::testing::ValuesIn(feature_names()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace luz
