// The stages compiled with every feature gate at 0 (the `if (LUZ_HAS_X && ...)` tests fold to
// false): they still compile as C++, and what a kernel built for a scene without a feature does
// is what the folded code says. tests/engine/test_stages_host.cpp has the gates on.
#include "render/device_scene.h"
#include "scene/load.h"

#include <cmath>
#include <cstring>
#include <limits>

namespace stages_off {
#define LUZ_RAY_STACK 4
#define LUZ_BVH_STACK 16
#include "stages/trace.h"

// after the stages, whose types it uses (a blank line keeps clang-format from sorting it first)
#include "engine/stage_helpers.h"
}  // namespace stages_off

#include <gtest/gtest.h>

#include <string>

namespace {

using namespace stages_off;

const char* kMirrorSphere =
    "v\nfrom 0 0 10\nat 0 0 0\nup 0 1 0\nangle 45\nhither 1\nresolution 8 8\nb 0.25 0.5 0.75\nl 0 10 10\n"
    "f 1 0 0 0.5 0.5 10 0 1\ns 0 0 0 1\n";

// A kernel without spheres never tests one: the eye ray sees the background, counted as a miss.
TEST(StagesFeaturesOff, ShapesCompiledOutAreNeverHit) {
    const luz::DeviceScene d = luz::make_device_scene(luz::parse_nff_scene(kMirrorSphere, "off.nff"));
    ASSERT_FALSE(d.spheres.empty());
    const SceneData s = scene_data(d);
    const Ray eye = ray(make_float3(0, 0, 10), make_float3(0, 0, -1));
    Hit h;
    EXPECT_FALSE(intersect_closest(&s, &eye, false, &h));
    EXPECT_EQ(h.prim, LUZ_NO_HIT);
    EXPECT_FALSE(intersect_any(&s, &eye, false, &h));
    RayCounters c = {0, 0, 0, 0, 0};
    const float3 colour = trace_eye_ray(&s, &eye, &c);
    EXPECT_EQ(c.eye, 1u);
    EXPECT_EQ(c.eye_hit, 0u);
    EXPECT_FLOAT_EQ(colour.x, 0.25f);
    EXPECT_FLOAT_EQ(colour.y, 0.5f);
    EXPECT_FLOAT_EQ(colour.z, 0.75f);
}

// Without reflection and refraction no child is pushed, whatever the material says; without a
// cutoff every positive weight is worth tracing.
TEST(StagesFeaturesOff, NoSecondaryRaysAndNoCutoff) {
    SceneData s;
    std::memset(&s, 0, sizeof s);
    s.g.max_depth = 5;
    s.g.cutoff = 0.5f;
    EXPECT_TRUE(worth_tracing(&s, make_float3_s(0.01f)));
    EXPECT_FALSE(worth_tracing(&s, make_float3_s(0.0f)));
    LuzMaterial m;
    std::memset(&m, 0, sizeof m);
    m.w_mirror = make_float4(1, 1, 1, 0);
    m.w_trans = make_float4(1, 1, 1, 0);
    m.transmission = LUZ_TRANS_REFRACT;
    Surface sf;
    std::memset(&sf, 0, sizeof sf);
    sf.ng = sf.ns = make_float3(0, 0, 1);
    const Ray r = ray(make_float3(0, 0, 1), make_float3(0, 0, -1));
    StackRay stack[LUZ_RAY_STACK];
    RayCounters c = {0, 0, 0, 0, 0};
    int sp = 0;
    spawn_children(&s, &r, &sf, &m, make_float3_s(1.0f), 1, stack, &sp, &c);
    EXPECT_EQ(sp, 0);
    EXPECT_EQ(c.reflected + c.refracted, 0u);
}

// A hit of a kind the kernel has no code for falls to surface_at's default: the point along
// the ray, facing it, material 0.
TEST(StagesFeaturesOff, SurfaceOfACompiledOutKindIsThePointAlongTheRay) {
    SceneData s;
    std::memset(&s, 0, sizeof s);
    const Ray r = ray(make_float3(0, 0, 4), make_float3(0, 0, -1));
    Hit h;
    h.t = 3.0f;
    h.u = h.v = 0.0f;
    h.prim = 5 * 4 + LUZ_KIND_SPHERE;
    const Surface sf = surface_at(&s, &r, &h);
    EXPECT_EQ(sf.p.z, 1.0f);
    EXPECT_EQ(sf.material, 0);
    EXPECT_EQ(sf.ng.z, 1.0f);
    EXPECT_GT(sf.err.z, 0.0f);
}

}  // namespace
