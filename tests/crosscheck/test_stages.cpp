// The kernels' stages one by one against the reference in double (docs/crosscheck.md, "Stages"):
//   - ray generation for every camera mode: directions within a per-ray bound derived from the
//     camera formula's float operations;
//   - closest hit over seeded random, grazing, edge/vertex and log-scale ray sets on scenes of
//     each primitive kind and mixed BVH scenes (1e5 random rays each): hit/miss and the primitive
//     agree except where the exact ray lies within the derived float band of a boundary
//     (tests/util/bounds.h), t and the barycentrics within their derived bounds, normals within
//     the angle that t's bound allows;
//   - any hit on segments, with the same exclusion.
// The scenes are float-exact (both engines intersect the same numbers); rays are float values.
#include "stage_scenes.h"

#include "shapes.h"  // reference/: the per-primitive hit records, for normals at the kernels' t
#include "util/bounds.h"
#include "util/device.h"
#include "util/rays.h"
#include "util/stages.h"

#include "reference/reference.h"
#include "scene/load.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace luz {
namespace {

using test::bounds::gamma;
using test::bounds::u;
using V3 = glm::dvec3;

V3 xyz(const float4& v) { return {v.x, v.y, v.z}; }

// ---- ray generation --------------------------------------------------------------------------

struct CameraCase {
    const char* name;
    Camera camera;
};

Camera camera(V3 eye, V3 look_at, V3 up, double fov, int w, int h, PixelSampling s, int n = 1) {
    Camera c;
    c.eye = eye;
    c.look_at = look_at;
    c.up = up;
    c.fov_y_deg = fov;
    c.width = w;
    c.height = h;
    c.sampling = s;
    c.samples_per_axis = n;
    return c;
}

class RayGeneration : public ::testing::TestWithParam<CameraCase> {};

// The derivation (docs/crosscheck.md, "Ray generation"). The kernel computes, in float, with
// f, R, U the host's double frame rounded to float once (R and U pre-scaled by aspect·tan and
// tan):  x = 2·sx/W − 1,  y = 1 − 2·sy/H,  v = (f + R·x) + U·y,  n = v·(1/sqrt(<v, v>)).
// Per coordinate k, with S_k = |f_k| + |R_k·x| + |U_k·y|:
//   |Δx| <= u·|2sx/W| + u·|x| + 2|Δsx|/W            (division, subtraction, the sample's rounding)
//   |Δv_k| <= u·S_k (f, R, U rounded) + u·|R_k x| + u·|U_k y| + u·|f_k + R_k x| + u·|v_k|
//             + |R_k|·|Δx| + |U_k|·|Δy|
//   1/sqrt(<v, v>): γ(3)/2 (the dot) + 6u (sqrt, 3 ulps) + 5u (division, 2.5 ulps); then ·u.
//   |Δn_k| <= |Δv_k|/|v| + |n_k|·(|Δv|/|v| + γ(3)/2 + 12u)
// (|v| >= 1 since R and U are perpendicular to the unit f.) The reference is exact by comparison.
TEST_P(RayGeneration, DirectionsWithinTheDerivedBound) {
    const CameraCase& cc = GetParam();
    Scene scene;
    scene.materials.push_back(Material{});
    Sphere s;
    scene.spheres.push_back(s);
    scene.camera = cc.camera;
    validate_scene(scene);
    const KernelRenderer kr(test::test_device(), scene, test::stage_settings());
    const test::StageRunner st(kr);
    const ref::Renderer<double> rd(scene);
    const LuzGlobals& g = kr.device_scene().globals;
    const V3 f = xyz(g.forward), R = xyz(g.right), U = xyz(g.up);
    const Camera& c = scene.camera;

    // Every sample position of the mode, as luz_render computes it in float; the reference
    // gets the exact position.
    std::vector<float4> points;
    std::vector<glm::dvec2> exact;
    const int n = c.sampling == PixelSampling::Stratified ? c.samples_per_axis : 1;
    const int gw = c.sampling == PixelSampling::SpdCorners ? c.width + 1 : c.width;
    const int gh = c.sampling == PixelSampling::SpdCorners ? c.height + 1 : c.height;
    for (int y = 0; y < gh; ++y)
        for (int x = 0; x < gw; ++x)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    float sx, sy;
                    double ex, ey;
                    if (c.sampling == PixelSampling::SpdCorners) {
                        sx = float(x), sy = float(y), ex = x, ey = y;
                    } else if (c.sampling == PixelSampling::Centre) {
                        sx = float(x) + 0.5f, sy = float(y) + 0.5f, ex = x + 0.5, ey = y + 0.5;
                    } else {
                        const float inv = 1.0f / float(n);
                        sx = float(x) + (float(i) + 0.5f) * inv, sy = float(y) + (float(j) + 0.5f) * inv;
                        ex = x + (i + 0.5) / n, ey = y + (j + 0.5) / n;
                    }
                    points.push_back(make_float4(sx, sy, float(x), float(y)));
                    exact.push_back({ex, ey});
                }
    const std::vector<LuzRay> rays = st.generate(points);
    ASSERT_EQ(rays.size(), points.size());
    double worst_ratio = 0, worst_error = 0, worst_bound = 0;
    std::size_t failures = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const ref::Ray<double> r = rd.camera_ray(exact[i].x, exact[i].y);
        const double sx = points[i].x, sy = points[i].y;
        EXPECT_EQ(xyz(rays[i].origin), V3(float(c.eye.x), float(c.eye.y), float(c.eye.z)));
        EXPECT_EQ(rays[i].origin.w, 0.0f);
        EXPECT_TRUE(std::isinf(rays[i].direction.w));
        const double x = 2 * sx / c.width - 1, y = 1 - 2 * sy / c.height;
        const double dx = u * std::fabs(2 * sx / c.width) + u * std::fabs(x) + 2 * std::fabs(sx - exact[i].x) / c.width;
        const double dy =
            u * std::fabs(2 * sy / c.height) + u * std::fabs(y) + 2 * std::fabs(sy - exact[i].y) / c.height;
        const V3 v = f + R * x + U * y;
        V3 dv;
        for (int k = 0; k < 3; ++k) {
            const double S = std::fabs(f[k]) + std::fabs(R[k] * x) + std::fabs(U[k] * y);
            dv[k] = u * S + u * std::fabs(R[k] * x) + u * std::fabs(U[k] * y) + u * std::fabs(f[k] + R[k] * x) +
                    u * std::fabs(v[k]) + std::fabs(R[k]) * dx + std::fabs(U[k]) * dy;
        }
        const double lv = glm::length(v);
        for (int k = 0; k < 3; ++k) {
            const double nk = v[k] / lv;
            const double bound = dv[k] / lv + std::fabs(nk) * (glm::length(dv) / lv + gamma(3) / 2 + 12 * u);
            const double err = std::fabs(double(k == 0   ? rays[i].direction.x
                                                : k == 1 ? rays[i].direction.y
                                                         : rays[i].direction.z) -
                                         r.direction[k]);
            if (err > bound && ++failures <= 5)
                ADD_FAILURE() << "sample (" << exact[i].x << ", " << exact[i].y << ") component " << k << ": error "
                              << err << " > bound " << bound;
            if (bound > 0 && err / bound > worst_ratio) worst_ratio = err / bound;
            worst_error = std::max(worst_error, err);
            worst_bound = std::max(worst_bound, bound);
        }
    }
    EXPECT_EQ(failures, 0u);
    std::printf(
        "%s: %zu rays, largest error %.3g (%.1f ulps of 1), largest bound %.3g (%.1f ulps), worst error/bound %.2f\n",
        cc.name, rays.size(), worst_error, worst_error / (2 * u), worst_bound, worst_bound / (2 * u), worst_ratio);
}

INSTANTIATE_TEST_SUITE_P(Cameras, RayGeneration,
                         ::testing::Values(CameraCase{"centre", camera({0, 1.7, 7.5}, {0, 0.8, 0}, {0, 1, 0}, 40, 160,
                                                                       120, PixelSampling::Centre)},
                                           CameraCase{"spd_corners", camera({2.1, 1.3, 1.7}, {0, 0, 0.1}, {0, 0, 1}, 45,
                                                                            128, 128, PixelSampling::SpdCorners)},
                                           CameraCase{"stratified3", camera({-3, 2, 5}, {0.5, 0, 0}, {0.3, 1, 0.1}, 60,
                                                                            96, 64, PixelSampling::Stratified, 3)},
                                           CameraCase{"wide_far", camera({1e4, -2e3, 3e3}, {0, 0, 0}, {0, 1, 0}, 150,
                                                                         200, 50, PixelSampling::Centre)}),
                         [](const ::testing::TestParamInfo<CameraCase>& p) { return std::string(p.param.name); });

// ---- closest and any hit ---------------------------------------------------------------------

// The primitives as the device holds them, evaluated exactly with the derived bounds.
struct Exactly {
    const DeviceScene& ds;
    test::bounds::Exact operator()(int prim, const test::bounds::Ray& r) const {
        const int kind = prim & 3, i = prim >> 2;
        switch (kind) {
            case LUZ_KIND_SPHERE:
                return test::bounds::sphere(r, xyz(ds.sphere(std::size_t(i))), ds.sphere(std::size_t(i)).w);
            case LUZ_KIND_TRIANGLE: {
                const LuzTriangle t = ds.triangle(std::size_t(i));
                return test::bounds::triangle(r, xyz(t.p0), xyz(t.p1), xyz(t.p2));
            }
            case LUZ_KIND_CONE: {
                const LuzCone& c = ds.cones[std::size_t(i)];
                return test::bounds::cone(r, xyz(c.base), c.base.w, xyz(c.apex), c.apex.w);
            }
            default:
                return test::bounds::plane(r, xyz(ds.planes[std::size_t(i)].normal),
                                           ds.planes[std::size_t(i)].normal.w);
        }
    }
};

struct Tally {
    std::size_t rays = 0, hits = 0, agree = 0, excused = 0, band = 0, failures = 0;
    double worst_t_ratio = 0, worst_t_rel = 0, worst_b_ratio = 0, worst_normal = 0, worst_normal_ratio = 0;
    std::ostringstream first_failures;
    void fail(const std::string& what) {
        if (++failures <= 8) first_failures << "\n  " << what;
    }
};

int kind_of(ref::Kind k) { return static_cast<int>(k); }

// The reference's normals at the kernels' hit (its own formulas: a cone or sphere point
// re-projected, a triangle's interpolated normal at the kernels' barycentrics).
ref::Hit<double> reference_hit_at(const Scene& scene, const ref::Hit<double>& like, const ref::Ray<double>& ray,
                                  const LuzHit& k) {
    ref::Candidate<double> c{double(k.t), double(k.u), double(k.v)};
    switch (like.kind) {
        case ref::Kind::Sphere: {
            const Sphere& s = scene.spheres[std::size_t(like.index)];
            return ref::sphere_hit(ref::SphereShape<double>{s.centre, s.radius, s.material}, ray, c);
        }
        case ref::Kind::Cone: {
            const Cone& s = scene.cones[std::size_t(like.index)];
            ref::ConeShape<double> shape;
            shape.base = s.base;
            shape.apex = s.apex;
            shape.base_radius = s.base_radius;
            shape.apex_radius = s.apex_radius;
            return ref::cone_hit(shape, ray, c);
        }
        default:
            return like;  // planes and flat triangles: the normal does not depend on the hit
    }
}

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.9g", v);
    return b;
}

double angle(const V3& a, const V3& b) { return std::atan2(glm::length(glm::cross(a, b)), glm::dot(a, b)); }

void compare_closest(const Scene& scene, const DeviceScene& ds, const test::StageRunner& st,
                     const ref::Renderer<double>& rd, const test::TestRay& tr, const LuzHit& k, Tally& tally) {
    ++tally.rays;
    ref::Ray<double> ray;
    ray.origin = tr.o;
    ray.direction = tr.d;
    ray.tmax = tr.tmax;
    const test::bounds::Ray br{tr.o, tr.d, 0.0, tr.tmax};
    const Exactly exactly{ds};
    const std::optional<ref::Hit<double>> r = rd.intersect(ray, 0, 0);
    const int rprim = r ? st.device_prim(kind_of(r->kind), r->index) : -1;
    std::optional<test::bounds::Exact> er, ek;
    if (r) er = exactly(rprim, br);
    if (k.prim >= 0) ek = exactly(k.prim, br);
    if (er && er->in_band) ++tally.band;
    if (r) ++tally.hits;
    std::ostringstream where;
    where.precision(9);
    where << "ray o (" << tr.o.x << ", " << tr.o.y << ", " << tr.o.z << ") d (" << tr.d.x << ", " << tr.d.y << ", "
          << tr.d.z << "): ";
    if (!r && k.prim < 0) {
        ++tally.agree;
        return;
    }
    if (r && k.prim == rprim) {
        ++tally.agree;
        if (!er->hit) {
            if (!er->in_band) tally.fail(where.str() + "both hit a primitive the exact test misses");
            return;
        }
        const double dt = std::fabs(double(k.t) - r->t), bound = er->t_error + 1e-12 * std::fabs(r->t);
        if (!er->in_band && dt > bound)
            tally.fail(where.str() + "t " + num(k.t) + " vs " + num(r->t) + ", error " + num(dt) + " > bound " +
                       num(bound));
        if (!er->in_band) {
            tally.worst_t_ratio = std::max(tally.worst_t_ratio, dt / bound);
            tally.worst_t_rel = std::max(tally.worst_t_rel, dt / std::fabs(r->t));
        }
        if (r->kind == ref::Kind::Triangle && !er->in_band) {
            const double db = std::max(std::fabs(double(k.u) - er->b1), std::fabs(double(k.v) - er->b2));
            const double bb = er->b_error + 1e-12;
            if (db > bb)
                tally.fail(where.str() + "barycentrics " + num(k.u) + ", " + num(k.v) + " vs " + num(er->b1) + ", " +
                           num(er->b2) + ": off by " + num(db) + " > " + num(bb));
            tally.worst_b_ratio = std::max(tally.worst_b_ratio, db / bb);
        }
        if ((r->kind == ref::Kind::Sphere || r->kind == ref::Kind::Cone) && !er->in_band) {
            // The normal's direction moves with the hit point: by |Δt|·|d| over the radius of
            // curvature, at most t's bound over it; the reference's formulas at both records.
            const ref::Hit<double> at_k = reference_hit_at(scene, *r, ray, k);
            const double radius =
                r->kind == ref::Kind::Sphere
                    ? scene.spheres[std::size_t(r->index)].radius
                    : std::max(1e-9, glm::length(r->point - scene.cones[std::size_t(r->index)].base -
                                                 glm::dot(r->point - scene.cones[std::size_t(r->index)].base,
                                                          glm::normalize(scene.cones[std::size_t(r->index)].apex -
                                                                         scene.cones[std::size_t(r->index)].base)) *
                                                     glm::normalize(scene.cones[std::size_t(r->index)].apex -
                                                                    scene.cones[std::size_t(r->index)].base)));
            const double a = angle(at_k.geometric_normal, r->geometric_normal);
            const double ab = 2 * bound * glm::length(tr.d) / radius + 1e-12;
            if (a > ab) tally.fail(where.str() + "normal " + num(a) + " rad off > " + num(ab));
            tally.worst_normal = std::max(tally.worst_normal, a);
            tally.worst_normal_ratio = std::max(tally.worst_normal_ratio, a / ab);
        }
        return;
    }
    // Different answers: excused only within the band of one of the two primitives, or where
    // both exact hits are within their t bounds of each other (a depth tie).
    const bool tie = er && ek && er->hit && ek->hit && std::fabs(er->t - ek->t) <= er->t_error + ek->t_error;
    if ((er && er->in_band) || (ek && ek->in_band) || tie) {
        ++tally.excused;
        return;
    }
    std::ostringstream s;
    s << where.str() << "kernel "
      << (k.prim < 0 ? std::string("miss")
                     : std::to_string(st.scene_prim(k).kind) + ":" + std::to_string(st.scene_prim(k).index))
      << " t " << k.t << ", reference "
      << (r ? std::to_string(kind_of(r->kind)) + ":" + std::to_string(r->index) : std::string("miss"))
      << (r ? " t " + num(r->t) : "")
      << (er ? " (exact: " + std::string(er->hit ? "hit" : "miss") + ", margin " + num(er->margin) + ")" : "")
      << (ek ? " (kernel's prim exact: " + std::string(ek->hit ? "hit t " + num(ek->t) : "miss") + ", margin " +
                   num(ek->margin) + ")"
             : "");
    tally.fail(s.str());
}

class StageCrossCheck : public ::testing::TestWithParam<std::string> {};

TEST_P(StageCrossCheck, ClosestAndAnyHitAgreeOutsideTheBand) {
    const test::StageScene ss = test::make_stage_scene(GetParam());
    const Scene& scene = ss.scene;
    const KernelRenderer kr(test::test_device(), scene, test::stage_settings());
    const test::StageRunner st(kr);
    const ref::Renderer<double> rd(scene);
    const std::uint64_t seed = std::hash<std::string>{}(ss.name);

    std::vector<test::RaySet> sets;
    if (ss.name == "log_scale") {
        sets.push_back(test::log_scale_rays(scene, 100000, seed));
    } else {
        sets.push_back(test::random_rays(scene, 100000, seed));
        if (!scene.spheres.empty() || !scene.meshes.empty()) sets.push_back(test::grazing_rays(scene, 20000, seed + 1));
        if (!scene.meshes.empty()) sets.push_back(test::edge_and_vertex_rays(scene, 20000, seed + 2));
    }
    for (const test::RaySet& set : sets) {
        std::vector<LuzRay> rays;
        for (const test::TestRay& r : set.rays) rays.push_back(r.device());
        const std::vector<LuzHit> hits = st.closest(rays);
        Tally tally;
        for (std::size_t i = 0; i < rays.size(); ++i)
            compare_closest(scene, kr.device_scene(), st, rd, set.rays[i], hits[i], tally);
        EXPECT_EQ(tally.failures, 0u) << ss.name << ", " << set.name << ":" << tally.first_failures.str();
        std::printf(
            "%s / %s: %zu rays, %zu hits, %zu agree, %zu differ within the band (%zu reference hits in the band); "
            "worst t error/bound %.3g (relative %.3g), barycentrics %.3g, normal %.3g rad (%.3g of its bound)\n",
            ss.name.c_str(), set.name.c_str(), tally.rays, tally.hits, tally.agree, tally.excused, tally.band,
            tally.worst_t_ratio, tally.worst_t_rel, tally.worst_b_ratio, tally.worst_normal, tally.worst_normal_ratio);
    }

    // Any hit on segments: the kernels' occlusion against the reference's, excused within the
    // band of the primitive that decides (the first one on the segment, for either engine).
    const test::RaySet seg = test::segments(scene, 50000, seed + 3);
    std::vector<LuzRay> rays;
    for (const test::TestRay& r : seg.rays) rays.push_back(r.device());
    const std::vector<int> occluded = st.any(rays);
    const std::vector<LuzHit> first = st.closest(rays);
    std::size_t disagree = 0, excused = 0, failures = 0, blocked = 0;
    std::ostringstream bad;
    const Exactly exactly{kr.device_scene()};
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const test::TestRay& tr = seg.rays[i];
        ref::Ray<double> ray;
        ray.origin = tr.o;
        ray.direction = tr.d;
        ray.tmax = tr.tmax;
        const bool r = rd.occluded(ray, 0, 0);
        blocked += r;
        if (r == (occluded[i] != 0)) {
            // The closest stage must agree with the any stage on the same segment.
            EXPECT_EQ(first[i].prim >= 0, occluded[i] != 0);
            continue;
        }
        ++disagree;
        const test::bounds::Ray br{tr.o, tr.d, 0.0, tr.tmax};
        bool in_band = false;
        if (first[i].prim >= 0) in_band |= exactly(first[i].prim, br).in_band;
        if (const auto h = rd.intersect(ray, 0, 0))
            in_band |= exactly(st.device_prim(kind_of(h->kind), h->index), br).in_band;
        if (in_band) {
            ++excused;
        } else if (++failures <= 8) {
            bad << "\n  segment o (" << tr.o.x << ", " << tr.o.y << ", " << tr.o.z << ") d (" << tr.d.x << ", "
                << tr.d.y << ", " << tr.d.z << ") tmax " << tr.tmax << ": kernel " << occluded[i] << ", reference "
                << r;
        }
    }
    EXPECT_EQ(failures, 0u) << ss.name << ", any hit:" << bad.str();
    std::printf("%s / any hit: %zu segments, %zu blocked, %zu differ, all within the band: %s\n", ss.name.c_str(),
                rays.size(), blocked, disagree, excused == disagree ? "yes" : "no");
}

INSTANTIATE_TEST_SUITE_P(Scenes, StageCrossCheck, ::testing::ValuesIn(test::stage_scene_names()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

}  // namespace
}  // namespace luz
