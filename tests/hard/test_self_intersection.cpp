// Self-intersection and watertightness, on the device through the stage kernels and on the
// reference, at scales 1e-4, 1, 1e4, 1e6 and translated 1e5 from the origin.
//   - Spawned rays never re-hit their own surface (pbrt-v4's test): random hits on spheres,
//     triangles and a plane; from each, rays in random directions on the side they leave to,
//     starting where each engine starts them (the kernels' integer-ulp offset of
//     kernels/geom/offset.h, computed on the host from the kernels' own header; the reference's
//     error-bound offset); none may hit the primitive it left.
//   - The same shadow mask as the reference: a scene of spheres resting on a floor, a mesh and a
//     box lit by a point light, rendered by both engines; every pixel lit in one and dark in the
//     other must be explained by a geometric decision within the float band — not by the
//     kernels' offset (the probe is told not to excuse it), so acne and light leaks fail — and
//     their number stay under the floors of tests/util/flip_floors.h. With a fixed offset of
//     1e-5 instead, the acne and leaks docs/bench.md documents.
//   - luz_report's offset scene: no more shadow-mask flips than float precision alone makes.
//   - Watertightness: 10^6 rays from inside a closed tetrahedron and a subdivided icosahedron,
//     aimed at their vertices and along their shared edges: zero escapes, on both engines.
#include "../crosscheck/stage_scenes.h"
#include "hard_support.h"

#include "geom/offset.h"           // kernels/: the kernels' spawned-ray origin, compiled as C++
#include "offset.h"                // reference/: the reference's
#include "report/scaled_scenes.h"  // bench/: luz_report's offset scene
#include "util/flip_floors.h"
#include "verify/fragility.h"

#include <cmath>
#include <sstream>

namespace luz {
namespace {

using V3 = glm::dvec3;

struct Scale {
    const char* name;
    double scale;
    double shift;
};

const Scale kScales[] = {
    {"scale_1em4", 1e-4, 0}, {"scale_1", 1, 0}, {"scale_1e4", 1e4, 0}, {"scale_1e6", 1e6, 0}, {"shifted_1e5", 1, 1e5}};

V3 place(const Scale& s, V3 p) { return p * s.scale + V3(s.shift); }

// Spheres resting on a floor (contact points), a small icosphere mesh and a box on it.
Scene contact_scene(const Scale& s) {
    Scene scene;
    scene.materials = {test::diffuse(Color(0.7, 0.7, 0.6)), test::diffuse(Color(0.7, 0.3, 0.2)),
                       test::diffuse(Color(0.2, 0.5, 0.7))};
    scene.ambient = Color(0.15);
    scene.planes.push_back(test::make_plane(place(s, {0, 0, 0}), {0, 1, 0}, 0));
    for (const auto& [c, r] :
         {std::pair{V3(-1.2, 0.5, 0), 0.5}, std::pair{V3(0.1, 0.25, 0.6), 0.25}, std::pair{V3(1.3, 0.8, -0.4), 0.8}}) {
        Sphere sp;
        sp.centre = place(s, c);
        sp.radius = r * s.scale;
        sp.material = 1;
        scene.spheres.push_back(sp);
    }
    Mesh ico = test::icosphere({0, 0, 0}, 1, 2);
    for (V3& p : ico.positions) p = place(s, p * 0.35 + V3(0.2, 0.35, -1.0));
    ico.material = 2;
    scene.meshes.push_back(ico);
    Mesh box;  // a unit box on the floor
    const V3 lo(-0.4, 0, 1.0), hi(0.2, 0.6, 1.6);
    for (int i = 0; i < 8; ++i)
        box.positions.push_back(place(s, {i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z}));
    box.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                     {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
    box.material = 2;
    scene.meshes.push_back(box);
    scene.lights.push_back(test::point_light(place(s, {2.5, 4, 2}), Color(1.0)));
    scene.camera.eye = place(s, {0, 2.2, 4.5});
    scene.camera.look_at = place(s, {0, 0.3, 0});
    scene.camera.fov_y_deg = 45;
    scene.camera.width = 128;
    scene.camera.height = 96;
    validate_scene(scene);
    return test::float_exact(scene);
}

class SelfIntersection : public ::testing::TestWithParam<Scale> {};

void PrintTo(const Scale& s, std::ostream* os) { *os << s.name; }

// The kernels' hit point and error bound (kernels/stages/surface.h's rules) and their spawned
// origin for direction dir.
struct KernelSpawn {
    V3 point, normal;
    V3 origin(const V3& err, const V3& dir) const {
        const float3 o = spawn_origin(make_float3(float(point.x), float(point.y), float(point.z)),
                                      make_float3(float(normal.x), float(normal.y), float(normal.z)),
                                      make_float3(float(err.x), float(err.y), float(err.z)),
                                      make_float3(float(dir.x), float(dir.y), float(dir.z)));
        return {o.x, o.y, o.z};
    }
};

TEST_P(SelfIntersection, SpawnedRaysNeverReHitTheirSurface) {
    const Scale& sc = GetParam();
    const Scene scene = contact_scene(sc);
    // The stages, in the program ShadowMaskMatchesTheReference renders this scene with.
    const KernelRenderer kr(test::test_device(), scene, test::full_program_settings());
    const test::StageRunner st(kr);
    const ref::Renderer<double> rd(scene);
    const DeviceScene& ds = kr.device_scene();
    // Spheres in double (geom/sphere_fp64.h) where the scene needs it and the device has fp64.
    const bool sphere_fp64 = kr.program().options.find("LUZ_SPHERE_FP64") != std::string::npos;
    test::Rng rng(7);

    // Rays at the scene from around it: their hits are the starting points.
    const test::RaySet first = test::random_rays(scene, 20000, 11);
    std::vector<LuzRay> in;
    for (const test::TestRay& r : first.rays) in.push_back(r.device());
    const std::vector<LuzHit> hits = st.closest(in);
    std::vector<LuzRay> spawned;
    std::vector<int> from;
    std::size_t kernel_rehits = 0, reference_rehits = 0, reference_spawned = 0;
    for (std::size_t i = 0; i < hits.size(); ++i) {
        const LuzHit& h = hits[i];
        if (h.prim < 0) continue;
        const test::TestRay& r = first.rays[i];
        const int kind = h.prim & 3, idx = h.prim >> 2;
        // surface_at: the point, the geometric normal and the point's error bound (geom/offset.h).
        float3 p, n, err;
        const float3 o = make_float3(float(r.o.x), float(r.o.y), float(r.o.z)),
                     d = make_float3(float(r.d.x), float(r.d.y), float(r.d.z));
        if (kind == LUZ_KIND_SPHERE) {
            const float4 s = ds.sphere(std::size_t(idx));
            const float3 c = make_float3(s.x, s.y, s.z);
            if (sphere_fp64) {  // geom/sphere_fp64.h's sphere_point_fp64, in double
                const V3 cd(c.x, c.y, c.z);
                const V3 v = V3(o.x, o.y, o.z) + V3(d.x, d.y, d.z) * double(h.t) - cd;
                const V3 nd = v * (1.0 / std::sqrt(glm::dot(v, v))), pd = cd + nd * double(s.w);
                n = make_float3(float(nd.x), float(nd.y), float(nd.z));
                p = make_float3(float(pd.x), float(pd.y), float(pd.z));
                err = sphere_fp64_point_error(p, n, s.w);
            } else {
                n = safe_normalize3(o + d * h.t - c);
                p = c + n * s.w;
                err = sphere_point_error(p, n, s.w);
            }
        } else if (kind == LUZ_KIND_TRIANGLE) {
            const LuzTriangle t = ds.triangle(std::size_t(idx));
            const float3 p0 = f4_xyz(t.p0), p1 = f4_xyz(t.p1), p2 = f4_xyz(t.p2);
            p = p0 * (1.0f - h.u - h.v) + p1 * h.u + p2 * h.v;
            err = triangle_point_error(p0, p1, p2);
            n = safe_normalize3(cross3(p1 - p0, p2 - p0));
        } else if (kind == LUZ_KIND_PLANE) {
            const LuzPlane& pl = ds.planes[std::size_t(idx)];
            n = f4_xyz(pl.normal);
            const float3 q = o + d * h.t;
            p = q - n * (dot3(n, q) - pl.normal.w);
            err = plane_point_error(p);
        } else {
            continue;
        }
        const V3 pn(n.x, n.y, n.z);
        // A sphere met from inside is met again on its far side by any ray that stays inside:
        // only hits from outside count there (pbrt's test does the same). Flat primitives can
        // be left on either side.
        if (kind == LUZ_KIND_SPHERE && glm::dot(pn, r.d) > 0) continue;
        const V3 facing = glm::dot(pn, r.d) < 0 ? pn : -pn;  // the side the ray came from
        for (int k = 0; k < 4; ++k) {
            V3 dir = test::unit_vector(rng);
            if (glm::dot(dir, facing) < 0) dir = -dir;  // leaving on the ray's side
            const KernelSpawn ks{{p.x, p.y, p.z}, pn};
            const V3 origin = ks.origin({err.x, err.y, err.z}, dir);
            const test::TestRay t = test::make_ray(origin, dir);
            spawned.push_back(t.device());
            from.push_back(h.prim);
        }
        // The reference from its own hit on the same ray.
        const std::optional<ref::Hit<double>> rh = rd.intersect(test::reference_ray(r), 0, 0);
        if (!rh || (rh->kind == ref::Kind::Sphere && glm::dot(rh->geometric_normal, r.d) > 0)) continue;
        const V3 rf = glm::dot(rh->geometric_normal, r.d) < 0 ? rh->geometric_normal : -rh->geometric_normal;
        for (int k = 0; k < 4; ++k) {
            V3 dir = test::unit_vector(rng);
            if (glm::dot(dir, rf) < 0) dir = -dir;
            ref::Ray<double> out;
            out.origin = ref::offset_origin(rh->point, rh->error, rh->geometric_normal, dir);
            out.direction = dir;
            ++reference_spawned;
            const std::optional<ref::Hit<double>> again = rd.intersect(out, 0, 0);
            if (again && again->kind == rh->kind && again->index == rh->index) ++reference_rehits;
        }
    }
    const std::vector<LuzHit> second = st.closest(spawned);
    std::ostringstream bad;
    for (std::size_t i = 0; i < second.size(); ++i)
        if (second[i].prim == from[i] && ++kernel_rehits <= 5)
            bad << "\n  prim " << from[i] << " re-hit at t " << second[i].t << " from (" << spawned[i].origin.x << ", "
                << spawned[i].origin.y << ", " << spawned[i].origin.z << ")";
    EXPECT_EQ(kernel_rehits, 0u) << sc.name << ": " << kernel_rehits << " of " << spawned.size()
                                 << " spawned rays re-hit:" << bad.str();
    EXPECT_EQ(reference_rehits, 0u) << sc.name << ": reference, " << reference_rehits << " of " << reference_spawned;
    std::printf("%s: %zu kernel spawned rays, %zu re-hits; %zu reference spawned rays, %zu re-hits\n", sc.name,
                spawned.size(), kernel_rehits, reference_spawned, reference_rehits);
}

// Lit or in shadow, per pixel, in an image against the double reference's: a pixel is lit where
// its colour exceeds the ambient term of what it shows (Ka·Ia) by more than float noise. Where
// the masks differ, the reference's tree may have a geometric decision within the float band
// (the probe without its allowance for the kernels' offset): then the difference is fragile;
// otherwise it is acne (lit in the reference, dark in the image) or a leak (the other way).
struct MaskFlips {
    std::size_t hits = 0, lit = 0, fragile = 0, differ = 0, acne = 0, leaks = 0;
    std::string first;  // the first unexplained pixels, for a failure message
    std::size_t unexplained() const { return acne + leaks; }
};

MaskFlips shadow_mask_flips(const Scene& scene, const Image& image, const Image& reference,
                            const FragilityProbe& probe) {
    const ref::Renderer<double>& rd = probe.reference();
    MaskFlips m;
    std::ostringstream list;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::optional<ref::Hit<double>> h = rd.intersect(rd.camera_ray(x + 0.5, y + 0.5), x, y);
            if (!h) continue;
            ++m.hits;
            const bool fragile = probe.pixel(x, y).fragile();
            m.fragile += fragile;
            const Color ambient = scene.materials[std::size_t(h->material)].ka * scene.ambient;
            auto is_lit = [&](const float* c) {
                return std::max({c[0] - ambient.r, c[1] - ambient.g, c[2] - ambient.b}) > 1e-5;
            };
            const bool kl = is_lit(image.pixel(x, y)), rl = is_lit(reference.pixel(x, y));
            m.lit += rl;
            if (kl == rl) continue;
            ++m.differ;
            if (fragile) continue;
            (kl ? m.leaks : m.acne) += 1;
            if (m.unexplained() <= 8)
                list << "\n  (" << x << ", " << y << ") " << (kl ? "lit only here (a leak)" : "dark only here (acne)");
        }
    m.first = list.str();
    return m;
}

ProbeOptions without_the_kernels_offset() {
    ProbeOptions strict;
    strict.explain_kernel_offset = false;
    return strict;
}

// The kernels' mask against the reference's: no acne and no leak pixel, and under both floors of
// tests/util/flip_floors.h: no more differing pixels than half the fragile ones (unbiased
// rounding), and no more than the float reference's own (float precision alone).
TEST_P(SelfIntersection, ShadowMaskMatchesTheReference) {
    const Scale& sc = GetParam();
    const Scene scene = contact_scene(sc);
    // The program SpawnedRaysNeverReHitTheirSurface builds for this scene (with the stages):
    // one cold build for the two tests instead of two.
    KernelRenderer kr(test::test_device(), scene, test::full_program_settings());
    const Image k = test::checked_render(kr);
    const FragilityProbe probe(scene, without_the_kernels_offset());
    const Image r = test::checked_reference(probe.reference());
    const MaskFlips m = shadow_mask_flips(scene, k, r, probe);
    const MaskFlips f = shadow_mask_flips(scene, ref::Renderer<float>(scene).render(), r, probe);
    auto images = [&] { return test::save_comparison("hard", std::string("shadow-mask-") + sc.name, k, r); };
    EXPECT_EQ(m.unexplained(), 0u) << sc.name << ": " << m.acne << " acne and " << m.leaks << " leak pixels of "
                                   << m.differ << " that differ"
                                   << " (docs/crosscheck.md, \"Self-intersection\", has the cause found so far):"
                                   << m.first << "\n  " << images();
    EXPECT_TRUE(test::within_band_floor(m.differ, m.fragile))
        << sc.name << ": " << m.differ << " pixels differ, more than half of the " << m.fragile
        << " fragile ones allow (" << test::band_floor(m.fragile) << "): a bias, not rounding\n  " << images();
    EXPECT_TRUE(test::within_precision_floor(m.differ, f.differ))
        << sc.name << ": " << m.differ << " pixels differ, the float reference's " << f.differ
        << " (float precision alone)\n  " << images();
    std::printf(
        "%s: %zu lit pixels, %zu fragile; %zu differ, %zu unexplained (%zu acne, %zu leaks); the float reference: %zu "
        "differ\n",
        sc.name, m.lit, m.fragile, m.differ, m.unexplained(), m.acne, m.leaks, f.differ);
}

// KernelConfig::fixed_offset (luz_report's knob) moves every spawned origin by a fixed distance
// instead of the robust offset. 1e-5 is right at scale 1 only. At 1e-4, where the objects are
// 2.5e-5 to 8e-5 across, it starts past thin occluders (leaks). Above scale 1 it is below a hit
// point's own float error (γ(2)·|p|, 1e-3 at 1e4), so a shadow ray can start inside its surface:
// that was acne (docs/bench.md) until spawned rays skipped the triangle they leave (Ray::leaves;
// the sphere test rejects roots within its error of t = 0): scaled up, a fixed offset too small
// now shows no acne. Shifted to 1e5 it still does (below).
TEST_P(SelfIntersection, FixedOffsetHasTheDocumentedLeaksAndNoAcne) {
    const Scale& sc = GetParam();
    const Scene scene = contact_scene(sc);
    RenderSettings fixed = test::test_settings();
    fixed.kernel.fixed_offset = 1e-5;
    KernelRenderer kr(test::test_device(), scene, fixed);
    const FragilityProbe probe(scene, without_the_kernels_offset());
    const MaskFlips m =
        shadow_mask_flips(scene, test::checked_render(kr), test::checked_reference(probe.reference()), probe);
    if (sc.scale == 1 && sc.shift == 0) {
        EXPECT_EQ(m.unexplained(), 0u) << "at scale 1 a fixed 1e-5 is as good as the robust offset:" << m.first;
    } else if (sc.scale < 1) {
        EXPECT_GT(m.leaks, 0u) << sc.name << ": 1e-5 is a tenth to a half of the objects here";
    } else if (sc.shift != 0) {
        // Unit-sized objects at 1e5, where an ulp is 0.008: 1e-5 moves no origin at all, and
        // rays re-hit the neighbouring facets of the icosphere and the box (not their own).
        EXPECT_GT(m.acne, 0u) << sc.name << ": 1e-5 is below an ulp of the coordinates here";
    } else {
        EXPECT_EQ(m.acne, 0u) << sc.name
                              << ": 1e-5 is below the hit points' own float error here, but a spawned ray "
                                 "skips the triangle it leaves:"
                              << m.first;
    }
    std::printf("%s, fixed offset 1e-5: %zu differ, %zu acne, %zu leaks\n", sc.name, m.differ, m.acne, m.leaks);
}

INSTANTIATE_TEST_SUITE_P(Scales, SelfIntersection, ::testing::ValuesIn(kScales),
                         [](const ::testing::TestParamInfo<Scale>& p) { return std::string(p.param.name); });

// ---- the report's offset scene ----------------------------------------------------------------

// luz_report's scaled test scene (bench/report/scaled_scenes.h: a floor quad, a flat icosphere
// and two spheres, stored in float as a user's scene is), whose shadow-mask flips docs/bench.md
// tabulates against the float reference's. The precision floor (tests/util/flip_floors.h): no
// more flipped pixels than float precision alone flips, within counting noise.
struct OffsetPlacement {
    report::Placement placement;
    const char* known_failure;  // why the kernels are over the floor here today, or nullptr
};

void PrintTo(const OffsetPlacement& p, std::ostream* os) { *os << p.placement.name; }

std::vector<OffsetPlacement> offset_placements() {
    std::vector<OffsetPlacement> out;
    for (const report::Placement& p : report::standard_placements())
        // Translated to 1e5 too: the triangles' own error bound (geom/offset.h), with spawned rays
        // skipping the triangle they leave (Ray::leaves), brings it to the float floor.
        out.push_back({p, nullptr});
    return out;
}

class OffsetScene : public ::testing::TestWithParam<OffsetPlacement> {};

// Acne and leaks as luz_report counts them: pixels of the shadow-mask scene lit (> 0) in one
// image and not in the other.
std::size_t mask_flips(const Image& a, const Image& b) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.rgb.size(); i += 3)
        n += (std::max({a.rgb[i], a.rgb[i + 1], a.rgb[i + 2]}) > 0) !=
             (std::max({b.rgb[i], b.rgb[i + 1], b.rgb[i + 2]}) > 0);
    return n;
}

TEST_P(OffsetScene, FlipsNoMoreShadowPixelsThanFloatPrecision) {
    const OffsetPlacement& p = GetParam();
    const Scene mask = report::shadow_mask_scene(report::offset_test_scene(p.placement, 160, 120));
    KernelRenderer kr(test::test_device(), mask, test::test_settings());
    const Image reference = test::checked_reference(ref::Renderer<double>(mask));
    const std::size_t kernels = mask_flips(test::checked_render(kr), reference);
    const std::size_t precision = mask_flips(ref::Renderer<float>(mask).render(), reference);
    const bool within = test::within_precision_floor(kernels, precision);
    if (p.known_failure) {
        EXPECT_FALSE(within) << p.placement.name << ": a known failure now passes (" << kernels
                             << " flipped pixels, the float reference " << precision
                             << "): the cause is fixed, so remove its known_failure mark";
        std::printf("KNOWN FAILURE %s: %zu flipped shadow-mask pixels against the float reference's %zu: %s\n",
                    p.placement.name.c_str(), kernels, precision, p.known_failure);
        return;
    }
    EXPECT_TRUE(within) << p.placement.name << ": " << kernels << " flipped shadow-mask pixels, the float reference "
                        << precision;
    std::printf("%s: %zu flipped shadow-mask pixels, the float reference %zu\n", p.placement.name.c_str(), kernels,
                precision);
}

INSTANTIATE_TEST_SUITE_P(Placements, OffsetScene, ::testing::ValuesIn(offset_placements()),
                         [](const ::testing::TestParamInfo<OffsetPlacement>& p) {
                             const std::string n = test::identifier(p.param.placement.name);
                             return p.param.known_failure ? n + "_KNOWN_FAILURE" : n;
                         });

// ---- watertightness --------------------------------------------------------------------------

struct ClosedMesh {
    const char* name;
    std::function<Mesh()> make;
};

class Watertight : public ::testing::TestWithParam<ClosedMesh> {};

void PrintTo(const ClosedMesh& m, std::ostream* os) { *os << m.name; }

TEST_P(Watertight, RaysFromInsideThroughEdgesAndVerticesAllHit) {
    Scene scene;
    scene.materials.push_back(Material{});
    scene.meshes.push_back(GetParam().make());
    validate_scene(scene);
    scene = test::float_exact(scene);
    const Mesh& m = scene.meshes[0];
    V3 centre(0);
    for (const V3& p : m.positions) centre += p;
    centre /= double(m.positions.size());
    const KernelRenderer kr(test::test_device(), scene, test::stage_settings());
    const test::StageRunner st(kr);
    const ref::Renderer<double> rd(scene);
    test::Rng rng(3);
    // 10^6 rays from points inside, each aimed at a vertex or at a point of a shared edge
    // (targets rounded to float along with the rays: exactly on the edge where representable).
    const std::size_t n = 1000000;
    std::vector<test::TestRay> rays;
    rays.reserve(n);
    while (rays.size() < n) {
        const glm::ivec3& t = m.triangles[std::uniform_int_distribution<std::size_t>(0, m.triangles.size() - 1)(rng)];
        const int e = std::uniform_int_distribution<int>(0, 2)(rng);
        const V3 a = m.positions[std::size_t(t[e])], b = m.positions[std::size_t(t[(e + 1) % 3])];
        const double s = rays.size() % 3 == 0 ? 0.0 : test::uniform(rng, 0, 1);
        const V3 target = a + s * (b - a);
        const V3 origin = centre + (target - centre) * test::uniform(rng, 0.0, 0.9) +
                          test::unit_vector(rng) * 1e-3 * glm::length(target - centre);
        rays.push_back(test::make_ray(origin, target - origin));
    }
    std::vector<LuzRay> dev;
    dev.reserve(n);
    for (const test::TestRay& r : rays) dev.push_back(r.device());
    const std::vector<LuzHit> hits = st.closest(dev);
    std::size_t kernel_escapes = 0, reference_escapes = 0;
    for (std::size_t i = 0; i < n; ++i) {
        kernel_escapes += hits[i].prim < 0;
        if (i % 10 == 0)
            reference_escapes += !rd.intersect(test::reference_ray(rays[i]), 0, 0).has_value();  // a tenth: time
    }
    EXPECT_EQ(kernel_escapes, 0u) << GetParam().name;
    EXPECT_EQ(reference_escapes, 0u) << GetParam().name;
    std::printf(
        "%s: %zu rays through vertices and edges, %zu kernel escapes; %zu of them on the reference, %zu escapes\n",
        GetParam().name, n, kernel_escapes, n / 10, reference_escapes);
}

INSTANTIATE_TEST_SUITE_P(
    Meshes, Watertight,
    ::testing::Values(
        ClosedMesh{"tetrahedron",
                   [] {
                       return test::tetrahedron({0.1, -0.2, 0.3}, {3.7, 0.4, -0.9}, {1.3, 4.1, 0.2}, {0.8, 1.1, 3.9});
                   }},
        ClosedMesh{"icosphere_3",
                   [] {
                       return test::icosphere({0.3, -1.7, 2.2}, 2.5, 3);
                   }},
        ClosedMesh{"far_icosphere_2",
                   [] {
                       return test::icosphere({3e3, -2e3, 1e3}, 40.0, 2);
                   }}),
    [](const ::testing::TestParamInfo<ClosedMesh>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace luz
