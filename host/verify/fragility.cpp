#include "verify/fragility.h"

#include "geom/offset.h"  // kernels/: the kernels' error bounds per kind and their offset rule
#include "scene/features.h"
#include "scene/instances.h"

#include "materials.h"   // reference/: combination(), shadow_filter()
#include "offset.h"      // reference/: where its shadow rays start and stop
#include "shapes.h"      // reference/: vertex_error()
#include "terminator.h"  // reference/: where a smooth triangle's shadow rays start near its terminator
#include "world.h"       // reference/: sample_light()

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <vector>

namespace luz {

const char* cause_name(Cause c) {
    switch (c) {
        case Cause::None:
            return "none";
        case Cause::Edge:
            return "silhouette/edge";
        case Cause::Texture:
            return "checker edge";
        case Cause::Terminator:
            return "terminator";
        case Cause::ShadowEdge:
            return "shadow edge";
        case Cause::ShadowEnd:
            return "shadow-ray end";
        case Cause::Tir:
            return "TIR boundary";
        case Cause::Cutoff:
            return "cut-off";
        case Cause::IllConditioned:
            return "ill-conditioned hit";
    }
    return "?";
}

namespace {

using V3 = glm::dvec3;
using RefRay = ref::Ray<double>;
using RefHit = ref::Hit<double>;

constexpr double u = 1.0 / 16777216.0;  // 2^-24, the float unit roundoff
constexpr double gamma(int n) { return n * u / (1 - n * u); }
// The γ bounds assume every rounding goes the worst way, which covers the first-order model's
// neglected second-order terms many times over; √2 (below) is geometry, not slack.
constexpr double kSafety = 1.0;

double max_abs(const V3& v) { return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}); }

// Two unit vectors across direction d.
void across(const V3& d, V3& a, V3& b) {
    const V3 helper = std::fabs(d.x) < 0.9 ? V3(1, 0, 0) : V3(0, 1, 0);
    a = glm::normalize(glm::cross(d, helper));
    b = glm::cross(d, a);
}

float3 f3(const V3& v) { return make_float3(float(v.x), float(v.y), float(v.z)); }
V3 v3(float3 v) { return V3(v.x, v.y, v.z); }

// The kernels' camera direction against the reference's (test_stages.cpp derives and checks it).
constexpr double kCameraAlpha = gamma(12);

// The least lift a float engine must give a spawned ray: the bound on its hit point's rounding
// (pbrt-v4 §6.8.6: γ(7) of the magnitudes for a triangle; γ(8) here, per coordinate).
double necessary_offset(double magnitude) { return std::sqrt(3.0) * gamma(8) * magnitude; }

struct Error {
    double eps = 0;    // position
    double alpha = 0;  // direction (radians)
};

}  // namespace

struct FragilityProbe::Impl {
    Scene scene;
    ref::Renderer<double> ref;
    std::vector<ref::LightPoint<double>> lights;
    // The kernels' bound on this hit's point, from kernels/geom/offset.h itself (what
    // kernels/stages/surface.h computes per kind, on the float scene): spheres computed in
    // double where the scene's features ask for it (sphere_fp64) and in float otherwise.
    V3 kernel_error(const RefHit& hit) const {
        const std::size_t i = static_cast<std::size_t>(hit.index);
        switch (hit.kind) {
            case ref::Kind::Sphere: {
                const float r = float(scene.spheres[i].radius);
                const float3 p = f3(hit.point), n = f3(hit.geometric_normal);
                return v3(sphere_fp64 ? ::sphere_fp64_point_error(p, n, r) : ::sphere_point_error(p, n, r));
            }
            case ref::Kind::Triangle: {  // the point's own bound: the kernels' spawned rays skip the triangle they
                                         // leave
                if (triangle_fp64) return ray_point_error(hit);
                const float b1 = float(hit.u), b2 = float(hit.v);
                return v3(::triangle_own_point_error(f3(tris[i].p[0]), f3(tris[i].p[1]), f3(tris[i].p[2]),
                                                     1.0f - b1 - b2, b1, b2));
            }
            case ref::Kind::Cone: {
                const Cone& c = scene.cones[i];
                return v3(::cone_point_error(f3(c.base), f3(c.apex), float(c.base_radius), float(c.apex_radius)));
            }
            case ref::Kind::Plane:
                return v3(::plane_point_error(f3(hit.point)));
        }
        return V3(gamma(8) * max_abs(hit.point));
    }
    // How far the kernels' spawned origin at p lies from it (geom/offset.h: the error box
    // projected onto the normal, then one more ulp per coordinate).
    double kernel_offset(const RefHit& hit, const V3& p) const {
        const V3 e = kernel_error(hit), n = hit.geometric_normal;
        const double d = offset_distance<double>(n.x, n.y, n.z, e.x, e.y, e.z);
        return d + std::sqrt(3.0) * 2 * u * (max_abs(p) + d);
    }
    bool sphere_fp64 = false;
    double sphere_scale() const { return sphere_fp64 ? 0x1p-29 : 1.0; }
    // Triangles the kernels test in double (LUZ_TRIANGLE_FP64) take their point along the ray,
    // o + t·d (stages/surface.h), within triangle_ray_point_error's γ(4)·(|o| + |t·d|): here
    // |o| <= |p| + t·|d| with a unit direction, so γ(4)·(|p| + 2t) per coordinate.
    bool triangle_fp64 = false;
    double triangle_scale() const { return triangle_fp64 ? 0x1p-29 : 1.0; }
    V3 ray_point_error(const RefHit& hit) const { return V3(gamma(4) * (max_abs(hit.point) + 2 * hit.t)); }
    // The rounding of a triangle hit's point from its barycentrics, the largest coordinate's.
    double barycentric_error(const RefHit& hit) const {
        if (hit.kind != ref::Kind::Triangle) return 0;
        if (triangle_fp64) return ray_point_error(hit).x;
        const Tri& t = tris[static_cast<std::size_t>(hit.index)];
        const V3 s = glm::abs((1 - hit.u - hit.v) * t.p[0]) + glm::abs(hit.u * t.p[1]) + glm::abs(hit.v * t.p[2]);
        return gamma(8) * max_abs(s);
    }

    struct Tri {
        V3 p[3];
        V3 n[3];
        bool normals = false;
        double curvature = 0, min_edge = 1;
    };
    std::vector<Tri> tris;
    double scene_magnitude = 1;
    mutable int depth_limit = 1 << 30;  // the probe's own, below the scene's max_depth

    ProbeOptions options;

    // The probe reads world triangles: instances flattened (scene/instances.h).
    Impl(const Scene& original, ProbeOptions o) : scene(flattened(original)), ref(scene), options(o) {
        const Scene& s = scene;
        const SceneFeatures features = analyse_features(s);
        sphere_fp64 = o.kernel_sphere_fp64 && features.sphere_fp64;
        triangle_fp64 = o.kernel_sphere_fp64 && features.triangle_fp64;
        for (const Light& l : s.lights)
            for (const auto& p : ref::sample_light<double>(l)) lights.push_back(p);
        for (const Mesh& m : s.meshes)
            for (std::size_t i = 0; i < m.triangles.size(); ++i) {
                Tri t;
                for (int k = 0; k < 3; ++k) t.p[k] = m.positions[static_cast<std::size_t>(m.triangles[i][k])];
                t.normals = !m.triangle_normals.empty() && m.triangle_normals[i][0] >= 0;
                double min_edge = std::numeric_limits<double>::infinity(), curvature = 0;
                for (int a = 0; a < 3; ++a) {
                    const int b = (a + 1) % 3;
                    const double e = glm::length(t.p[a] - t.p[b]);
                    min_edge = std::min(min_edge, e);
                    if (t.normals) {
                        t.n[a] = m.normals[static_cast<std::size_t>(m.triangle_normals[i][a])];
                        t.n[b] = m.normals[static_cast<std::size_t>(m.triangle_normals[i][b])];
                        curvature = std::max(curvature, glm::length(t.n[a] - t.n[b]) / e);
                    }
                }
                t.min_edge = min_edge;
                t.curvature = curvature;
                tris.push_back(t);
                // (Triangles computed in double enter 2^-29 as large, as the spheres below.)
                for (const V3& p : t.p) scene_magnitude = std::max(scene_magnitude, triangle_scale() * max_abs(p));
            }
        // Spheres the kernels compute in double (sphere_fp64) round at 2^-53, not 2^-24: their
        // magnitude enters the float model 2^-29 as large (a ground of radius 1e6 would otherwise
        // make every ray near its horizon "fragile" by γ(16)·2e6 = 2 units).
        for (const Sphere& sp : s.spheres)
            scene_magnitude = std::max(scene_magnitude, sphere_scale() * (max_abs(sp.centre) + sp.radius));
        for (const Cone& c : s.cones)
            scene_magnitude = std::max(
                scene_magnitude, std::max(max_abs(c.base), max_abs(c.apex)) + std::max(c.base_radius, c.apex_radius));
        for (const Plane& p : s.planes) scene_magnitude = std::max(scene_magnitude, max_abs(p.point));
    }

    int checker_parity(const RefHit& h) const {
        const Material& m = scene.materials[static_cast<std::size_t>(h.material)];
        if (m.texture < 0) return 0;
        const Texture& t = scene.textures[static_cast<std::size_t>(m.texture)];
        if (t.kind != TextureKind::Checker) return 0;
        return static_cast<int>((static_cast<long long>(std::floor(h.uv.x * t.scale)) +
                                 static_cast<long long>(std::floor(h.uv.y * t.scale))) &
                                1);
    }

    // Whether a perturbed ray's hit is the same outcome as the base ray's: the same primitive
    // (and checker square), or a neighbouring triangle of the same surface — same material, the
    // same distance and a normal that continues across the edge (the shading is continuous
    // there, so which of the two the kernels pick does not matter).
    Cause differs(const std::optional<RefHit>& a, const std::optional<RefHit>& b) const {
        if (!a || !b) return a.has_value() == b.has_value() ? Cause::None : Cause::Edge;
        if (a->kind == b->kind && a->index == b->index)
            return checker_parity(*a) == checker_parity(*b) ? Cause::None : Cause::Texture;
        if (a->kind != ref::Kind::Triangle || b->kind != ref::Kind::Triangle || a->material != b->material)
            return Cause::Edge;
        if (std::fabs(a->t - b->t) > 1e-3 * a->t) return Cause::Edge;
        const Material& m = scene.materials[static_cast<std::size_t>(a->material)];
        const V3 na = m.shading == MeshShading::Flat ? a->geometric_normal : a->shading_normal;
        const V3 nb = m.shading == MeshShading::Flat ? b->geometric_normal : b->shading_normal;
        if (glm::length(na - nb) > 1e-3) return Cause::Edge;
        return checker_parity(*a) == checker_parity(*b) ? Cause::None : Cause::Texture;
    }

    // Where a spawned ray left its surface: its point (before the offset), the point's rounding
    // bound and the geometric normal. Perturbed spawned rays must leave the same surface: their
    // origins move along it (and are offset off it as the reference offsets), never through it.
    struct Spawn {
        V3 point, error, normal;
    };

    // The four rays within (eps, alpha) of `ray` that cross any boundary that close: moved by
    // ±√2·eps along two axes across the ray (along the surface for a spawned ray) with the
    // direction turned by ±√2·alpha the same way.
    std::vector<RefRay> perturbed(const RefRay& ray, const std::optional<Spawn>& from, double eps, double alpha) const {
        V3 a, b;
        across(ray.direction, a, b);
        V3 ta = a, tb = b;
        if (from) across(from->normal, ta, tb);
        std::vector<RefRay> out;
        const double s = std::sqrt(2.0) * kSafety;
        const V3 dirs[4] = {a, -a, b, -b}, moves[4] = {ta, -ta, tb, -tb};
        for (int i = 0; i < 4; ++i) {
            RefRay r = ray;
            r.direction = glm::normalize(ray.direction + s * alpha * dirs[i]);
            r.origin =
                from ? ref::offset_origin(from->point + s * eps * moves[i], from->error, from->normal, r.direction)
                     : ray.origin + s * eps * moves[i];
            out.push_back(r);
        }
        return out;
    }

    double size_of(const RefHit& h, double* curvature) const {
        const auto i = static_cast<std::size_t>(h.index);
        switch (h.kind) {
            case ref::Kind::Sphere:
                *curvature = 1.0 / scene.spheres[i].radius;
                return scene.spheres[i].radius;
            case ref::Kind::Triangle: {
                const Material& m = scene.materials[static_cast<std::size_t>(h.material)];
                *curvature = m.shading == MeshShading::Flat ? 0.0 : tris[i].curvature;
                return tris[i].min_edge;
            }
            case ref::Kind::Cone: {
                const Cone& c = scene.cones[i];
                const double r =
                    std::max(std::min(c.base_radius, c.apex_radius), 1e-3 * std::max(c.base_radius, c.apex_radius));
                *curvature = 1.0 / r;
                return r;
            }
            case ref::Kind::Plane:
                *curvature = 0;
                return 1e30;
        }
        return 1;
    }

    // The shadow ray from surface point p (rounding bound `error`, geometric normal ng) towards
    // light point lp. The kernels' ray starts within eps_t of p along the surface and up to their
    // offset off it along the normal (never below it: both engines offset to the light's side),
    // so the perturbed rays start at p moved along two tangents by the bound, and at p lifted by
    // the kernels' offset, each then offset as the reference offsets it.
    //
    // `smooth`: p is on a smooth triangle, whose shadow rays near the terminator start from the
    // smooth surface (reference/terminator.h, as both engines do): every perturbed start is moved
    // the same way; the kernels' origin is then offset above the facet by their bound doubled
    // (kernels/geom/terminator.h), and where the lift is within its float error of lying in the
    // facet's plane, the kernels may take it or not: both starts are tried.
    struct Smooth {
        V3 towards, ng, n;  // P* − P, and the geometric and shading normals on the viewer's side
        double error;       // the float rounding of <P* − P, ng>
    };
    Verdict shadow(const V3& p, const V3& error, const V3& ng, const ref::LightPoint<double>& lp, double eps_t,
                   double lift, int px, int py, int depth, const Smooth* smooth = nullptr) const {
        ref::RayCounts scratch;
        auto plain_origin = [&](const V3& q) {
            const V3 l = lp.at_infinity ? lp.position : glm::normalize(lp.position - q);
            return ref::offset_origin(q, error, ng, l);
        };
        bool lifted = false;
        auto origin_at = [&](const V3& q) {
            const V3 l = lp.at_infinity ? lp.position : glm::normalize(lp.position - q);
            V3 o;
            if (smooth && ref::smooth_shadow_origin(q, error, smooth->ng, smooth->n, smooth->towards, l, &o)) {
                lifted = true;
                return o;
            }
            return ref::offset_origin(q, error, ng, l);
        };
        const V3 origin = origin_at(p);
        const bool lifted_at_p = lifted;
        const Color base = ref.shadow_transmission(origin, lp.position, lp.at_infinity, px, py, &scratch);
        V3 a, b;
        across(ng, a, b);
        const double s = std::sqrt(2.0) * kSafety * eps_t;
        const V3 to_light = lp.at_infinity ? lp.position : lp.position - p;
        const V3 up = lifted_at_p ? smooth->ng : glm::dot(to_light, ng) >= 0 ? ng : -ng;
        const double off = lifted_at_p ? 2 * lift + std::sqrt(3.0) * gamma(2) * max_abs(p + smooth->towards) : lift;
        std::vector<V3> starts = {p + s * a, p - s * a, p + s * b, p - s * b, p + kSafety * off * up};
        if (smooth && std::fabs(glm::dot(smooth->towards, smooth->ng)) <= kSafety * smooth->error) {
            const Color t = ref.shadow_transmission(plain_origin(p), lp.position, lp.at_infinity, px, py, &scratch);
            if (t != base)
                return {Cause::ShadowEdge, depth,
                        "a smooth triangle's terminator lift within its error of the facet's plane"};
        }
        for (const V3& q : starts) {
            const Color t = ref.shadow_transmission(origin_at(q), lp.position, lp.at_infinity, px, py, &scratch);
            if (t != base) {
                char buf[160];
                std::snprintf(
                    buf, sizeof buf,
                    "shadow ray towards (%.6g, %.6g, %.6g) changes within %.3g along the surface, %.3g off it",
                    lp.position.x, lp.position.y, lp.position.z, s, kSafety * lift);
                return {Cause::ShadowEdge, depth, buf};
            }
        }
        if (!lp.at_infinity) {
            // The kernels stop 1e-4 of the distance short of the light (LUZ_SHADOW_END), the
            // reference a few ulps short: an occluder in between is seen by one of them only.
            const double d = glm::length(lp.position - origin);
            RefRay r;
            r.origin = origin;
            r.direction = (lp.position - origin) / d;
            r.tmin = d * (1.0 - 2e-4);
            r.tmax = ref::shadow_ray_end(d, origin, lp.position);
            if (r.tmin < r.tmax && ref.intersect(r, px, py))
                return {Cause::ShadowEnd, depth, "an occluder within 1e-4 of the distance to the light"};
        }
        return {};
    }

    Verdict lighting(const RefRay& ray, const RefHit& hit, const Error& e, double eps_p, double alpha_n,
                     double magnitude, int px, int py, int depth) const {
        const Material& m = scene.materials[static_cast<std::size_t>(hit.material)];
        const double side = glm::dot(ray.direction, hit.geometric_normal) > 0 ? -1.0 : 1.0;
        const bool triangle = hit.kind == ref::Kind::Triangle;
        const Tri* tri = triangle ? &tris[static_cast<std::size_t>(hit.index)] : nullptr;
        const bool gouraud = tri && tri->normals && m.shading == MeshShading::Gouraud;
        const bool interpolated = tri && tri->normals && m.shading == MeshShading::Phong;
        (void)e;
        // Phong triangles' shadow rays near the terminator start from the smooth surface
        // (reference/terminator.h), in both engines.
        std::optional<Smooth> smooth;
        if (interpolated) {
            const V3 normals[3] = {side * tri->n[0], side * tri->n[1], side * tri->n[2]};
            const double w[3] = {1 - hit.u - hit.v, hit.u, hit.v};
            double m = 0;
            for (const V3& q : tri->p) m = std::max(m, max_abs(q));
            // The kernels' lift rounds within γ(8) of the vertices' largest coordinate per
            // coordinate (kernels/geom/terminator.h), its dot product with ng once more.
            smooth = Smooth{ref::smooth_surface_offset(hit.point, tri->p, normals, w), side * hit.geometric_normal,
                            side * hit.shading_normal, std::sqrt(3.0) * gamma(10) * m};
        }
        auto at_point = [&](const V3& p, const V3& n, const V3& error, double eps_point, double alpha_normal,
                            double mag) -> Verdict {
            for (const auto& lp : lights) {
                V3 l = lp.position;
                double d = std::numeric_limits<double>::infinity();
                if (!lp.at_infinity) {
                    d = glm::length(lp.position - p);
                    if (!(d > 0)) continue;
                    l = (lp.position - p) / d;
                }
                const double ndotl = glm::dot(n, l);
                const double tol = kSafety * (alpha_normal + (std::isinf(d) ? 0.0 : eps_point / d) + gamma(8));
                if (std::fabs(ndotl) <= tol) {
                    char buf[96];
                    std::snprintf(buf, sizeof buf, "<N,L> = %.3g within %.3g", ndotl, tol);
                    return {Cause::Terminator, depth, buf};
                }
                if (!(ndotl > 0)) continue;
                const double eps_t = eps_point + gamma(2) * (mag + (lp.at_infinity ? 0.0 : max_abs(lp.position)));
                const double lift = options.explain_kernel_offset ? kernel_offset(hit, p) : necessary_offset(mag);
                const Verdict v =
                    shadow(p, error, hit.geometric_normal, lp, eps_t, lift, px, py, depth, smooth ? &*smooth : nullptr);
                if (v.fragile()) return v;
            }
            return {};
        };
        if (gouraud) {
            for (int k = 0; k < 3; ++k) {
                const Verdict v =
                    at_point(tri->p[k], side * tri->n[k], ref::vertex_error(tri->p[k]), 0.0, gamma(4), magnitude);
                if (v.fragile()) return v;
            }
            return {};
        }
        const V3 n = side * (interpolated ? hit.shading_normal : hit.geometric_normal);
        return at_point(hit.point, n, hit.error, eps_p, alpha_n, magnitude);
    }

    // The kernels' cone test solves NFF's double-cone quadratic qa·t² + 2qb·t + qc = 0 in float
    // (kernels/geom/cone.h). Its coefficients carry rounding errors δqa, δqb, δqc (γ(16) of the
    // magnitudes of their terms, bounded generously), and a root moves by
    //   δt <= (δqa·t² + 2δqb·|t| + δqc) / (2·sqrt(disc)),  and never more than sqrt(N/|qa|),
    // the derivative of the quadratic at its root being 2·sqrt(disc). Near a pointed apex the
    // two roots (one per nappe) nearly coincide, disc → 0, and δt grows far beyond γ(n)·t.
    // The hit is ill-conditioned where the reference's local colour changes visibly for hits
    // moved by ±δt along the ray (re-projected onto the surface, as both engines do).
    Verdict cone_conditioning(const RefRay& ray, const RefHit& hit, const Color& weight, int px, int py,
                              int depth) const {
        const Cone& c = scene.cones[static_cast<std::size_t>(hit.index)];
        const V3 h = c.apex - c.base;
        const double height = glm::length(h);
        const V3 axis = h / height;
        const double k = (c.apex_radius - c.base_radius) / height;
        const V3 w = ray.origin - c.base;
        const double wa = glm::dot(w, axis), da = glm::dot(ray.direction, axis);
        const V3 wp = w - wa * axis, dp = ray.direction - da * axis;
        const double rw = c.base_radius + k * wa;
        const double qa = glm::dot(dp, dp) - k * k * da * da;
        const double qb = glm::dot(wp, dp) - k * rw * da;
        const double qc = glm::dot(wp, wp) - rw * rw;
        const double disc = std::max(qb * qb - qa * qc, 0.0);
        const double dqa = gamma(16) * (glm::dot(dp, dp) + k * k * da * da);
        const double dqb = gamma(16) * (glm::length(wp) * glm::length(dp) + std::fabs(k * rw * da) + glm::length(w));
        const double dqc = gamma(16) * (glm::dot(w, w) + rw * rw);
        const double n = dqa * hit.t * hit.t + 2 * dqb * std::fabs(hit.t) + dqc;
        double dt = std::sqrt(n / std::max(std::fabs(qa), 1e-300));
        if (disc > 0) dt = std::min(dt, n / (2 * std::sqrt(disc)));
        ref::ConeShape<double> shape;
        shape.base = c.base;
        shape.apex = c.apex;
        shape.base_radius = c.base_radius;
        shape.apex_radius = c.apex_radius;
        shape.material = c.material;
        const Color base = ref.shade_local(ray, hit, px, py, nullptr);
        const double w_max = std::max({weight.r, weight.g, weight.b});
        for (const double t : {hit.t - dt, hit.t + dt}) {
            if (!(t > 0)) continue;
            ref::Hit<double> moved = ref::cone_hit(shape, ray, ref::Candidate<double>{t});
            moved.index = hit.index;
            const Color other = ref.shade_local(ray, moved, px, py, nullptr);
            const double change = w_max * std::max({std::fabs(other.r - base.r), std::fabs(other.g - base.g),
                                                    std::fabs(other.b - base.b)});
            if (change > 1e-3) {
                char buf[128];
                std::snprintf(buf, sizeof buf, "cone hit t = %.9g moves by up to %.3g (disc %.3g): colour by %.3g",
                              hit.t, dt, disc, change);
                return {Cause::IllConditioned, depth, buf};
            }
        }
        return {};
    }

    // The hit base, against the hits of rays perturbed within the error e carries (or of the
    // spawned ray's error box, from): a verdict when any of them meets another surface or misses.
    Verdict hit_changes(const RefRay& ray, const std::optional<Spawn>& from, const std::optional<RefHit>& base,
                        const Error& e, int depth, int px, int py) const {
        // The intersection tests' own rounding, as a distance across the ray: γ(16) of the distance
        // travelled (a sphere's γ(16)|o − c| + γ(4)r, a triangle's γ(5..8) of its vertices moved
        // to the ray origin, docs/crosscheck.md) plus the float rounding of the scene (u|p|, 2×).
        const double travelled = base ? base->t : max_abs(ray.origin) + scene_magnitude;
        const double eps = e.eps + gamma(16) * travelled + gamma(2) * (base ? max_abs(base->point) : scene_magnitude);
        for (const RefRay& r : perturbed(ray, from, eps, e.alpha)) {
            const std::optional<RefHit> h = ref.intersect(r, px, py);
            if (const Cause c = differs(base, h); c != Cause::None) {
                char buf[160];
                std::snprintf(
                    buf, sizeof buf, "hit changes within (%.3g, %.3g rad): %s -> %s", eps, e.alpha,
                    base ? (std::to_string(int(base->kind)) + ":" + std::to_string(base->index)).c_str() : "miss",
                    h ? (std::to_string(int(h->kind)) + ":" + std::to_string(h->index)).c_str() : "miss");
                return {c, depth, buf};
            }
        }
        return {};
    }

    // How far the hit point and its normal may be from the kernels' (position, radians), and the
    // magnitude the kernels offset spawned rays by.
    struct HitBounds {
        double eps_p, alpha_n, magnitude;
    };
    HitBounds hit_bounds(const RefRay& ray, const RefHit& hit, const Error& e) const {
        const double cos_theta = std::fabs(glm::dot(hit.geometric_normal, ray.direction));
        // The magnitude the kernels offset spawned rays by (surface_at's `mag`: the primitive's
        // coordinates; a sphere's |c| + r), and that the normal's rounding is relative to.
        const double hit_magnitude =
            max_abs(hit.point) + (hit.kind == ref::Kind::Sphere
                                      ? sphere_scale() * scene.spheres[static_cast<std::size_t>(hit.index)].radius
                                      : 0.0);

        // A triangle's point comes from its barycentrics (stages/surface.h), whose rounding is
        // relative to the vertices, not to the point: γ(8)·Σ|b_i·p_i| (pbrt-v4 §6.8.5's γ(7)),
        // 5e-6 along SPD balls' floor (vertices at ±12) where γ(2)·|p| is 1e-7 (a shadow ray
        // grazing a sphere of radius 0.006 at corner (29, 449) of balls_s4 flips within it).
        const double eps_p = (e.eps + e.alpha * hit.t) / std::max(cos_theta, 1e-12) + gamma(16) * hit.t +
                             gamma(2) * max_abs(hit.point) + barycentric_error(hit);
        double curvature = 0;
        const double size = size_of(hit, &curvature);
        const double alpha_n = curvature * eps_p + gamma(8) * hit_magnitude / size;
        return {eps_p, alpha_n, hit_magnitude};
    }

    // Snell's law at the hit, for the transmitted ray's direction error: eta, and the cosines of
    // the incident and refracted directions (eta = cos_r = 1 where the material does not refract).
    struct Refraction {
        double eta = 1, cos_i = 0, cos_r = 1;
    };
    // A verdict when the radicand is within its rounding of 0 (total internal reflection may or
    // may not happen in the kernels); else the refraction into r.
    Verdict refraction(const RefRay& ray, const RefHit& hit, const Material& m, const ref::Combination& comb,
                       const Error& e, double alpha_n, int depth, Refraction& r) const {
        const bool back = glm::dot(ray.direction, hit.geometric_normal) > 0;
        const bool flat = hit.kind == ref::Kind::Triangle && m.shading == MeshShading::Flat;
        V3 n = flat ? hit.geometric_normal : hit.shading_normal;
        if (back) n = -n;
        r.cos_i = -glm::dot(n, ray.direction);
        if (comb.refracts && ref::any_positive(comb.transmitted)) {
            r.eta = back ? m.ior / m.ior_outside : m.ior_outside / m.ior;
            const double k = 1 - r.eta * r.eta * (1 - r.cos_i * r.cos_i);
            const double tol = kSafety * (2 * r.eta * r.eta * std::fabs(r.cos_i) * (e.alpha + alpha_n) + gamma(8));
            if (std::fabs(k) <= tol) {
                char buf[96];
                std::snprintf(buf, sizeof buf, "TIR radicand %.3g within %.3g", k, tol);
                return {Cause::Tir, depth, buf};
            }
            r.cos_r = std::sqrt(std::max(k, 0.0));
        }
        return {};
    }

    // The transmitted ray's direction error: straight on, or through Snell's law's derivatives.
    static double transmitted_alpha(const Refraction& r, bool refracts, double alpha, double alpha_n) {
        if (!refracts) return alpha;
        return r.eta * alpha + std::fabs(r.eta * r.cos_i - r.cos_r) * alpha_n +
               (r.eta + r.eta * r.eta * std::fabs(r.cos_i) / std::max(r.cos_r, 1e-12)) * (alpha_n + alpha);
    }

    // A child ray walked on, unless it is past the depth limits or its weight is cut off (a
    // verdict when the weight is within its rounding of the cut-off).
    Verdict follow(const std::optional<ref::SecondaryRay<double>>& child, const RefHit& hit, const Color& weight,
                   const Error& child_error, int depth, int px, int py) const {
        if (!child) return {};
        const Color acc = weight * child->weight;
        if (depth + 1 > scene.max_depth || depth + 1 > depth_limit || !ref::any_positive(acc)) return {};
        const double w = std::max({acc.r, acc.g, acc.b});
        if (scene.cutoff > 0) {
            if (std::fabs(w - scene.cutoff) <= gamma(16) * w) return {Cause::Cutoff, depth, "weight at the cut-off"};
            if (w < scene.cutoff) return {};
        }
        return walk(child->ray, Spawn{hit.point, hit.error, hit.geometric_normal}, depth + 1, acc, child_error, px, py);
    }

    Verdict walk(const RefRay& ray, const std::optional<Spawn>& from, int depth, const Color& weight, const Error& e,
                 int px, int py) const {
        const std::optional<RefHit> base = ref.intersect(ray, px, py);
        if (Verdict v = hit_changes(ray, from, base, e, depth, px, py); v.fragile()) return v;
        if (!base) return {};
        const RefHit& hit = *base;
        const HitBounds b = hit_bounds(ray, hit, e);

        if (Verdict v = lighting(ray, hit, e, b.eps_p, b.alpha_n, b.magnitude, px, py, depth); v.fragile()) return v;
        if (hit.kind == ref::Kind::Cone)
            if (Verdict v = cone_conditioning(ray, hit, weight, px, py, depth); v.fragile()) return v;

        const Material& m = scene.materials[static_cast<std::size_t>(hit.material)];
        const ref::Combination comb = ref::combination(m);
        Refraction snell;
        if (Verdict v = refraction(ray, hit, m, comb, e, b.alpha_n, depth, snell); v.fragile()) return v;

        const ref::Children<double> kids = ref.children(ray, hit);
        const double eps_child =
            b.eps_p + (options.explain_kernel_offset ? kernel_offset(hit, hit.point) : necessary_offset(b.magnitude));
        if (Verdict v = follow(kids.mirror, hit, weight, Error{eps_child, e.alpha + 2 * b.alpha_n}, depth, px, py);
            v.fragile())
            return v;
        return follow(kids.transmitted, hit, weight,
                      Error{eps_child, transmitted_alpha(snell, comb.refracts, e.alpha, b.alpha_n)}, depth, px, py);
    }
};

FragilityProbe::FragilityProbe(const Scene& scene, ProbeOptions options)
    : impl_(std::make_unique<Impl>(scene, options)) {}
FragilityProbe::~FragilityProbe() = default;

const ref::Renderer<double>& FragilityProbe::reference() const { return impl_->ref; }

Verdict FragilityProbe::sample(double sx, double sy, int px, int py, int max_depth) const {
    const RefRay eye = impl_->ref.camera_ray(sx, sy);
    impl_->depth_limit = max_depth;
    return impl_->walk(eye, std::nullopt, 1, Color(1.0), Error{u * max_abs(impl_->scene.camera.eye), kCameraAlpha}, px,
                       py);
}

Verdict FragilityProbe::work_item(int x, int y) const {
    const Camera& c = impl_->scene.camera;
    switch (c.sampling) {
        case PixelSampling::Centre:
            return sample(x + 0.5, y + 0.5, x, y);
        case PixelSampling::SpdCorners:
            return sample(x, y, x, y);
        case PixelSampling::Stratified: {
            const int n = c.samples_per_axis;
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i)
                    if (Verdict v = sample(x + (i + 0.5) / n, y + (j + 0.5) / n, x, y); v.fragile()) return v;
            return {};
        }
    }
    return {};
}

Verdict FragilityProbe::pixel(int x, int y) const {
    if (impl_->scene.camera.sampling != PixelSampling::SpdCorners) return work_item(x, y);
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i)
            if (Verdict v = sample(x + i, y + j, x + i, y + j); v.fragile()) return v;
    return {};
}

}  // namespace luz
