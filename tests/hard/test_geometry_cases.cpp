// Hard geometric cases, on the kernels (stage kernels on the device) and on the reference:
//   - spheres: radius 1e-4 seen from distance 1, radius 1 seen from 1e5, the camera inside a
//     sphere: both hit, t within the derived bound of the exact value (tests/util/bounds.h), the
//     reference to 1e-12 of it;
//   - rays with NaN or Inf components terminate: closest and any hit report nothing, shading a
//     miss gives the (finite) background, the reference's trace() returns black and counts them;
//   - a sphere whose squares overflow float: a finite film, and the reference's image.
#include "hard_support.h"

#include "scene/features.h"
#include "util/bounds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace luz {
namespace {

using V3 = glm::dvec3;

struct SphereCase {
    const char* name;
    V3 centre;
    double radius;
    V3 eye;  // rays start here...
    bool from_inside;
};

class ExtremeSpheres : public ::testing::TestWithParam<SphereCase> {};

void PrintTo(const SphereCase& c, std::ostream* os) { *os << c.name; }

TEST_P(ExtremeSpheres, TWithinTheDerivedBound) {
    const SphereCase& c = GetParam();
    Scene scene;
    scene.materials.push_back(Material{});
    Sphere s;
    s.centre = c.centre;
    s.radius = c.radius;
    scene.spheres.push_back(s);
    validate_scene(scene);
    scene = test::float_exact(scene);
    const Sphere& sf = scene.spheres[0];
    const KernelRenderer kr(test::test_device(), scene, test::stage_settings());
    const test::StageRunner st(kr);
    const ref::Renderer<double> rd(scene);
    test::Rng rng(5);
    // ...aimed at points over the whole disc the sphere shows (grazing ones included), or in
    // every direction from inside.
    std::vector<test::TestRay> rays;
    while (rays.size() < 20000) {
        // Half over the disc, half near its rim (r·(1 − 10^-k), k = 2..7: grazing).
        const double rim =
            rays.size() % 2 ? std::sqrt(test::uniform(rng, 0, 1)) : 1 - std::pow(10.0, -test::uniform(rng, 2, 7));
        const V3 to_eye = glm::normalize(c.eye - sf.centre);
        V3 across = glm::cross(to_eye, test::unit_vector(rng));
        across = glm::length(across) > 1e-6 ? glm::normalize(across) : V3(0, 1, 0);
        V3 target = sf.centre + across * (sf.radius * rim);
        if (c.from_inside) target = c.eye + test::unit_vector(rng);
        rays.push_back(test::make_ray(c.eye, target - c.eye));
    }
    std::vector<LuzRay> dev;
    for (const test::TestRay& r : rays) dev.push_back(r.device());
    const std::vector<LuzHit> hits = st.closest(dev);
    std::size_t both = 0, band = 0, failures = 0;
    double worst = 0, worst_rel = 0;
    std::ostringstream bad;
    bad.precision(9);
    for (std::size_t i = 0; i < rays.size(); ++i) {
        const test::bounds::Exact e = test::bounds::sphere({rays[i].o, rays[i].d, 0.0, 1e300}, sf.centre, sf.radius);
        const std::optional<ref::Hit<double>> h = rd.intersect(test::reference_ray(rays[i]), 0, 0);
        if (e.in_band) {
            ++band;
            continue;
        }
        EXPECT_EQ(hits[i].prim >= 0, e.hit) << "ray " << i;
        EXPECT_EQ(h.has_value(), e.hit) << "ray " << i;
        if (!e.hit || hits[i].prim < 0 || !h) continue;
        ++both;
        const double err = std::fabs(double(hits[i].t) - e.t);
        worst = std::max(worst, err / e.t_error);
        worst_rel = std::max(worst_rel, err / e.t);
        if (err > e.t_error && ++failures <= 5)
            bad << "\n  t " << hits[i].t << " vs exact " << e.t << ", bound " << e.t_error;
        EXPECT_NEAR(h->t, e.t, 1e-12 * e.t + 1e-300);
    }
    EXPECT_EQ(failures, 0u) << c.name << bad.str();
    EXPECT_GT(both, rays.size() / 2);
    std::printf(
        "%s: %zu hits compared, %zu rays in the silhouette band; worst t error %.3g of its bound (relative %.3g)\n",
        c.name, both, band, worst, worst_rel);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ExtremeSpheres,
    ::testing::Values(SphereCase{"tiny_radius_1em4_at_distance_1", {0.3, -0.2, 0.1}, 1e-4, {0.3, -0.2, 1.1}, false},
                      SphereCase{"radius_1_at_distance_1e5", {1e5, 2e5, -1e5}, 1.0, {1e5, 2e5, 0}, false},
                      SphereCase{"camera_inside", {0.2, 0.1, -0.3}, 2.0, {0.5, 0.6, 0.1}, true},
                      SphereCase{"camera_inside_far", {1e4, 0, 0}, 50.0, {1e4 + 10, 5, 0}, true}),
    [](const ::testing::TestParamInfo<SphereCase>& p) { return std::string(p.param.name); });

// ---- NaN and Inf rays ------------------------------------------------------------------------

TEST(NonFiniteRays, TerminateAndShadeTheBackground) {
    const Scene scene = [] {
        Scene s = load_scene(test::source_path("scenes/default.json"));
        s.camera.width = 32;
        s.camera.height = 24;
        validate_scene(s);
        return s;
    }();
    const KernelRenderer kr(test::test_device(), scene, test::stage_settings());
    const test::StageRunner st(kr);
    const ref::Renderer<double> rd(scene);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    std::vector<LuzRay> rays;
    for (const float bad : {nan, inf, -inf})
        for (int k = 0; k < 6; ++k) {
            LuzRay r;
            float o[3] = {0.0f, 1.0f, 5.0f}, d[3] = {0.0f, -0.2f, -1.0f};
            (k < 3 ? o : d)[k % 3] = bad;
            r.origin = make_float4(o[0], o[1], o[2], 0.0f);
            r.direction = make_float4(d[0], d[1], d[2], INFINITY);
            rays.push_back(r);
        }
    {
        LuzRay zero;  // a zero direction
        zero.origin = make_float4(0, 1, 5, 0);
        zero.direction = make_float4(0, 0, 0, INFINITY);
        rays.push_back(zero);
        LuzRay nan_range = zero;  // a NaN interval
        nan_range.direction = make_float4(0, -0.2f, -1, nan);
        rays.push_back(nan_range);
    }
    const std::vector<LuzHit> hits = st.closest(rays);
    const std::vector<int> any = st.any(rays);
    const test::ShadeResult shaded = st.shade(rays, hits);
    for (std::size_t i = 0; i < rays.size(); ++i) {
        EXPECT_LT(hits[i].prim, 0) << "ray " << i;
        EXPECT_EQ(any[i], 0) << "ray " << i;
        EXPECT_TRUE(std::isfinite(shaded.colours[i].x) && std::isfinite(shaded.colours[i].y) &&
                    std::isfinite(shaded.colours[i].z))
            << "ray " << i;
        EXPECT_FLOAT_EQ(shaded.colours[i].x, float(scene.background.r)) << "ray " << i;
    }
    EXPECT_EQ(shaded.counters[LUZ_COUNT_SHADOW], 0u);
    // The reference: black, counted as invalid, never NaN.
    for (std::size_t i = 0; i + 1 < rays.size(); ++i) {
        ref::Ray<double> r;
        r.origin = test::xyz(rays[i].origin);
        r.direction = test::xyz(rays[i].direction);
        ref::RayCounts counts;
        const Color c = rd.trace(r, 1, Color(1.0), 0, 0, &counts);
        EXPECT_EQ(c, Color(0.0)) << "ray " << i;
        EXPECT_EQ(counts.invalid, 1u) << "ray " << i;
    }
}

// A sphere whose numbers overflow float in the kernels' arithmetic: r² = 6.25e38 and |o − c|² =
// 9e38, both over FLT_MAX = 3.4e38, though r and c are floats.
Scene overflowing_scene() {
    Scene s;
    s.materials.push_back(test::diffuse(Color(0.6)));
    Sphere big;
    big.centre = {0, 0, -3e19};
    big.radius = 2.5e19;
    s.spheres.push_back(big);
    s.lights.push_back(test::point_light({1e19, 1e19, 1e19}, Color(1)));
    s.camera.width = 24;
    s.camera.height = 16;
    validate_scene(s);
    return s;
}

// The film stays finite with no bad sample (the overflow must not turn into NaN or Inf colours).
TEST(NonFiniteRays, OverflowingSceneGivesAFiniteFilm) {
    const Scene s = overflowing_scene();
    KernelRenderer kr(test::test_device(), s, test::test_settings());
    test::checked_render(kr);
    test::checked_reference(ref::Renderer<double>(s));
}

// The sphere fills the frame (the reference, in double, sees it in every pixel), and the kernels
// render it as the reference does. Their squares overflow float (Inf − Inf), so the feature
// analysis gives the scene spheres in double (scene/features.h, geom/sphere_fp64.h); and the
// light, 2e19 away, is found by a length that does not square 2e19 in float (light_direction,
// stages/shade.h: before, |d|² overflowed, the light was at an infinite distance and nothing
// was lit: a known failure until then).
TEST(NonFiniteRays, OverflowingSphereIsSeen) {
    const Scene s = overflowing_scene();
    ASSERT_TRUE(analyse_features(s).sphere_fp64) << "the analysis must see the overflowing squares";
    KernelRenderer kr(test::test_device(), s, test::test_settings());
    const Image k = test::checked_render(kr), r = test::checked_reference(ref::Renderer<double>(s));
    std::size_t reference_lit = 0, kernel_lit = 0;
    float worst = 0;
    for (std::size_t i = 0; i < k.rgb.size(); i += 3) {
        reference_lit += r.rgb[i] > 0;
        kernel_lit += k.rgb[i] > 0;
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(k.rgb[i + c] - r.rgb[i + c]));
    }
    EXPECT_EQ(reference_lit, k.rgb.size() / 3) << "the reference sees the sphere everywhere";
    EXPECT_EQ(kernel_lit, reference_lit);
    // A diffuse sphere under one light, no edge, no shadow and no fragile decision in the frame:
    // the kernels' float shading is within 1/255 of the double reference, as everywhere else.
    EXPECT_LE(worst, 1.0f / 255) << "the largest difference from the reference";
    std::printf(
        "the kernels see the overflowing sphere in %zu of %zu pixels, the reference in %zu; largest difference %g\n",
        kernel_lit, k.rgb.size() / 3, reference_lit, double(worst));
}

}  // namespace
}  // namespace luz
