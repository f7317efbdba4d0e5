// The kernels' pure geometric and shading functions, compiled as C++ on the host (through
// kernels/shared/host_vector.h) and checked against exact or double-precision answers.
#include "geom/cone.h"
#include "geom/offset.h"
#include "geom/plane.h"
#include "geom/sphere4.h"
#include "geom/triangle4.h"
#include "shade/directions.h"
#include "shade/lighting.h"
#include "shade/sampling.h"
#include "shade/texture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

float3 f3(double x, double y, double z) { return make_float3(float(x), float(y), float(z)); }
float lane(const float4& v, int i) { return (&v.x)[i]; }
void set_lane(float4& v, int i, float x) { (&v.x)[i] = x; }

// One sphere through the 4-wide test, in lane `at` of an otherwise unused block.
bool sphere_intersect(float4 s, float3 o, float3 d, float a, float inv_a, float tmin, float tmax, float* t,
                      int at = 0) {
    float4 c[4] = {make_float4_s(9), make_float4_s(9), make_float4_s(9), make_float4_s(1)};
    set_lane(c[0], at, s.x);
    set_lane(c[1], at, s.y);
    set_lane(c[2], at, s.z);
    set_lane(c[3], at, s.w);
    float4 t4;
    const int bits = sphere4_intersect(c[0], c[1], c[2], c[3], o, d, a, inv_a, tmin, tmax, at + 1, &t4);
    if (!(bits & (1 << at))) return false;
    *t = lane(t4, at);
    return true;
}

// One triangle through the 4-wide test, in lane `at`.
bool triangle_intersect(float3 o, float3 d, float3 p0, float3 p1, float3 p2, float tmin, float tmax, float* t,
                        float* b1, float* b2, int at = 0) {
    float4 v0[3], v1[3], v2[3];
    for (int k = 0; k < 3; ++k) {
        v0[k] = v1[k] = v2[k] = make_float4_s(0);
        set_lane(v0[k], at, (&p0.x)[k]);
        set_lane(v1[k], at, (&p1.x)[k]);
        set_lane(v2[k], at, (&p2.x)[k]);
    }
    const TriangleRay4 r = triangle4_ray_setup(o, d);
    float4 t4, u4, w4;
    const int bits = triangle4_intersect(&r, v0, v1, v2, tmin, tmax, at + 1, &t4, &u4, &w4);
    if (!(bits & (1 << at))) return false;
    *t = lane(t4, at);
    *b1 = lane(u4, at);
    *b2 = lane(w4, at);
    return true;
}

// ---- spheres --------------------------------------------------------------------------------

TEST(KernelSphere, HitsFromOutsideAndInside) {
    const float4 s = make_float4(0, 0, 0, 1);
    float t = 0;
    ASSERT_TRUE(sphere_intersect(s, f3(0, 0, -5), f3(0, 0, 1), 1.0f, 1.0f, 0.0f, INFINITY, &t));
    EXPECT_FLOAT_EQ(t, 4.0f);
    ASSERT_TRUE(sphere_intersect(s, f3(0, 0, 0), f3(0, 0, 1), 1.0f, 1.0f, 0.0f, INFINITY, &t));
    EXPECT_FLOAT_EQ(t, 1.0f);
    EXPECT_FALSE(sphere_intersect(s, f3(0, 2, -5), f3(0, 0, 1), 1.0f, 1.0f, 0.0f, INFINITY, &t));
    EXPECT_FALSE(sphere_intersect(s, f3(0, 0, -5), f3(0, 0, 1), 1.0f, 1.0f, 0.0f, 3.5f, &t)) << "tmax bounds the hit";
}

// Double-precision root of the same float inputs, for the error bound.
double nearest_root(double cx, double cy, double cz, double r, double ox, double oy, double oz, double dx, double dy,
                    double dz) {
    const double fx = ox - cx, fy = oy - cy, fz = oz - cz;
    const double a = dx * dx + dy * dy + dz * dz, b = fx * dx + fy * dy + fz * dz;
    const double c = fx * fx + fy * fy + fz * fz - r * r;
    const double disc = b * b - a * c;
    const double q = -(b + std::copysign(std::sqrt(disc), b));
    return std::min(c / q, q / a);
}

struct SphereCase {
    double radius, distance;
};
class KernelSphereScale : public ::testing::TestWithParam<SphereCase> {};

TEST_P(KernelSphereScale, StableQuadraticKeepsTRelativeErrorNearEpsilon) {
    // Rays over the whole disc of the sphere, grazing ones included: t within 32 float ulps of
    // the double answer for the same float inputs (the plain formula loses ~1e-3 here).
    const auto [radius, distance] = GetParam();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const float4 s = make_float4(0, 0, 0, float(radius));
    int hits = 0;
    for (int i = 0; i < 2000; ++i) {
        const double x = u(rng) * radius, y = u(rng) * radius;
        if (x * x + y * y > radius * radius * 0.999999) continue;
        const float3 o = f3(x, y, -distance);
        const float3 d = f3(0, 0, 1);
        float t = 0;
        ASSERT_TRUE(sphere_intersect(s, o, d, 1.0f, 1.0f, 0.0f, INFINITY, &t)) << "x=" << x << " y=" << y;
        const double ref = nearest_root(0, 0, 0, s.w, o.x, o.y, o.z, 0, 0, 1);
        EXPECT_NEAR(t, ref, 32.0 * 1.19e-7 * ref) << "x=" << x << " y=" << y;
        ++hits;
    }
    EXPECT_GT(hits, 1000);
}

INSTANTIATE_TEST_SUITE_P(Scales, KernelSphereScale,
                         ::testing::Values(SphereCase{1e-4, 1.0}, SphereCase{1.0, 1e5}, SphereCase{1.0, 3.0},
                                           SphereCase{1e3, 1e4}));

// ---- triangles ------------------------------------------------------------------------------

TEST(KernelTriangle, BarycentricsAndT) {
    const float3 p0 = f3(0, 0, 0), p1 = f3(1, 0, 0), p2 = f3(0, 1, 0);
    const float3 d = f3(0, 0, -1);
    float t, b1, b2;
    ASSERT_TRUE(triangle_intersect(f3(0.25, 0.5, 2), d, p0, p1, p2, 0.0f, INFINITY, &t, &b1, &b2));
    EXPECT_FLOAT_EQ(t, 2.0f);
    EXPECT_FLOAT_EQ(b1, 0.25f);
    EXPECT_FLOAT_EQ(b2, 0.5f);
    EXPECT_FALSE(triangle_intersect(f3(0.75, 0.5, 2), d, p0, p1, p2, 0.0f, INFINITY, &t, &b1, &b2));
    // Both windings are hit (two-sided), in any lane.
    ASSERT_TRUE(triangle_intersect(f3(0.25, 0.5, 2), d, p0, p2, p1, 0.0f, INFINITY, &t, &b1, &b2, 3));
}

// An octahedron: 6 vertices, 8 faces sharing edges and vertices.
std::vector<std::array<float3, 3>> octahedron(double s, double cx) {
    const float3 v[6] = {f3(cx + s, 0, 0), f3(cx - s, 0, 0), f3(cx, s, 0), f3(cx, -s, 0), f3(cx, 0, s), f3(cx, 0, -s)};
    const int f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
    std::vector<std::array<float3, 3>> tris;
    for (const auto& t : f) tris.push_back({v[t[0]], v[t[1]], v[t[2]]});
    return tris;
}

TEST(KernelTriangle, WatertightThroughSharedEdgesAndVertices) {
    // Rays from the centre of a closed octahedron aimed exactly at its vertices, at points on its
    // edges and at random points: every one must hit (no escape through a crack).
    for (double cx : {0.0, 1e3}) {
        const auto tris = octahedron(1.0, cx);
        std::vector<float3> targets;
        for (const auto& t : tris) {
            for (int k = 0; k < 3; ++k) {
                targets.push_back(t[k]);
                const float3 a = t[k], b = t[(k + 1) % 3];
                for (int j = 1; j < 16; ++j) targets.push_back(a + (b - a) * (float(j) / 16.0f));
            }
        }
        std::mt19937 rng(3);
        std::normal_distribution<float> g;
        for (int i = 0; i < 20000; ++i)
            targets.push_back(f3(cx, 0, 0) + normalize(make_float3(g(rng), g(rng), g(rng))));
        int escaped = 0;
        for (const float3& target : targets) {
            const float3 o = f3(cx, 0, 0);
            const float3 d = target - o;
            bool hit = false;
            for (const auto& t : tris) {
                float tt, b1, b2;
                if (triangle_intersect(o, d, t[0], t[1], t[2], 0.0f, INFINITY, &tt, &b1, &b2)) hit = true;
            }
            escaped += hit ? 0 : 1;
        }
        EXPECT_EQ(escaped, 0) << "centre x = " << cx;
    }
}

// ---- four at once ----------------------------------------------------------------------------
// A primitive gives the same answer, to the bit, in whichever lane of a block it sits, whatever
// the other lanes hold; lanes past the leaf's count never report.

TEST(KernelSphere4, LanesAreIndependentAndCountMasks) {
    std::mt19937 rng(21);
    std::uniform_real_distribution<float> pos(-3.0f, 3.0f), rad(0.05f, 1.5f);
    std::normal_distribution<float> g;
    int hits = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        float4 sph[4];
        for (auto& s : sph) s = make_float4(pos(rng), pos(rng), pos(rng), rad(rng));
        const float3 o = make_float3(pos(rng) * 3, pos(rng) * 3, pos(rng) * 3);
        const float3 aim = f4_xyz(sph[0]) + make_float3(g(rng), g(rng), g(rng)) * (0.6f * sph[0].w);
        const float3 d = trial % 4 == 3 ? normalize(make_float3(g(rng), g(rng), g(rng))) : normalize(aim - o);
        const float a = dot3(d, d), inv = 1.0f / a;
        const int count = 1 + trial % 4;
        float4 c[4];
        for (int k = 0; k < 4; ++k) c[k] = make_float4((&sph[0].x)[k], (&sph[1].x)[k], (&sph[2].x)[k], (&sph[3].x)[k]);
        float4 t4;
        const int bits = sphere4_intersect(c[0], c[1], c[2], c[3], o, d, a, inv, 0.0f, INFINITY, count, &t4);
        for (int i = 0; i < 4; ++i) {
            float t = 0;
            const bool alone = sphere_intersect(sph[i], o, d, a, inv, 0.0f, INFINITY, &t, 3 - i);
            ASSERT_EQ(bool(bits & (1 << i)), alone && i < count) << "trial " << trial << " lane " << i;
            if (alone && i < count) {
                ASSERT_EQ(lane(t4, i), t);
                ++hits;
            }
        }
    }
    EXPECT_GT(hits, 5000);
}

TEST(KernelTriangle4, LanesAreIndependentAndCountMasks) {
    std::mt19937 rng(22);
    std::uniform_real_distribution<float> pos(-2.0f, 2.0f);
    std::normal_distribution<float> g;
    int hits = 0;
    for (int trial = 0; trial < 20000; ++trial) {
        float3 v[4][3];
        for (auto& tri : v)
            for (auto& p : tri) p = make_float3(pos(rng), pos(rng), pos(rng));
        // Rays aimed inside triangle 0, exactly at a vertex or at an edge midpoint, or anywhere.
        const float3 o = make_float3(pos(rng) * 4, pos(rng) * 4, pos(rng) * 4);
        float3 target = v[0][0] * 0.2f + v[0][1] * 0.3f + v[0][2] * 0.5f;
        if (trial % 3 == 1) target = v[0][1];
        if (trial % 3 == 2) target = (v[0][0] + v[0][2]) * 0.5f;
        const float3 d = (trial % 5 == 0) ? normalize(make_float3(g(rng), g(rng), g(rng))) : target - o;
        const int count = 1 + trial % 4;
        float4 p0[3], p1[3], p2[3];
        for (int k = 0; k < 3; ++k) {
            auto c = [&](int tri, int vert) { return (&v[tri][vert].x)[k]; };
            p0[k] = make_float4(c(0, 0), c(1, 0), c(2, 0), c(3, 0));
            p1[k] = make_float4(c(0, 1), c(1, 1), c(2, 1), c(3, 1));
            p2[k] = make_float4(c(0, 2), c(1, 2), c(2, 2), c(3, 2));
        }
        const TriangleRay4 r4 = triangle4_ray_setup(o, d);
        float4 t4, b14, b24;
        const int bits = triangle4_intersect(&r4, p0, p1, p2, 0.0f, INFINITY, count, &t4, &b14, &b24);
        for (int i = 0; i < 4; ++i) {
            float t = 0, b1 = 0, b2 = 0;
            const bool alone = triangle_intersect(o, d, v[i][0], v[i][1], v[i][2], 0.0f, INFINITY, &t, &b1, &b2, 3 - i);
            ASSERT_EQ(bool(bits & (1 << i)), alone && i < count) << "trial " << trial << " lane " << i;
            if (alone && i < count) {
                ASSERT_EQ(lane(t4, i), t);
                ASSERT_EQ(lane(b14, i), b1);
                ASSERT_EQ(lane(b24, i), b2);
                ++hits;
            }
        }
    }
    EXPECT_GT(hits, 5000);
}

TEST(KernelTriangle4, ARayLeavingItsOwnTriangleNeverHitsIt) {
    // Origins on large triangles far from the origin (points from barycentrics, as the kernels
    // compute them), offset as the kernels offset them (spawn_origin with the triangle's
    // error bound), directions into the half space they leave to, grazing ones included: no re-hit.
    std::mt19937 rng(23);
    std::uniform_real_distribution<float> u(0.0f, 1.0f), big(-1e4f, 1e4f);
    std::normal_distribution<float> g;
    int rehits = 0;
    for (int i = 0; i < 100000; ++i) {
        const float3 c = make_float3(big(rng), big(rng), big(rng));
        const float3 p0 = c + make_float3(g(rng), g(rng), g(rng)) * 50.0f,
                     p1 = c + make_float3(g(rng), g(rng), g(rng)) * 50.0f,
                     p2 = c + make_float3(g(rng), g(rng), g(rng)) * 50.0f;
        float b1 = u(rng), b2 = u(rng);
        if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
        const float3 p = p0 * (1 - b1 - b2) + p1 * b1 + p2 * b2;
        const float3 n = normalize(cross3(p1 - p0, p2 - p0));
        float3 d = normalize(make_float3(g(rng), g(rng), g(rng)));
        const float3 err = triangle_point_error(p0, p1, p2);  // as stages/surface.h
        float t, c1, c2;
        if (triangle_intersect(spawn_origin(p, n, err, d), d, p0, p1, p2, 0.0f, INFINITY, &t, &c1, &c2)) ++rehits;
    }
    EXPECT_EQ(rehits, 0);
}

// ---- cones ----------------------------------------------------------------------------------

TEST(KernelCone, CylinderAndConeHitsAndNormals) {
    const float4 base = make_float4(0, 0, 0, 1), apex = make_float4(0, 0, 2, 1);  // cylinder r=1, z in [0, 2]
    float t, s;
    ASSERT_TRUE(cone_intersect(base, apex, f3(-5, 0, 1), f3(1, 0, 0), 0.0f, INFINITY, &t, &s));
    EXPECT_NEAR(t, 4.0f, 1e-5f);
    EXPECT_NEAR(s, 0.5f, 1e-6f);
    float3 n;
    const float3 on = cone_surface(base, apex, f3(-1.001, 0, 1), &n);
    EXPECT_NEAR(n.x, -1.0f, 1e-6f);
    EXPECT_NEAR(on.x, -1.0f, 1e-6f) << "projected back onto the surface";
    EXPECT_FALSE(cone_intersect(base, apex, f3(-5, 0, 3), f3(1, 0, 0), 0.0f, INFINITY, &t, &s))
        << "above the top: open, no cap";
    // From inside the open cylinder the far wall is hit.
    ASSERT_TRUE(cone_intersect(base, apex, f3(0, 0, 1), f3(1, 0, 0), 0.0f, INFINITY, &t, &s));
    EXPECT_NEAR(t, 1.0f, 1e-6f);
    // A true cone: radius 1 at z=0 to 0 at z=1; a horizontal ray at z=0.5 meets r=0.5.
    const float4 tip = make_float4(0, 0, 1, 0);
    ASSERT_TRUE(cone_intersect(base, tip, f3(-5, 0, 0.5), f3(1, 0, 0), 0.0f, INFINITY, &t, &s));
    EXPECT_NEAR(t, 4.5f, 1e-5f);
    float3 nc;
    cone_surface(base, tip, f3(-0.5, 0, 0.5), &nc);
    EXPECT_NEAR(nc.x, -std::sqrt(0.5f), 1e-5f);
    EXPECT_NEAR(nc.z, std::sqrt(0.5f), 1e-5f);
}

// Next to a pointed apex a ray enters and leaves within a short distance: the two roots nearly
// coincide and the quadratic alone loses half its digits (seed/02-diffuse pixel (249, 83): t off
// by 7e-4, ~1,700 ulps). The Newton refinement of geom/cone.h must bring t to a few ulps of the
// root computed in double (from the decimal scene values; their float rounding moves the root by
// 5e-8, far inside the tolerance).
TEST(KernelCone, RootsNearAPointedApexAreRefined) {
    const float4 base = make_float4(1.9f, 0, 0, 0.7f), apex = make_float4(1.9f, 1.5f, 0, 0);
    const float3 o = f3(0, 2, 7), d = f3(0.260497361f, -0.0707672685f, -0.962877572f);
    float t, s;
    ASSERT_TRUE(cone_intersect(base, apex, o, d, 0.0f, INFINITY, &t, &s));
    // The nearer root in double: axis +y, w = origin − base = (−1.9, 2, 7), k = −0.7/1.5.
    const double k = -0.7 / 1.5, wx = -1.9, wy = 2.0, wz = 7.0;
    const double dx = d.x, dy = d.y, dz = d.z, rw = 0.7 + k * wy;
    const double qa = dx * dx + dz * dz - k * k * dy * dy, qb = wx * dx + wz * dz - k * rw * dy;
    const double qc = wx * wx + wz * wz - rw * rw;
    const double root = (-qb - std::sqrt(qb * qb - qa * qc)) / qa;
    EXPECT_NEAR(t, root, 8 * 7.0 * 6e-8) << "within a few ulps of t";
    EXPECT_GT(std::abs(t - 7.26779985), 1e-4) << "not the unrefined root";
}

// ---- spawned rays -----------------------------------------------------------------------------

class KernelOffset : public ::testing::TestWithParam<double> {};

TEST_P(KernelOffset, ReflectedRaysNeverReHitTheirSphere) {
    // Hit points computed in float on a sphere of the given scale, offset by their error bound,
    // shoot a ray into the outer hemisphere: it must not meet the sphere again.
    const double scale = GetParam();
    const float4 s = make_float4(float(0.3 * scale), float(-0.2 * scale), float(scale), float(scale));
    std::mt19937 rng(11);
    std::normal_distribution<float> g;
    int rehits = 0;
    for (int i = 0; i < 20000; ++i) {
        const float3 dir_in = normalize(make_float3(g(rng), g(rng), g(rng)));
        const float3 o = f4_xyz(s) - dir_in * float(4 * scale);
        float t;
        if (!sphere_intersect(s, o, dir_in, dot3(dir_in, dir_in), 1.0f / dot3(dir_in, dir_in), 0.0f, INFINITY, &t))
            continue;
        const float3 n = normalize(o + dir_in * t - f4_xyz(s));
        const float3 p = f4_xyz(s) + n * s.w;
        float3 out = normalize(make_float3(g(rng), g(rng), g(rng)));
        if (dot3(out, n) < 0) out = -out;
        float t2;
        const float3 err = sphere_point_error(p, n, s.w);  // as stages/surface.h
        if (sphere_intersect(s, offset_ray_origin(p, n, err), out, 1.0f, 1.0f, 0.0f, INFINITY, &t2)) ++rehits;
        // Going inwards (a refracted ray), the far side must be hit, at about the chord length
        // 2r·cos θ, not the near side again at t ~ 0.
        const float chord = 2.0f * s.w * dot3(out, n);
        if (sphere_intersect(s, offset_ray_origin(p, -n, err), -out, 1.0f, 1.0f, 0.0f, INFINITY, &t2) &&
            t2 < 0.5f * chord)
            ++rehits;
    }
    EXPECT_EQ(rehits, 0);
}

INSTANTIATE_TEST_SUITE_P(Scales, KernelOffset, ::testing::Values(1e-4, 1.0, 1e4, 1e6));

// ---- shading terms ----------------------------------------------------------------------------

TEST(KernelLighting, SpecularExtremesStayFinite) {
    const float3 n = f3(0, 0, 1), l = normalize(f3(1, 0, 1)), v = normalize(f3(-1, 0, 1));
    for (float ns : {0.0f, 1.0f, 1e4f, 1e6f}) {
        for (int model : {LUZ_SPEC_PHONG, LUZ_SPEC_BLINN}) {
            const float s = specular_term(model, ns, n, l, v);
            EXPECT_TRUE(std::isfinite(s));
            EXPECT_GE(s, 0.0f);
            EXPECT_LE(s, 1.0f);
        }
    }
    EXPECT_FLOAT_EQ(specular_term(LUZ_SPEC_PHONG, 0.0f, n, l, v), 1.0f) << "x^0 = 1 at the mirror direction";
    EXPECT_EQ(specular_term(LUZ_SPEC_BLINN, 10.0f, n, l, -l), 0.0f) << "L = -V has no halfway vector";
}

// The highlight's power c^ns (shade/lighting.h, unit_power: exp2 and log2 written out as
// polynomials) against pow in double, over c from the smallest denormal to 1 and the exponents
// scenes use. The bound is what the method allows: the rounding of y = ns·log2 c (a few ulps of
// |y|, with log2's own 1e-9) moves 2^y by ln 2 times that, and the series and the final products
// add a few ulps of the result; results below 2^-126 may be 0 (documented).
TEST(KernelLighting, UnitPowerFollowsPowInDouble) {
    const double u = std::ldexp(1.0, -24);
    int checked = 0;
    for (float ns : {0.1f, 0.5f, 1.0f, 2.0f, 3.07f, 10.0f, 20.0f, 64.0f, 100.0f, 1000.0f, 1e4f}) {
        for (double lc = -149.0; lc <= 0.0; lc += 0.0137) {
            for (float c :
                 {static_cast<float>(std::exp2(lc)), std::nextafter(static_cast<float>(std::exp2(lc)), 1.0f)}) {
                if (!(c > 0.0f) || c > 1.0f) continue;
                const double exact = std::pow(static_cast<double>(c), static_cast<double>(ns));
                const float got = unit_power(c, ns);
                if (exact < std::ldexp(1.0, -126)) {
                    EXPECT_LE(got, std::ldexp(1.0, -125)) << c << "^" << ns;
                    continue;
                }
                const double y = std::fabs(static_cast<double>(ns) * std::log2(static_cast<double>(c)));
                const double bound = std::log(2.0) * (y * 4 * u + ns * 2e-9) + 8 * u;
                ASSERT_LE(std::fabs(got - exact) / exact, bound) << c << "^" << ns << " = " << exact << ", got " << got;
                ++checked;
            }
        }
    }
    EXPECT_EQ(unit_power(1.0f, 37.5f), 1.0f) << "1^ns is exactly 1";
    EXPECT_GT(checked, 50000);  // the sweep ran (80,330 pairs above 2^-126)
}

// unit_power_lanes (the packet kernel's highlights) against unit_power, bit for bit in every
// lane: the packet and per-pixel kernels' images agree only if they do. The same sweep of c (the
// denormals, 2^-126, 1) and ns, sixteen pairs at a time, each pair in a different lane.
TEST(KernelLighting, UnitPowerLanesAreUnitPowerBitForBit) {
    std::vector<float> cs, nss;
    for (float ns : {0.1f, 0.5f, 1.0f, 2.0f, 3.07f, 10.0f, 20.0f, 64.0f, 100.0f, 1000.0f, 1e4f, 1e6f}) {
        for (double lc = -149.0; lc <= 0.0; lc += 0.0137) {
            for (float c :
                 {static_cast<float>(std::exp2(lc)), std::nextafter(static_cast<float>(std::exp2(lc)), 1.0f)}) {
                if (!(c > 0.0f) || c > 1.0f) continue;
                cs.push_back(c);
                nss.push_back(ns);
            }
        }
        for (float c : {1.0f, std::nextafter(1.0f, 0.0f), 0x1p-126f, std::nextafter(0x1p-126f, 0.0f), 0x1p-149f,
                        1.41421356f / 2}) {
            cs.push_back(c);
            nss.push_back(ns);
        }
    }
    int checked = 0, zero = 0;
    for (std::size_t i = 0; i + 16 <= cs.size(); i += 16) {
        float16 c, ns;
        for (int l = 0; l < 16; ++l) {
            c.v[l] = cs[i + (l * 7) % 16];  // lanes out of the sweep's order
            ns.v[l] = nss[i + (l * 7) % 16];
        }
        const float16 got = unit_power_lanes(c, ns);
        for (int l = 0; l < 16; ++l) {
            const float want = unit_power(c.v[l], ns.v[l]);
            ASSERT_EQ(as_int(got.v[l]), as_int(want))
                << c.v[l] << "^" << ns.v[l] << " lane " << l << ": " << got.v[l] << " against " << want;
            ++checked;
            zero += want == 0.0f;
        }
    }
    EXPECT_GT(checked, 100000);
    EXPECT_GT(zero, 1000) << "the sweep reaches 2^y < 2^-126, where both give 0";
    EXPECT_GT(checked - zero, 50000) << "and the normal range, where the bits are worth comparing";
}

// The host's stand-ins for OpenCL C's lane built-ins that unit_power_lanes uses
// (shared/host_lanes.h): shifts, bit casts and conversions with OpenCL C's rounding.
TEST(HostLanes, ShiftsBitCastsAndConversionsAreOpenCLs) {
    const int16 i = make_int16(0, 1, -1, 127, -127, 0x3f800000, 255, -256, 7, 8, 9, 10, 11, 12, 13, 14);
    const int16 left = i << 23, right = i >> 4;
    const float16 f = make_float16(0.0f, -0.0f, 1.5f, -1.5f, 2.99f, -2.99f, 126.5f, -126.5f, 0x1p-149f, 1e9f, -1e9f,
                                   0.49f, -0.51f, 3.0f, INFINITY, 1.0f);
    const int16 bits = as_int16(f),
                truncated = convert_int16(make_float16(0.0f, -0.0f, 1.5f, -1.5f, 2.99f, -2.99f, 126.5f, -126.5f,
                                                       0x1p-149f, 1e9f, -1e9f, 0.49f, -0.51f, 3.0f, 16777217.0f, 1.0f));
    const float16 back = as_float16(bits),
                  converted = convert_float16(
                      make_int16(0, 1, -1, 16777217, -16777217, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 2147483647));
    const int want_truncated[16] = {0, 0, 1, -1, 2, -2, 126, -126, 0, 1000000000, -1000000000, 0, 0, 3, 16777216, 1};
    const float want_converted[16] = {0, 1,  -1, 16777216.0f, -16777216.0f, 3,  5,  7,
                                      9, 11, 13, 15,          17,           19, 21, 2147483648.0f};
    for (int l = 0; l < 16; ++l) {
        EXPECT_EQ(left.v[l], static_cast<int>(static_cast<unsigned>(i.v[l]) << 23)) << l;
        EXPECT_EQ(right.v[l], i.v[l] >> 4) << l << ": arithmetic shift, as OpenCL C's on int";
        EXPECT_EQ(bits.v[l], as_int(f.v[l])) << l;
        EXPECT_EQ(as_int(back.v[l]), as_int(f.v[l])) << l << ": the bits back unchanged (-0, infinity, denormal)";
        EXPECT_EQ(truncated.v[l], want_truncated[l]) << l << ": toward zero";
        EXPECT_EQ(converted.v[l], want_converted[l]) << l << ": to nearest, ties to even";
    }
    const int16 wrapped = int16(2147483647) + int16(1), back_down = int16(-2147483647 - 1) - int16(1);
    EXPECT_EQ(wrapped.v[3], -2147483647 - 1) << "integer lanes wrap modulo 2^32, as the device's";
    EXPECT_EQ(back_down.v[9], 2147483647);
}

TEST(KernelLighting, AttenuationFollowsTheSeedFormula) {
    const float4 a = make_float4(1.0f, 0.5f, 0.25f, 0);
    EXPECT_FLOAT_EQ(attenuation_factor(a, 2.0f), 1.0f / (1.0f + 1.0f + 1.0f));
    EXPECT_FLOAT_EQ(attenuation_factor(make_float4(0, 0, 1, 0), 0.5f), 1.0f) << "min(1, 4) = 1";
    EXPECT_FLOAT_EQ(attenuation_factor(make_float4(0, 0, 1, 0), 0.0f), 1.0f) << "a0 = 0 at d = 0: no division by zero";
}

TEST(KernelDirections, CriticalAngleSeparatesRefractionFromTir) {
    const float3 n = f3(0, 0, 1);
    const double critical = std::asin(1.0 / 1.5);
    float3 t;
    for (double delta : {-1e-3, 1e-3}) {
        const double a = critical + delta;
        // Inside glass (eta = 1.5) going out through a surface whose normal faces the ray.
        const float3 d = f3(std::sin(a), 0, -std::cos(a));
        const bool refracted = refract_direction(d, n, 1.5f, &t);
        EXPECT_EQ(refracted, delta < 0) << "delta " << delta;
    }
    ASSERT_TRUE(refract_direction(f3(0, 0, -1), n, 1.0f / 1.5f, &t));
    EXPECT_FLOAT_EQ(t.z, -1.0f) << "along the normal the ray goes straight on";
    const float3 r = reflect_direction(normalize(f3(1, 0, -1)), n);
    EXPECT_NEAR(r.x, std::sqrt(0.5f), 1e-6f);
    EXPECT_NEAR(r.z, std::sqrt(0.5f), 1e-6f);
}

// ---- patterns ----------------------------------------------------------------------------------

TEST(KernelSampling, HammersleyAndRadicalInverse) {
    EXPECT_EQ(radical_inverse2(0u), 0.0f);
    EXPECT_EQ(radical_inverse2(1u), 0.5f);
    EXPECT_EQ(radical_inverse2(2u), 0.25f);
    EXPECT_EQ(radical_inverse2(3u), 0.75f);
    EXPECT_EQ(radical_inverse2(5u), 0.625f);
    const float2 h = hammersley(3, 4);
    EXPECT_FLOAT_EQ(h.x, 0.875f);
    EXPECT_FLOAT_EQ(h.y, 0.75f);
}

TEST(KernelSampling, MaskDensityFollowsKt) {
    for (int k = 0; k <= 16; ++k) {
        const float kt = float(k) / 16.0f;
        int dropped = 0;
        for (int y = 0; y < 4; ++y)
            for (int x = 0; x < 4; ++x) dropped += mask_drops(x, y, kt) ? 1 : 0;
        EXPECT_EQ(dropped, k) << "kt = " << kt;
    }
    EXPECT_EQ(mask_drops(1, 0, 0.5f), mask_drops(5, 4, 0.5f)) << "the pattern repeats every 4 pixels";
}

TEST(KernelTexture, BilinearAtTexelCentresAndBetween) {
    // 2×1 texture: left red, right blue.
    const float4 texels[2] = {make_float4(1, 0, 0, 0), make_float4(0, 0, 1, 0)};
    LuzTexture tex{};
    tex.kind = LUZ_TEX_IMAGE;
    tex.width = 2;
    tex.height = 1;
    const float3 left = texture_lookup(&tex, texels, 0.25f, 0.5f);
    EXPECT_FLOAT_EQ(left.x, 1.0f);
    EXPECT_FLOAT_EQ(left.z, 0.0f);
    const float3 mid = texture_lookup(&tex, texels, 0.5f, 0.5f);
    EXPECT_FLOAT_EQ(mid.x, 0.5f);
    EXPECT_FLOAT_EQ(mid.z, 0.5f);
    const float3 wrapped = texture_lookup(&tex, texels, 0.0f, 0.5f);  // between the last and first texel
    EXPECT_FLOAT_EQ(wrapped.x, 0.5f);
    LuzTexture checker{};
    checker.kind = LUZ_TEX_CHECKER;
    checker.colour_a = make_float4(1, 1, 1, 4);
    checker.colour_b = make_float4(0, 0, 0, 0);
    EXPECT_FLOAT_EQ(texture_lookup(&checker, texels, 0.1f, 0.1f).x, 1.0f);
    EXPECT_FLOAT_EQ(texture_lookup(&checker, texels, 0.3f, 0.1f).x, 0.0f);
    EXPECT_FLOAT_EQ(texture_lookup(&checker, texels, 1e30f, -1e30f).x,
                    texture_lookup(&checker, texels, 1e30f, -1e30f).x)
        << "absurd coordinates do not overflow";
}

}  // namespace
