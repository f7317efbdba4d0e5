// The two-level walk of kernels/stages/instances.h compiled as C++ on the host: a ray carried
// into each instance's object space and traced through that mesh's own BVH meets what the same
// ray meets on the world-space copies (scene/instances.h, flatten_instances) through the
// ordinary one-level walk: the same surface, at the same distance within rounding (the
// instanced walk transforms the ray, the flattened one the triangles), with the same material,
// point and normals after surface_at takes the hit back to world space; the any-hit walk agrees.
// Its own namespace: LUZ_HAS_INSTANCES changes the Hit record (stages/ray.h).
#include "render/device_scene.h"
#include "scene/instances.h"
#include "scene/load.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>

namespace stages_instances {
#define LUZ_HAS_SPHERES 1
#define LUZ_HAS_TRIANGLES 1
#define LUZ_HAS_INSTANCES 1
#define LUZ_HAS_SMOOTH_NORMALS 1
#define LUZ_RAY_STACK 8
#define LUZ_BVH_STACK 64
#include "stages/trace.h"

// after the stages, whose types it uses (a blank line keeps clang-format from sorting it first)
#include "engine/stage_basics.h"
}  // namespace stages_instances

#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>

namespace {

using namespace stages_instances;

float len(float3 v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

// A stored mesh (a random soup of triangles around the origin, smooth normals given per vertex)
// drawn by instances under a translation, a rotation with a non-uniform scale, a mirror, a
// sheared matrix, and twice with materials of their own (stored once per material), beside a
// world sphere.
std::string instanced_json() {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> pos(-1, 1), jitter(-0.6, 0.6);
    std::ostringstream positions, normals, triangles;
    const int n = 120;
    for (int t = 0; t < n; ++t) {
        const double cx = pos(rng), cy = pos(rng), cz = pos(rng);
        for (int k = 0; k < 3; ++k) {
            const char* sep = t == 0 && k == 0 ? "" : ", ";
            positions << sep << '[' << cx + jitter(rng) << ", " << cy + jitter(rng) << ", " << cz + jitter(rng) << ']';
            normals << sep << '[' << pos(rng) << ", " << pos(rng) << ", " << 1.5 << ']';
        }
        triangles << (t == 0 ? "" : ", ") << '[' << 3 * t << ", " << 3 * t + 1 << ", " << 3 * t + 2 << ']';
    }
    std::ostringstream j;
    j << R"({"camera": {"eye": [0, 0, 20], "look_at": [0, 0, 0], "fov": 40, "width": 8, "height": 8},
  "materials": {"a": {"kd": 0.8}, "b": {"kd": 0.4, "ks": 0.3, "ns": 20}, "c": {"kd": 0.2, "kr": 0.5}},
  "lights": [{"type": "point", "position": [0, 10, 10], "intensity": 1}],
  "meshes": {"soup": {"material": "a", "positions": [)"
      << positions.str() << R"(], "normals": [)" << normals.str() << R"(], "triangles": [)" << triangles.str()
      << R"(]}},
  "objects": [
    {"type": "sphere", "centre": [0, -4, 0], "radius": 1.5, "material": "a"},
    {"type": "instance", "mesh": "soup", "transform": {"translate": [-3, 0, 0]}},
    {"type": "instance", "mesh": "soup", "transform": {"rotate": [20, 130, -10], "scale": [1.5, 0.7, 1.1], "translate": [3, 0.5, 0]}},
    {"type": "instance", "mesh": "soup", "transform": {"scale": [-1, 1, 1], "rotate": [0, -30, 0], "translate": [0, 3, 1]}},
    {"type": "instance", "mesh": "soup", "material": "b",
     "transform": {"matrix": [[0.8, 0.3, 0, 0.4], [0, 1, 0, -0.5], [0.2, 0, 0.9, -2.2], [0, 0, 0, 1]]}},
    {"type": "instance", "mesh": "soup", "material": "c", "transform": {"rotate": [0, 200, 0], "translate": [0, 0, 2.6], "scale": 0.6}}
  ]})";
    return j.str();
}

TEST(StageInstances, InstancedHitsAreTheFlattenedOnes) {
    const luz::Scene scene = luz::parse_json_scene(instanced_json(), "instances.json", ".");
    ASSERT_EQ(scene.instances.size(), 5u);
    const luz::DeviceScene inst = luz::make_device_scene(scene);
    const luz::DeviceScene flat = luz::make_device_scene(luz::flattened(scene));
    ASSERT_EQ(inst.instances.size(), 5u);  // the two-level form really is what is walked
    ASSERT_TRUE(flat.instances.empty());
    const SceneData si = scene_data(inst);
    const SceneData sf = scene_data(flat);

    std::mt19937 rng(17);
    std::uniform_real_distribution<float> u(-1, 1);
    int hits = 0, misses = 0, in_instances = 0, mirrored = 0, on_edges = 0;
    for (int i = 0; i < 4000; ++i) {
        const float3 o = make_float3(9 * u(rng), 9 * u(rng), 9 * u(rng));
        const float3 target = make_float3(4 * u(rng), 4 * u(rng), 3 * u(rng));
        const Ray r = ray(o, safe_normalize3(target - o), i % 4 == 3 ? 5.0f : INFINITY);  // segments too (shadow rays)
        Hit a, b;
        const bool found = intersect_closest(&si, &r, false, &a);
        if (found != intersect_closest(&sf, &r, false, &b)) {
            // The one rounding that may tell them apart: a ray through a triangle's edge, which
            // the transformed ray and the baked triangle can see on either side.
            const Hit& h = found ? a : b;
            ASSERT_EQ(h.prim & 3, LUZ_KIND_TRIANGLE) << "ray " << i;
            ASSERT_LT(std::fmin(std::fmin(h.u, h.v), 1.0f - h.u - h.v), 1e-5f) << "ray " << i << ": not an edge";
            ++on_edges;
            continue;
        }
        Hit any_a, any_b;
        ASSERT_EQ(intersect_any(&si, &r, false, &any_a), found) << "ray " << i;
        ASSERT_EQ(intersect_any(&sf, &r, false, &any_b), found) << "ray " << i;
        if (!found) {
            ++misses;
            EXPECT_EQ(hit_instance(&a), -1);
            continue;
        }
        ++hits;
        EXPECT_EQ(hit_instance(&b), -1) << "ray " << i;  // flattened: world geometry only
        EXPECT_EQ(a.prim & 3, b.prim & 3) << "ray " << i;
        // A few float roundings of a transform apart: a relative bound far below any gap
        // between two surfaces of the soup along a ray.
        EXPECT_NEAR(a.t, b.t, 2e-5f * b.t) << "ray " << i;
        const Surface x = surface_at(&si, &r, &a);
        const Surface y = surface_at(&sf, &r, &b);
        EXPECT_EQ(x.material, y.material) << "ray " << i;
        EXPECT_EQ(x.entering, y.entering) << "ray " << i;
        EXPECT_LT(len(x.p - y.p), 2e-5f * (1.0f + len(y.p))) << "ray " << i;
        EXPECT_GT(dot3(x.ng, y.ng), 1.0f - 1e-5f) << "ray " << i;
        EXPECT_GT(dot3(x.ns, y.ns), 1.0f - 1e-5f) << "ray " << i;
        if (hit_instance(&a) >= 0) {
            ++in_instances;
            mirrored += inst.instances[static_cast<std::size_t>(hit_instance(&a))].mirrors;
        }
    }
    std::printf("hits %d (in instances %d, mirrored %d), misses %d, edge rays told apart %d\n", hits, in_instances,
                mirrored, misses, on_edges);
    EXPECT_LE(on_edges, 4);  // of 4000: edges are a set of measure zero
    // Every outcome exercised in earnest: misses, the world's sphere, the instances (the mirror
    // among them).
    EXPECT_GT(misses, 500);
    EXPECT_GT(hits, 1000);
    EXPECT_GT(hits - in_instances, 50);
    EXPECT_GT(in_instances, 500);
    EXPECT_GT(mirrored, 50);
}

}  // namespace
