// Exact ties and the ends of the ray's interval, on the device through the stage kernels:
//   - triangles that share an edge or a vertex are hit at exactly the same t by a ray through
//     it; the hit must go to the smaller scene index, as the reference's rule says
//     (reference/intersect.cpp), whatever order the BVH puts them in;
//   - a hit at exactly the ray's tmax is outside (tmin, tmax), for the closest and the any hit.
// Float-exact geometry (small integers and halves), so that both triangles' t are exactly 1.
#include "util/device.h"
#include "util/stages.h"

#include "reference/reference.h"

#include "scene/load.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace luz {
namespace {

Mesh one_triangle(dvec3 a, dvec3 b, dvec3 c) {
    Mesh m;
    m.positions = {a, b, c};
    m.triangles = {{0, 1, 2}};
    return m;
}

// The unit square of z = 0 cut along its diagonal from (1, 0) to (0, 1): the lower-left half
// and the upper-right half, in the order asked for.
Scene split_square(bool lower_first) {
    Scene s;
    s.materials.push_back(Material{});
    const Mesh lower = one_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
    const Mesh upper = one_triangle({1, 0, 0}, {1, 1, 0}, {0, 1, 0});
    s.meshes = lower_first ? std::vector<Mesh>{lower, upper} : std::vector<Mesh>{upper, lower};
    s.camera.width = 8;
    s.camera.height = 8;
    validate_scene(s);
    return s;
}

// Rays straight down through points of the shared diagonal, x = k/16, y = 1 − x: t = 1 exactly.
std::vector<LuzRay> rays_through_the_diagonal(float tmax) {
    std::vector<LuzRay> rays;
    for (int k = 1; k < 16; ++k) {
        const float x = static_cast<float>(k) / 16.0f;
        rays.push_back(LuzRay{make_float4(x, 1.0f - x, 1.0f, 0.0f), make_float4(0, 0, -1, tmax)});
    }
    return rays;
}

// A flat 8×8 grid of unit squares at z = 0, two triangles each, listed in a shuffled order so
// that scene order and BVH order disagree; rays straight down through every interior vertex and
// the midpoint of every interior edge (all exactly representable, so every t is exactly 1 and
// every edge function through them exactly 0).
TEST(Ties, SharedEdgesAndVerticesGoToTheSmallestSceneIndex) {
    Scene scene;
    scene.materials.push_back(Material{});
    Mesh grid;
    for (int y = 0; y <= 8; ++y)
        for (int x = 0; x <= 8; ++x) grid.positions.push_back({x, y, 0});
    auto at = [](int x, int y) { return y * 9 + x; };
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) {
            grid.triangles.push_back({at(x, y), at(x + 1, y), at(x, y + 1)});
            grid.triangles.push_back({at(x + 1, y), at(x + 1, y + 1), at(x, y + 1)});
        }
    std::shuffle(grid.triangles.begin(), grid.triangles.end(), std::mt19937(7));
    scene.meshes.push_back(grid);
    scene.camera.width = 8;
    scene.camera.height = 8;
    validate_scene(scene);

    std::vector<LuzRay> rays;
    for (int y = 2; y <= 14; ++y)
        for (int x = 2; x <= 14; ++x)  // half-integer lattice: vertices, edge midpoints, centres
            rays.push_back(LuzRay{make_float4(x * 0.5f, y * 0.5f, 1.0f, 0.0f), make_float4(0, 0, -1, INFINITY)});
    const KernelRenderer kr(test::test_device(), scene, test::stage_settings());
    const test::StageRunner st(kr);
    const std::vector<LuzHit> hits = st.closest(rays);
    const ref::Renderer<double> rd(scene);
    int ties = 0;
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const float4 o = rays[i].origin;
        ref::Ray<double> r;
        r.origin = {o.x, o.y, o.z};
        r.direction = {0, 0, -1};
        const std::optional<ref::Hit<double>> h = rd.intersect(r, 0, 0);
        ASSERT_TRUE(h.has_value());
        ASSERT_NE(hits[i].prim, LUZ_NO_HIT) << o.x << ", " << o.y;
        EXPECT_EQ(hits[i].t, 1.0f);
        EXPECT_EQ(st.scene_prim(hits[i]).index, h->index) << "at (" << o.x << ", " << o.y << ")";
        ties += (std::fmod(o.x, 1.0f) == 0.0f || std::fmod(o.y, 1.0f) == 0.0f || std::fmod(o.x + o.y, 1.0f) == 0.0f);
    }
    EXPECT_GT(ties, 100) << "most of the rays pass through an edge or a vertex";
}

TEST(Ties, ASharedEdgeGoesToTheSmallerSceneIndex) {
    for (bool lower_first : {true, false}) {
        const Scene scene = split_square(lower_first);
        const KernelRenderer kr(test::test_device(), scene, test::stage_settings());
        const test::StageRunner st(kr);
        const std::vector<LuzHit> hits = st.closest(rays_through_the_diagonal(INFINITY));
        for (const LuzHit& h : hits) {
            ASSERT_NE(h.prim, LUZ_NO_HIT) << "a watertight test hits one of the two";
            EXPECT_EQ(h.t, 1.0f);
            const test::ScenePrim p = st.scene_prim(h);
            EXPECT_EQ(p.kind, LUZ_KIND_TRIANGLE);
            EXPECT_EQ(p.index, 0) << (lower_first ? "lower" : "upper")
                                  << " half first: the tie goes to scene triangle 0";
        }
    }
}

TEST(Ties, AHitAtExactlyTmaxIsOutsideTheInterval) {
    const Scene scene = split_square(true);
    const KernelRenderer kr(test::test_device(), scene, test::stage_settings());
    const test::StageRunner st(kr);
    const std::vector<LuzRay> at_tmax = rays_through_the_diagonal(1.0f);
    const std::vector<LuzRay> past_tmax = rays_through_the_diagonal(std::nextafter(1.0f, 2.0f));
    for (const LuzHit& h : st.closest(at_tmax)) EXPECT_EQ(h.prim, LUZ_NO_HIT) << "t = tmax = 1";
    for (int blocked : st.any(at_tmax)) EXPECT_EQ(blocked, 0) << "t = tmax = 1";
    for (const LuzHit& h : st.closest(past_tmax)) EXPECT_NE(h.prim, LUZ_NO_HIT);
    for (int blocked : st.any(past_tmax)) EXPECT_EQ(blocked, 1);
}

}  // namespace
}  // namespace luz
