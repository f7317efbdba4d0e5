// The kernels' stages (kernels/stages: the ray stack, surface_at, the BVH traversal) compiled as
// C++ on the host, with every shape and most features on, and checked against answers worked
// out here: a sphere's and a triangle's surface, the children a mirror and a glass push, and the
// closest and any hit of the BVH that host/bvh builds against a loop over every primitive.
// tests/engine/test_stages_off.cpp compiles the same stages with the features off.
#include "render/device_scene.h"
#include "scene/load.h"

// Everything the stages include from outside kernels/ first, so that the stages below land in
// this file's namespace alone (their inline functions differ from test_stages_off.cpp's).
#include <cmath>
#include <cstring>
#include <limits>

namespace stages_on {
#define LUZ_HAS_SPHERES 1
#define LUZ_HAS_TRIANGLES 1
#define LUZ_HAS_CONES 1
#define LUZ_HAS_PLANES 1
#define LUZ_HAS_REFLECTION 1
#define LUZ_HAS_REFRACTION 1
#define LUZ_HAS_SMOOTH_NORMALS 1
#define LUZ_HAS_TEXTURES 1
#define LUZ_HAS_ATTENUATION 1
#define LUZ_HAS_PHONG 1
#define LUZ_HAS_CUTOFF 1
#define LUZ_RAY_STACK 8
#define LUZ_BVH_STACK 64
#include "stages/trace.h"

// after the stages, whose types it uses (a blank line keeps clang-format from sorting it first)
#include "engine/stage_helpers.h"
}  // namespace stages_on

#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace stages_on;

luz::DeviceScene device_scene(const std::string& nff) {
    return luz::make_device_scene(luz::parse_nff_scene(nff, "test.nff"));
}

const char* kCamera =
    "v\nfrom 0 0 10\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 8 8\nb 0 0 0\nl 0 10 10\n"
    "f 0.5 0.5 0.5 0.8 0.2 10 0 1\n";

float len(float3 v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

// ---- surface_at ----------------------------------------------------------------------------

TEST(StageSurface, SphereHitLiesOnTheSphereAndFacesTheRay) {
    const luz::DeviceScene d = device_scene(std::string(kCamera) + "s 1 2 -3 1.5\n");
    const SceneData s = scene_data(d);
    const Ray r = ray(make_float3(1, 2, 10), make_float3(0, 0, -1));
    Hit h;
    ASSERT_TRUE(intersect_closest(&s, &r, false, &h));
    EXPECT_EQ(h.prim & 3, LUZ_KIND_SPHERE);
    EXPECT_NEAR(h.t, 13.0 - 1.5, 1e-5);
    const Surface sf = surface_at(&s, &r, &h);
    EXPECT_NEAR(len(sf.p - make_float3(1, 2, -3)), 1.5, 1e-6);
    EXPECT_NEAR(sf.p.z, -1.5, 1e-5);
    EXPECT_NEAR(sf.ng.z, 1.0, 1e-6);  // towards the ray's origin
    EXPECT_TRUE(sf.entering);
    EXPECT_EQ(sf.material, d.sphere_material[static_cast<std::size_t>(sf.index)]);
    // The error bound covers the distance from the true sphere, and is small.
    EXPECT_GT(sf.err.z, 0.0f);
    EXPECT_LT(sf.err.z, 1e-5f);

    // From inside: the far side, the normal still facing the ray, and not entering.
    const Ray in = ray(make_float3(1, 2, -3), make_float3(0, 0, -1));
    ASSERT_TRUE(intersect_closest(&s, &in, false, &h));
    const Surface back = surface_at(&s, &in, &h);
    EXPECT_NEAR(back.p.z, -4.5, 1e-5);
    EXPECT_NEAR(back.ng.z, 1.0, 1e-6);
    EXPECT_FALSE(back.entering);
}

TEST(StageSurface, TriangleHitFollowsItsBarycentrics) {
    const luz::DeviceScene d = device_scene(std::string(kCamera) + "p 3\n0 0 0\n4 0 0\n0 4 0\n");
    const SceneData s = scene_data(d);
    const Ray r = ray(make_float3(1, 2, -5), make_float3(0, 0, 1));  // behind the face
    Hit h;
    ASSERT_TRUE(intersect_closest(&s, &r, false, &h));
    EXPECT_EQ(h.prim & 3, LUZ_KIND_TRIANGLE);
    EXPECT_FLOAT_EQ(h.t, 5.0f);
    const Surface sf = surface_at(&s, &r, &h);
    EXPECT_NEAR(sf.p.x, 1.0, 1e-6);
    EXPECT_NEAR(sf.p.y, 2.0, 1e-6);
    EXPECT_EQ(sf.p.z, 0.0f);
    EXPECT_NEAR(sf.ng.z, -1.0, 1e-6);  // the counter-clockwise face turned towards the ray
    EXPECT_FALSE(sf.entering);
    // Barycentrics of p1 = (4,0,0) and p2 = (0,4,0) in some vertex order: they rebuild the point.
    float3 p0, p1, p2;
    triangle_at(&s, sf.index, &p0, &p1, &p2);
    const float3 q = p0 * (1.0f - sf.b1 - sf.b2) + p1 * sf.b1 + p2 * sf.b2;
    EXPECT_NEAR(q.x, 1.0, 1e-6);
    EXPECT_NEAR(q.y, 2.0, 1e-6);
}

// A spawned ray carries the triangle it leaves (stages/ray.h, Ray::leaves) and the traversal
// drops that triangle's hits and no other's. Two parallel faces at z = 0 and z = 1; the ray
// starts just below the first (on the side it would have to clear by its offset alone).
TEST(StageTraversal, ARaySkipsTheTriangleItLeavesAndNoOther) {
    const luz::DeviceScene d =
        device_scene(std::string(kCamera) + "p 3\n0 0 0\n4 0 0\n0 4 0\np 3\n0 0 1\n4 0 1\n0 4 1\n");
    const SceneData s = scene_data(d);
    Ray r = ray(make_float3(1, 2, -1e-3f), make_float3(0, 0, 1));
    Hit first, second;
    ASSERT_TRUE(intersect_closest(&s, &r, false, &first));
    EXPECT_NEAR(first.t, 1e-3, 1e-6);
    const Surface sf = surface_at(&s, &r, &first);
    ray_leaves(&r, &sf);
    EXPECT_EQ(r.leaves, sf.index);
    ASSERT_TRUE(intersect_closest(&s, &r, false, &second));
    EXPECT_NEAR(second.t, 1.001, 1e-6);  // the other face, not the one it leaves
    EXPECT_NE(second.prim, first.prim);
    r.leaves = second.prim >> 2;  // leaving the far face instead: the near one is met again
    Hit again;
    ASSERT_TRUE(intersect_closest(&s, &r, false, &again));
    EXPECT_EQ(again.prim, first.prim);
    // Any hit, up to between the faces: blocked unless the ray leaves the near face.
    r.tmax = 0.5f;
    Hit h;
    EXPECT_TRUE(intersect_any(&s, &r, false, &h));
    ray_leaves(&r, &sf);
    EXPECT_FALSE(intersect_any(&s, &r, false, &h));
    ray_leaves_nothing(&r);
    EXPECT_TRUE(intersect_any(&s, &r, false, &h));
}

// ---- the ray stack --------------------------------------------------------------------------

LuzMaterial material(float mirror, float trans, int transmission, float ior) {
    LuzMaterial m;
    std::memset(&m, 0, sizeof m);
    m.w_mirror = make_float4(mirror, mirror, mirror, 0);
    m.w_trans = make_float4(trans, trans, trans, 0);
    m.ks = make_float4(0, 0, 0, ior);
    m.transmission = transmission;
    m.texture = -1;
    return m;
}

Surface flat_surface() {
    Surface sf;
    sf.p = make_float3(0, 0, 0);
    sf.ng = sf.ns = make_float3(0, 0, 1);
    sf.err = make_float3(1e-6f, 1e-6f, 1e-6f);
    sf.uv = make_float2(0, 0);
    sf.material = 0;
    sf.entering = true;
    sf.kind = LUZ_KIND_PLANE;
    sf.index = 0;
    sf.b1 = sf.b2 = 0;
    return sf;
}

TEST(StageRayStack, MirrorPushesItsReflectionOffTheSurface) {
    SceneData s;
    std::memset(&s, 0, sizeof s);
    s.g.max_depth = 3;
    s.g.cutoff = 0.01f;
    const LuzMaterial m = material(0.5f, 0, LUZ_TRANS_NONE, 1);
    const float3 d = make_float3(0.6f, 0, -0.8f);
    const Ray r = ray(make_float3(-6, 0, 8), d);
    const Surface sf = flat_surface();
    StackRay stack[LUZ_RAY_STACK];
    RayCounters c = {0, 0, 0, 0, 0};
    int sp = 0;
    spawn_children(&s, &r, &sf, &m, make_float3_s(0.8f), 1, stack, &sp, &c);
    ASSERT_EQ(sp, 1);
    EXPECT_EQ(c.reflected, 1u);
    EXPECT_EQ(c.refracted, 0u);
    EXPECT_EQ(stack[0].depth, 2);
    EXPECT_FLOAT_EQ(stack[0].weight.x, 0.4f);
    EXPECT_NEAR(stack[0].d.x, 0.6, 1e-6);
    EXPECT_NEAR(stack[0].d.z, 0.8, 1e-6);
    EXPECT_GT(stack[0].o.z, 0.0f);  // offset to the side the reflection leaves from

    // Popped again: the ray of the entry, for the eye ray's pixel.
    Ray eye = r;
    eye.px = 3;
    eye.py = 5;
    const Ray popped = stack_ray(&stack[0], &eye);
    EXPECT_EQ(popped.px, 3);
    EXPECT_EQ(popped.py, 5);
    EXPECT_EQ(popped.tmin, 0.0f);
    EXPECT_EQ(popped.d.z, stack[0].d.z);

    EXPECT_EQ(popped.leaves, -1);  // off a plane: nothing to skip (only triangles are left so)

    // Off a triangle, the child leaves it (Ray::leaves) and the popped ray says so.
    Surface tri = sf;
    tri.kind = LUZ_KIND_TRIANGLE;
    tri.index = 6;
    set_surface_instance(&tri, -1);
    int tsp = 0;
    spawn_children(&s, &r, &tri, &m, make_float3_s(0.8f), 1, stack, &tsp, &c);
    ASSERT_EQ(tsp, 1);
    EXPECT_EQ(stack_ray(&stack[0], &eye).leaves, 6);

    // At the depth limit, or below the cutoff, nothing is pushed.
    sp = 0;
    spawn_children(&s, &r, &sf, &m, make_float3_s(0.8f), 3, stack, &sp, &c);
    EXPECT_EQ(sp, 0);
    spawn_children(&s, &r, &sf, &m, make_float3_s(0.01f), 1, stack, &sp, &c);
    EXPECT_EQ(sp, 0);
}

TEST(StageRayStack, GlassPushesRefractionThenReflectionAndTirFoldsTheWeights) {
    SceneData s;
    std::memset(&s, 0, sizeof s);
    s.g.max_depth = 5;
    const LuzMaterial glass = material(0.1f, 0.9f, LUZ_TRANS_REFRACT, 1.5f);
    const Surface sf = flat_surface();
    StackRay stack[LUZ_RAY_STACK];
    RayCounters c = {0, 0, 0, 0, 0};
    int sp = 0;
    const Ray in = ray(make_float3(0, 0, 1), make_float3(0, 0, -1));  // straight in
    spawn_children(&s, &in, &sf, &glass, make_float3_s(1.0f), 1, stack, &sp, &c);
    ASSERT_EQ(sp, 2);
    EXPECT_LT(stack[0].o.z, 0.0f);  // transmitted: below the surface, pushed first
    EXPECT_NEAR(stack[0].d.z, -1.0, 1e-6);
    EXPECT_FLOAT_EQ(stack[0].weight.x, 0.9f);
    EXPECT_GT(stack[1].o.z, 0.0f);  // reflected: on top, popped first
    EXPECT_FLOAT_EQ(stack[1].weight.x, 0.1f);

    // Leaving the glass beyond the critical angle (sin > 1/1.5): one reflection carrying both.
    Surface out = sf;
    out.entering = false;
    const Ray grazing = ray(make_float3(-0.9f, 0, -0.43588989f), make_float3(0.9f, 0, 0.43588989f));
    sp = 0;
    spawn_children(&s, &grazing, &out, &glass, make_float3_s(1.0f), 1, stack, &sp, &c);
    ASSERT_EQ(sp, 1);
    EXPECT_NEAR(stack[0].weight.x, 1.0, 1e-6);
    EXPECT_LT(stack[0].d.z, 0.0f);
}

// ---- the traversal against brute force -----------------------------------------------------

// A random soup of spheres and triangles (NFF), and the nearest hit over every slot.
std::string random_soup(unsigned seed, int spheres, int triangles) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> pos(-5, 5), size(0.1, 1.5);
    std::ostringstream nff;
    nff << kCamera;
    for (int i = 0; i < spheres; ++i)
        nff << "s " << pos(rng) << ' ' << pos(rng) << ' ' << pos(rng) << ' ' << size(rng) << '\n';
    for (int i = 0; i < triangles; ++i) {
        const double cx = pos(rng), cy = pos(rng), cz = pos(rng);
        nff << "p 3\n";
        for (int k = 0; k < 3; ++k) nff << cx + size(rng) << ' ' << cy + size(rng) << ' ' << cz + size(rng) << '\n';
    }
    return nff.str();
}

// Every occupied slot through the 4-wide tests alone, nearest first: what the BVH must find.
bool brute_force(const luz::DeviceScene& d, const SceneData& s, const Ray& r, float* t_out, int* prim_out) {
    float best = r.tmax;
    int prim = LUZ_NO_HIT;
    for (std::size_t b = 0; b < d.spheres.size(); ++b) {
        float4 t4;
        const int bits = sphere4_intersect(d.spheres[b].x, d.spheres[b].y, d.spheres[b].z, d.spheres[b].r, r.o, r.d,
                                           dot3(r.d, r.d), 1.0f / dot3(r.d, r.d), r.tmin, best, 4, &t4);
        for (int l = 0; l < 4; ++l) {
            const float t = (&t4.x)[l];
            if ((bits >> l & 1) && d.order[LUZ_KIND_SPHERE][4 * b + l] >= 0 && t < best) {
                best = t;
                prim = int(4 * b + l) * 4 + LUZ_KIND_SPHERE;
            }
        }
    }
    const TriangleRay4 tr = triangle4_ray_setup(r.o, r.d);
    for (std::size_t b = 0; b < d.triangles.size(); ++b) {
        float4 t4, u4, v4;
        const LuzTriangle4& q = d.triangles[b];
        const int bits = triangle4_intersect(&tr, q.p0, q.p1, q.p2, r.tmin, best, 4, &t4, &u4, &v4);
        for (int l = 0; l < 4; ++l) {
            const float t = (&t4.x)[l];
            if ((bits >> l & 1) && d.order[LUZ_KIND_TRIANGLE][4 * b + l] >= 0 && t < best) {
                best = t;
                prim = int(4 * b + l) * 4 + LUZ_KIND_TRIANGLE;
            }
        }
    }
    (void)s;
    *t_out = best;
    *prim_out = prim;
    return prim != LUZ_NO_HIT;
}

TEST(StageTraversal, ClosestAndAnyHitAgreeWithEveryPrimitiveTested) {
    const luz::DeviceScene d = device_scene(random_soup(7, 40, 60));
    ASSERT_GT(d.nodes.size(), 4u);  // a tree with inner nodes, not one leaf
    const SceneData s = scene_data(d);
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(-1, 1);
    int hits = 0, misses = 0;
    for (int i = 0; i < 4000; ++i) {
        const float3 o = make_float3(8 * u(rng), 8 * u(rng), 8 * u(rng));
        const float3 target = make_float3(5 * u(rng), 5 * u(rng), 5 * u(rng));
        Ray r = ray(o, safe_normalize3(target - o));
        if (i % 4 == 3) r.tmax = 6.0f;  // shorter segments too (the shadow rays' case)
        float bt;
        int bprim;
        const bool expected = brute_force(d, s, r, &bt, &bprim);
        Hit h;
        const bool found = intersect_closest(&s, &r, false, &h);
        ASSERT_EQ(found, expected) << "ray " << i;
        Hit any;
        ASSERT_EQ(intersect_any(&s, &r, false, &any), expected) << "ray " << i;
        if (!expected) {
            ++misses;
            EXPECT_EQ(h.prim, LUZ_NO_HIT);
            continue;
        }
        ++hits;
        EXPECT_EQ(h.t, bt) << "ray " << i;  // the same tests on the same floats: the same bits
        EXPECT_EQ(h.prim, bprim) << "ray " << i;
        EXPECT_NE(any.prim, LUZ_NO_HIT);
    }
    // Both outcomes exercised in earnest.
    EXPECT_GT(hits, 1000);
    EXPECT_GT(misses, 500);
}

// The whole tracer for one eye ray: a mirror sphere in front of a diffuse one shows some of the
// second, and the rays it counts are the stack's pushes and the shadow rays.
TEST(StageTrace, EyeRayCountsItsTree) {
    const std::string nff = std::string(kCamera) +
                            "f 1 0 0 0.5 0.5 10 0 1\ns 0 0 0 1\n"  // red, half mirror
                            "f 0 1 0 1 0 1 0 1\ns 0 0 20 1\n";     // green, matte, behind the eye
    luz::DeviceScene d = device_scene(nff);
    d.globals.max_depth = 4;
    SceneData s = scene_data(d);
    const Ray eye = ray(make_float3(0, 0, 10), make_float3(0, 0, -1));
    RayCounters c = {0, 0, 0, 0, 0};
    const float3 colour = trace_eye_ray(&s, &eye, &c);
    EXPECT_EQ(c.eye, 1u);
    EXPECT_EQ(c.eye_hit, 1u);
    EXPECT_EQ(c.reflected, 1u);  // the red sphere's mirror ray meets the green one, which is matte
    EXPECT_EQ(c.refracted, 0u);
    EXPECT_EQ(c.shadow, 2u);    // one light, seen from both hits
    EXPECT_GT(colour.x, 0.0f);  // red from the first hit
    EXPECT_GT(colour.y, 0.0f);  // green through the mirror
}

}  // namespace
