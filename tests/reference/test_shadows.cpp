// Shadows: an area light's penumbra against similar triangles, transparent occluders (kt per
// surface crossed, kt·Ot when filtered, one counted segment per stretch), opaque_shadows.
#include "builders.h"

#include <cmath>

namespace luz {
namespace {

// The Hammersley points of scene.h, written out again here: s_i = (i + 0.5)/N along edge_u.
double hammersley_s(int i, int n) { return (i + 0.5) / n; }

// A floor y = 0 (Kd = 1, nothing else), a rectangular light of width w at height H centred over
// x = 0, and an opaque half-plane at height h covering x < 0 (two big triangles): the edge of
// its shadow runs along z.
struct Penumbra {
    double w, h, H;
    int n;
};

Scene penumbra_scene(const Penumbra& p) {
    Scene s;
    s.materials = {test::plain(Color(0.0), Color(1.0)), test::plain(Color(0.0), Color(0.0))};
    s.planes = {test::plane({0, 0, 0}, {0, 1, 0}, 0)};
    Mesh blocker;
    blocker.material = 1;
    test::add_quad(blocker, {-100, p.h, -100}, {-100, p.h, 100}, {0, p.h, 100}, {0, p.h, -100});
    s.meshes = {blocker};
    Light l;
    l.kind = LightKind::Rectangle;
    l.position = {-p.w / 2, p.H, -p.w / 2};
    l.edge_u = {p.w, 0, 0};
    l.edge_v = {0, 0, p.w};
    l.samples = p.n;
    l.intensity = Color(double(p.n));  // each sample point carries Il/N = 1
    s.lights = {l};
    return s;
}

double floor_value(const ref::Renderer<double>& r, double x) {
    const glm::dvec3 target(x, 0, 0);
    const ref::Ray<double> ray = test::ray_towards(target, target + glm::dvec3(0, 0.5, 0.001));
    const auto hit = r.intersect(ray, 0, 0);
    EXPECT_TRUE(hit && hit->kind == ref::Kind::Plane);
    return hit ? r.shade_local(ray, *hit, 0, 0, nullptr).r : -1.0;
}

class AreaLight : public testing::TestWithParam<Penumbra> {};

TEST_P(AreaLight, EachSampleIsSeenWhereSimilarTrianglesSay) {
    const Penumbra& p = GetParam();
    ref::Renderer<double> r(penumbra_scene(p));
    // The sample at x_l is visible from the floor point x when the segment between them crosses
    // the blocker's height to the right of its edge: x + (x_l − x)·h/H > 0.
    for (double x = -2.0; x <= 2.0; x += 0.0371) {
        double want = 0;
        for (int i = 0; i < p.n; ++i) {
            const double xl = -p.w / 2 + hammersley_s(i, p.n) * p.w;
            const double crossing = x + (xl - x) * p.h / p.H;
            ASSERT_GT(std::abs(crossing), 1e-9) << "the grid puts a sample on the shadow's edge: move it";
            if (crossing <= 0) continue;
            // The sample's z is the radical inverse of i; the cosine is that of the exact point.
            std::uint32_t bits = static_cast<std::uint32_t>(i), rev = 0;
            for (int b = 0; b < 32; ++b, bits >>= 1) rev = (rev << 1) | (bits & 1u);
            const double zl = -p.w / 2 + (rev / 4294967296.0) * p.w;
            const glm::dvec3 to = glm::dvec3(xl, p.H, zl) - glm::dvec3(x, 0, 0);
            want += to.y / glm::length(to);  // Kd·<N,L>·(Il/N = 1)
        }
        EXPECT_NEAR(floor_value(r, x), want, 1e-12) << "x = " << x;
    }
}

TEST_P(AreaLight, PenumbraWidthMatchesSimilarTriangles) {
    const Penumbra& p = GetParam();
    ref::Renderer<double> r(penumbra_scene(p));
    // Bisect the renderer's own answer for where the umbra ends (value becomes > 0) and where
    // the penumbra ends (the value no longer changes as x grows: all samples seen).
    auto bisect = [&](double lo, double hi, auto&& is_past) {
        for (int i = 0; i < 60; ++i) {
            const double mid = 0.5 * (lo + hi);
            (is_past(mid) ? hi : lo) = mid;
        }
        return 0.5 * (lo + hi);
    };
    const double umbra_end = bisect(-10.0, 10.0, [&](double x) { return floor_value(r, x) > 0; });
    // Fully lit: all samples seen; compare with the blocker removed.
    Scene open = penumbra_scene(p);
    open.meshes.clear();
    ref::Renderer<double> unblocked(open);
    const double lit_start =
        bisect(-10.0, 10.0, [&](double x) { return floor_value(r, x) == floor_value(unblocked, x); });

    // Similar triangles: the extreme samples x_min, x_max give the umbra end −x_max·h/(H − h)
    // and the lit start −x_min·h/(H − h); the width is (x_max − x_min)·h/(H − h), which tends to
    // w·h/(H − h) as N grows (the samples span w·(1 − 1/N)).
    const double x_min = -p.w / 2 + hammersley_s(0, p.n) * p.w;
    const double x_max = -p.w / 2 + hammersley_s(p.n - 1, p.n) * p.w;
    const double k = p.h / (p.H - p.h);
    EXPECT_NEAR(umbra_end, -x_max * k, 1e-9);
    EXPECT_NEAR(lit_start, -x_min * k, 1e-9);
    EXPECT_NEAR(lit_start - umbra_end, p.w * (1.0 - 1.0 / p.n) * k, 1e-9);
    EXPECT_NEAR(lit_start - umbra_end, p.w * k, p.w * k / p.n + 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Geometries, AreaLight,
                         testing::Values(Penumbra{1.0, 1.0, 3.0, 4}, Penumbra{1.0, 1.0, 3.0, 16},
                                         Penumbra{1.0, 1.0, 3.0, 64}, Penumbra{0.5, 0.5, 4.0, 32},
                                         Penumbra{2.0, 2.0, 2.5, 16}));

TEST(AreaLight, OneSampleIsAPointLightAtTheCentre) {
    Scene s = penumbra_scene({1.0, 1.0, 3.0, 1});
    s.meshes.clear();
    ref::Renderer<double> area(s);
    // Hammersley point 0 is (0.5, 0): the middle of edge_u, at the corner's end of edge_v.
    s.lights = {test::point_light({0, 3, -0.5}, Color(1.0))};
    ref::Renderer<double> point(s);
    for (double x : {-1.0, 0.0, 0.7}) EXPECT_DOUBLE_EQ(floor_value(area, x), floor_value(point, x));
}

// ---- transparent occluders -----------------------------------------------------------------
struct ThroughCase {
    Transparency mode;
    double kt;
    Color ot;
    bool opaque_shadows;
};

class TransparentOccluder : public testing::TestWithParam<ThroughCase> {};

TEST_P(TransparentOccluder, LetsThroughKtPerSurfaceCrossed) {
    const ThroughCase& c = GetParam();
    // A lit floor under a ball (two crossings) and a sheet (one), lit from straight above.
    Scene s;
    Material occluder = test::plain(Color(0.0), Color(0.5));
    occluder.transparency = c.mode;
    occluder.kt = c.kt;
    occluder.ot = c.ot;
    s.materials = {test::plain(Color(0.0), Color(1.0)), occluder};
    s.planes = {test::plane({0, 0, 0}, {0, 1, 0}, 0)};
    s.spheres = {Sphere{{0, 2, 0}, 0.5, 1}};
    Mesh sheet;
    sheet.material = 1;
    test::add_quad(sheet, {-1, 4, -1}, {-1, 4, 1}, {1, 4, 1}, {1, 4, -1});
    s.meshes = {sheet};
    s.lights = {test::point_light({0, 10, 0}, Color(1.0))};
    s.opaque_shadows = c.opaque_shadows;
    ref::Renderer<double> r(s);

    const ref::Ray<double> ray = test::ray_towards(glm::dvec3(0, 0, 0), {3, 1, 0});
    const auto hit = r.intersect(ray, 0, 0);
    ASSERT_TRUE(hit);
    ASSERT_EQ(hit->kind, ref::Kind::Plane);
    ref::RayCounts counts;
    const Color got = r.shade_local(ray, *hit, 0, 0, &counts);

    Color per_crossing(0.0);
    if (!c.opaque_shadows) {
        if (c.mode == Transparency::Interpolated || c.mode == Transparency::Refractive) per_crossing = Color(c.kt);
        if (c.mode == Transparency::Filtered) per_crossing = c.kt * c.ot;
    }
    const Color want = per_crossing * per_crossing * per_crossing;  // ball in, ball out, sheet
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], 1e-15);
    // Segments: floor→ball, inside the ball, ball→sheet, sheet→light, stopping at the first
    // surface that lets nothing through.
    const bool passes = per_crossing.r > 0 || per_crossing.g > 0 || per_crossing.b > 0;
    EXPECT_EQ(counts.shadow, passes ? 4u : 1u);
}

INSTANTIATE_TEST_SUITE_P(Modes, TransparentOccluder,
                         testing::Values(ThroughCase{Transparency::None, 0.5, Color(1.0), false},
                                         ThroughCase{Transparency::Interpolated, 0.5, Color(1.0), false},
                                         ThroughCase{Transparency::Refractive, 0.8, Color(1.0), false},
                                         ThroughCase{Transparency::Filtered, 0.5, Color(1.0, 0.5, 0.0), false},
                                         ThroughCase{Transparency::Filtered, 0.5, Color(0.0), false},
                                         ThroughCase{Transparency::Interpolated, 0.5, Color(1.0), true},
                                         ThroughCase{Transparency::Mask, 0.0, Color(1.0), false}));

TEST(Shadows, OccludedIgnoresSurfacesThatLetLightThrough) {
    Scene s;
    Material glassy = test::plain(Color(0.0), Color(0.0));
    glassy.transparency = Transparency::Interpolated;
    glassy.kt = 0.5;
    s.materials = {glassy, test::plain(Color(0.0), Color(1.0))};
    s.spheres = {Sphere{{0, 0, -3}, 1.0, 0}, Sphere{{0, 0, -6}, 1.0, 1}};
    ref::Renderer<double> r(s);
    ref::Ray<double> ray;
    ray.direction = {0, 0, -1};
    ray.tmax = 4.5;  // reaches the transparent ball only
    EXPECT_FALSE(r.occluded(ray, 0, 0));
    ray.tmax = 5.5;  // and the opaque one's front
    EXPECT_TRUE(r.occluded(ray, 0, 0));
    s.opaque_shadows = true;
    ref::Renderer<double> opaque(s);
    ray.tmax = 4.5;
    EXPECT_TRUE(opaque.occluded(ray, 0, 0));
}

}  // namespace
}  // namespace luz
