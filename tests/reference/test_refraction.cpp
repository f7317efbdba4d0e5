// Snell's law without Fresnel: a glass slab shifts a ray sideways by the textbook distance and
// leaves it parallel to itself; the critical angle asin(1/n) separates refraction from total
// internal reflection, whose transmitted share joins the mirror ray.
#include "builders.h"

#include <cmath>
#include <limits>

namespace luz {
namespace {

using test::radians;

Material glass(double ior, double kt, Color kr = Color(0.0)) {
    Material m = test::plain(Color(0.0), Color(0.0));
    m.transparency = Transparency::Refractive;
    m.kt = kt;
    m.ior = ior;
    m.kr = kr;
    return m;
}

struct SlabCase {
    double theta_deg;
    double ior;
    double thickness;
};

class GlassSlab : public testing::TestWithParam<SlabCase> {};

TEST_P(GlassSlab, LeavesParallelOffsetByTheTextbookDistance) {
    const SlabCase& c = GetParam();
    // The slab: the top face y = 0 facing up, the bottom face y = −thickness facing down (both
    // normals point out of the glass), so the ray enters through the top's front and leaves
    // through the bottom's back.
    Scene s;
    s.materials = {glass(c.ior, 1.0)};
    s.planes = {test::plane({0, 0, 0}, {0, 1, 0}, 0), test::plane({0, -c.thickness, 0}, {0, -1, 0}, 0)};
    ref::Renderer<double> r(s);

    const double ti = radians(c.theta_deg);
    const glm::dvec3 d(std::sin(ti), -std::cos(ti), 0.0);
    ref::Ray<double> ray;
    ray.origin = -3.0 * d;  // through the origin, on the top face
    ray.direction = d;

    // Snell's cosine sqrt(1 − η²·sin²θ) is ill-conditioned at grazing exits: a rounding of u in
    // the argument k moves it by u/(2·sqrt k). So directions are compared to within a few u
    // times η²/cos θi (the exit's cosine is cos θi), not to a fixed 1e-15.
    const double u = std::numeric_limits<double>::epsilon() / 2;
    const double direction_tol = 8 * u * c.ior * c.ior / std::cos(ti);

    const auto top = r.intersect(ray, 0, 0);
    ASSERT_TRUE(top);
    EXPECT_EQ(top->index, 0);
    const ref::Children<double> in = r.children(ray, *top);
    ASSERT_TRUE(in.transmitted);
    EXPECT_FALSE(in.total_internal_reflection);
    EXPECT_FALSE(in.mirror);  // kr = 0 and no TIR: no mirror ray

    // Inside: sin θr = sin θi / n, still going down.
    const double tr = std::asin(std::sin(ti) / c.ior);
    const glm::dvec3 inside = in.transmitted->ray.direction;
    EXPECT_NEAR(inside.x, std::sin(tr), direction_tol);
    EXPECT_NEAR(inside.y, -std::cos(tr), direction_tol);
    EXPECT_NEAR(inside.z, 0.0, direction_tol);

    const auto bottom = r.intersect(in.transmitted->ray, 0, 0);
    ASSERT_TRUE(bottom);
    EXPECT_EQ(bottom->index, 1);
    EXPECT_NEAR(bottom->point.x, c.thickness * std::tan(tr), 1e-13);
    const ref::Children<double> out = r.children(in.transmitted->ray, *bottom);
    ASSERT_TRUE(out.transmitted);
    const glm::dvec3 exit = out.transmitted->ray.direction;
    // Parallel to the incoming ray...
    EXPECT_NEAR(exit.x, d.x, direction_tol);
    EXPECT_NEAR(exit.y, d.y, direction_tol);
    EXPECT_NEAR(exit.z, d.z, direction_tol);
    // ...and shifted sideways by t·sin(θi − θr)/cos θr: the distance between the two lines.
    const glm::dvec3 p = bottom->point;
    const double lateral = glm::length(p - glm::dot(p, d) * d);  // from p to the incoming line
    EXPECT_NEAR(lateral, c.thickness * std::sin(ti - tr) / std::cos(tr), 1e-13);
}

INSTANTIATE_TEST_SUITE_P(Angles, GlassSlab,
                         testing::Values(SlabCase{0, 1.5, 1}, SlabCase{10, 1.5, 1}, SlabCase{30, 1.5, 1},
                                         SlabCase{45, 1.5, 0.25}, SlabCase{60, 1.5, 1}, SlabCase{75, 1.33, 2},
                                         SlabCase{85, 2.42, 1}, SlabCase{30, 1.0001, 1}));

struct CriticalCase {
    double ior;
    double ior_outside;
};

class CriticalAngle : public testing::TestWithParam<CriticalCase> {};

TEST_P(CriticalAngle, SeparatesRefractionFromTotalInternalReflection) {
    const CriticalCase& c = GetParam();
    // One interface y = 0 with the glass below (the normal points out, up); the ray comes from
    // inside, so it meets the back face: leaving, eta = ior/ior_outside.
    Scene s;
    Material m = glass(c.ior, 0.7, Color(0.2));
    m.ior_outside = c.ior_outside;
    s.materials = {m};
    s.planes = {test::plane({0, 0, 0}, {0, 1, 0}, 0)};
    ref::Renderer<double> r(s);
    const double critical = std::asin(c.ior_outside / c.ior);

    for (double delta : {-1e-6, 1e-6}) {
        const double t = critical + delta;
        ref::Ray<double> ray;
        ray.direction = {std::sin(t), std::cos(t), 0.0};
        ray.origin = -2.0 * ray.direction;
        const auto hit = r.intersect(ray, 0, 0);
        ASSERT_TRUE(hit);
        const ref::Children<double> k = r.children(ray, *hit);
        ASSERT_TRUE(k.mirror);
        // Seed rule for Refractive: mirror (1 − kt)·kr = 0.06, transmitted kt = 0.7.
        if (delta < 0) {
            EXPECT_FALSE(k.total_internal_reflection);
            ASSERT_TRUE(k.transmitted);
            EXPECT_NEAR(k.mirror->weight.r, 0.3 * 0.2, 1e-15);
            EXPECT_NEAR(k.transmitted->weight.r, 0.7, 1e-15);
            // Just inside the critical angle the refracted ray grazes the surface.
            EXPECT_GT(k.transmitted->ray.direction.y, 0.0);
            EXPECT_LT(k.transmitted->ray.direction.y, 0.01);
        } else {
            EXPECT_TRUE(k.total_internal_reflection);
            EXPECT_FALSE(k.transmitted);
            EXPECT_NEAR(k.mirror->weight.r, 0.3 * 0.2 + 0.7, 1e-15);  // one ray, both shares
            EXPECT_LT(k.mirror->ray.direction.y, 0.0);                // back into the glass
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Indices, CriticalAngle,
                         testing::Values(CriticalCase{1.5, 1.0}, CriticalCase{1.33, 1.0}, CriticalCase{2.42, 1.0},
                                         CriticalCase{1.5, 1.33}));

TEST(Refraction, EnteringUsesOutsideOverInside) {
    // From outside at 30° into ior 1.5 within water (1.33): sin θr = 1.33·sin 30° / 1.5.
    Scene s;
    Material m = glass(1.5, 1.0);
    m.ior_outside = 1.33;
    s.materials = {m};
    s.spheres = {Sphere{{0, 0, 0}, 1.0, 0}};
    ref::Renderer<double> r(s);
    const double ti = radians(30);
    ref::Ray<double> ray;  // towards the sphere's top (0, 1, 0), at θi from its normal
    ray.direction = {-std::sin(ti), -std::cos(ti), 0};
    ray.origin = glm::dvec3(0, 1, 0) - 4.0 * ray.direction;
    const auto hit = r.intersect(ray, 0, 0);
    ASSERT_TRUE(hit);
    const auto k = r.children(ray, *hit);
    ASSERT_TRUE(k.transmitted);
    const double sin_r = glm::length(glm::cross(k.transmitted->ray.direction, glm::dvec3(hit->geometric_normal)));
    EXPECT_NEAR(sin_r, 1.33 * std::sin(ti) / 1.5, 1e-12);
}

// ---- the ray tree: depth limit, cut-off, counters --------------------------------------------
// Two mirrors facing each other, the camera between them looking at one along the normal: every
// ray bounces back and forth until the depth limit. Each hit's local colour is Ka·Ia = c.
Scene hall_of_mirrors(double kr, int max_depth, double cutoff) {
    Scene s;
    Material m = test::plain(Color(0.25), Color(0.0));
    m.kr = Color(kr);
    s.materials = {m};
    s.planes = {test::plane({0, 0, -1}, {0, 0, 1}, 0), test::plane({0, 0, 1}, {0, 0, -1}, 0)};
    s.ambient = Color(1.0);
    s.max_depth = max_depth;
    s.cutoff = cutoff;
    s.camera.eye = {0, 0, 0};
    s.camera.look_at = {0, 0, -1};
    s.camera.width = s.camera.height = 1;
    return s;
}

class DepthLimit : public testing::TestWithParam<int> {};

TEST_P(DepthLimit, CountsTheEyeRayAsOneAndStopsThere) {
    const int depth = GetParam();
    const double kr = 0.5;
    ref::Renderer<double> r(hall_of_mirrors(kr, depth, 0.0));
    ref::RayCounts counts;
    const Color c = r.render_pixel(0, 0, &counts);
    EXPECT_EQ(counts.eye, 1u);
    EXPECT_EQ(counts.reflected, static_cast<std::uint64_t>(depth - 1));
    EXPECT_EQ(counts.refracted, 0u);
    // I = c·(1 + kr + ... + kr^(depth−1)); the ray past the limit contributes black.
    const double want = 0.25 * (1.0 - std::pow(kr, depth)) / (1.0 - kr);
    EXPECT_NEAR(c.r, want, 1e-15);
}

INSTANTIATE_TEST_SUITE_P(Depths, DepthLimit, testing::Values(1, 2, 3, 5, 8));

TEST(CutOff, StopsRaysWhoseAccumulatedWeightFallsBelowIt) {
    // kr = 0.5: accumulated weights 0.5, 0.25, 0.125...; a cut-off of 0.2 keeps the first two.
    ref::Renderer<double> r(hall_of_mirrors(0.5, 10, 0.2));
    ref::RayCounts counts;
    const Color c = r.render_pixel(0, 0, &counts);
    EXPECT_EQ(counts.reflected, 2u);
    EXPECT_NEAR(c.r, 0.25 * (1 + 0.5 + 0.25), 1e-15);
    // Exactly at the cut-off the ray is still traced (>= cutoff).
    ref::Renderer<double> at(hall_of_mirrors(0.5, 10, 0.25));
    ref::RayCounts at_counts;
    at.render_pixel(0, 0, &at_counts);
    EXPECT_EQ(at_counts.reflected, 2u);
}

TEST(RayTree, ZeroWeightChannelsSpawnNothingOnceAllAreZero) {
    // A red mirror seen through a green filter: the accumulated weight (0,1,0)·(1,0,0) = 0.
    Scene s = hall_of_mirrors(0.0, 5, 0.0);
    s.materials[0].kr = Color(1, 0, 0);
    ref::Renderer<double> r(s);
    const ref::Ray<double> ray = r.camera_ray(0.5, 0.5);
    ref::RayCounts counts;
    r.trace(ray, 1, Color(0, 1, 0), 0, 0, &counts);
    EXPECT_EQ(counts.reflected, 0u);
    r.trace(ray, 1, Color(0.5, 1, 0), 0, 0, &counts);
    EXPECT_EQ(counts.reflected, 4u);
}

TEST(RayTree, TotalInternalReflectionCountsAsReflected) {
    // A ray trapped in a glass slab by TIR bounces between its faces until the depth limit.
    Scene s;
    Material m = glass(1.5, 1.0);
    s.materials = {m};
    s.planes = {test::plane({0, 0, 0}, {0, 1, 0}, 0), test::plane({0, -1, 0}, {0, -1, 0}, 0)};
    s.max_depth = 6;
    ref::Renderer<double> r(s);
    ref::Ray<double> ray;
    ray.origin = {0, -0.5, 0};
    ray.direction = glm::normalize(glm::dvec3(1, 0.5, 0));  // 63° from the normal: past 41.8°
    ref::RayCounts counts;
    r.trace(ray, 1, Color(1.0), 0, 0, &counts);
    EXPECT_EQ(counts.reflected, 5u);
    EXPECT_EQ(counts.refracted, 0u);
}

}  // namespace
}  // namespace luz
