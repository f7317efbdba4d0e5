// Intersection, seeded and adversarial: the BVH agrees exactly with
// brute force; spawned rays never re-hit their own surface from 1e-8 to 1e8; rays from inside a
// closed mesh all hit, even through its vertices and edges; NaN and Inf rays terminate.
#include "builders.h"

#include <cmath>
#include <limits>
#include <random>

namespace luz {
namespace {

using Rng = std::mt19937_64;

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

glm::dvec3 unit_vector(Rng& rng) {
    for (;;) {
        const glm::dvec3 v(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
        const double l = glm::length(v);
        if (l > 1e-3 && l <= 1) return v / l;
    }
}

// A magnitude log-uniform in [lo, hi] with a random sign.
double log_uniform(Rng& rng, double lo, double hi) {
    const double m = std::exp(uniform(rng, std::log(lo), std::log(hi)));
    return uniform(rng, 0, 1) < 0.5 ? -m : m;
}

// A primitive's position and size, each log-uniform over [lo, hi], but with the size at least
// `resolution` times the position's magnitude: a sphere of radius 1e-8 at 1e8 is smaller than
// one ulp of its own centre, and no arithmetic can find its surface.
struct Placement {
    glm::dvec3 position;
    double size;
};
Placement place(Rng& rng, double lo, double hi, double resolution) {
    for (;;) {
        const Placement p{{log_uniform(rng, lo, hi), log_uniform(rng, lo, hi), log_uniform(rng, lo, hi)},
                          std::exp(uniform(rng, std::log(lo), std::log(hi)))};
        if (p.size >= resolution * glm::length(p.position)) return p;
    }
}

// ---- BVH against brute force ----------------------------------------------------------------
struct Soup {
    std::uint64_t seed;
    double scale;  // everything multiplied by it
};

Scene random_soup(const Soup& c) {
    Rng rng(c.seed);
    Scene s;
    s.materials = {test::plain(Color(0.1), Color(0.5))};
    Material mask = s.materials[0];
    mask.transparency = Transparency::Mask;
    mask.kt = 0.5;
    Material glass = s.materials[0];
    glass.transparency = Transparency::Interpolated;
    glass.kt = 0.5;
    s.materials.push_back(mask);
    s.materials.push_back(glass);
    auto point = [&] {
        return c.scale * glm::dvec3(uniform(rng, -10, 10), uniform(rng, -10, 10), uniform(rng, -10, 10));
    };
    auto material = [&] { return int(rng() % 3); };
    for (int i = 0; i < 300; ++i) s.spheres.push_back({point(), c.scale * std::exp(uniform(rng, -4, 0)), material()});
    Mesh mesh;
    mesh.material = 0;
    for (int i = 0; i < 300; ++i) {
        const glm::dvec3 p = point();
        const double size = c.scale * std::exp(uniform(rng, -3, 1));
        mesh.positions.insert(mesh.positions.end(), {p, p + size * unit_vector(rng), p + size * unit_vector(rng)});
        mesh.triangles.push_back({3 * i, 3 * i + 1, 3 * i + 2});
    }
    // A shared-edge fan too, so that rays meet edges and vertices of neighbours.
    const int base = static_cast<int>(mesh.positions.size());
    mesh.positions.push_back(c.scale * glm::dvec3(0, 0, 0));
    for (int k = 0; k <= 12; ++k) {
        const double a = 2 * test::pi * k / 12;
        mesh.positions.push_back(c.scale * glm::dvec3(3 * std::cos(a), 3 * std::sin(a), 0.5 * std::sin(3 * a)));
    }
    for (int k = 0; k < 12; ++k) mesh.triangles.push_back({base, base + 1 + k, base + 2 + k});
    s.meshes = {mesh};
    Mesh masked = mesh;  // the same triangles again with another material: exact ties in t
    masked.material = 1;
    s.meshes.push_back(masked);
    for (int i = 0; i < 40; ++i) {
        Cone cone;
        cone.base = point();
        cone.apex = cone.base + c.scale * std::exp(uniform(rng, -2, 1)) * unit_vector(rng);
        cone.base_radius = c.scale * std::exp(uniform(rng, -3, 0));
        cone.apex_radius = i % 3 == 0 ? 0.0 : c.scale * std::exp(uniform(rng, -3, 0));
        cone.material = material();
        s.cones.push_back(cone);
    }
    s.planes = {test::plane(c.scale * glm::dvec3(0, -12, 0), {0.1, 1, 0}, 0)};
    return s;
}

class BvhAgainstBruteForce : public testing::TestWithParam<Soup> {};

TEST_P(BvhAgainstBruteForce, FindsTheSameHitBitForBit) {
    const Scene s = random_soup(GetParam());
    ref::Renderer<double> bvh(s);
    ref::Renderer<double> brute(s, ref::Options{ref::Acceleration::BruteForce});
    ASSERT_GT(bvh.bvh_node_count(), 100u);
    EXPECT_EQ(brute.bvh_node_count(), 0u);
    Rng rng(GetParam().seed + 1);
    int hits = 0;
    for (int i = 0; i < 20000; ++i) {
        ref::Ray<double> ray;
        ray.origin = GetParam().scale * glm::dvec3(uniform(rng, -15, 15), uniform(rng, -15, 15), uniform(rng, -15, 15));
        // Half the rays aimed at a primitive's centre or vertex: they meet the primitives often.
        glm::dvec3 target = ray.origin + unit_vector(rng);
        if (i % 2 == 0)
            target = i % 4 == 0 ? s.spheres[rng() % s.spheres.size()].centre
                                : s.meshes[0].positions[rng() % s.meshes[0].positions.size()];
        ray.direction = glm::normalize(target - ray.origin);
        if (i % 5 == 0) ray.tmax = GetParam().scale * uniform(rng, 0, 20);
        const int px = int(rng() % 4), py = int(rng() % 4);
        const auto a = bvh.intersect(ray, px, py), b = brute.intersect(ray, px, py);
        ASSERT_EQ(a.has_value(), b.has_value()) << "ray " << i;
        EXPECT_EQ(bvh.occluded(ray, px, py), brute.occluded(ray, px, py)) << "ray " << i;
        if (!a) continue;
        ++hits;
        EXPECT_EQ(a->kind, b->kind) << "ray " << i;
        EXPECT_EQ(a->index, b->index) << "ray " << i;
        EXPECT_EQ(a->t, b->t) << "ray " << i;  // bit for bit: the same primitive test decided
    }
    EXPECT_GT(hits, 5000);
}

INSTANTIATE_TEST_SUITE_P(Seeds, BvhAgainstBruteForce,
                         testing::Values(Soup{1, 1.0}, Soup{2, 1e-6}, Soup{3, 1e6}, Soup{4, 1.0}));

// ---- spawned rays never re-hit their own surface ---------------------------------------------
Material mirror_glass() {
    Material m = test::plain(Color(0.0), Color(0.0));
    m.kr = Color(0.5);
    m.transparency = Transparency::Refractive;
    m.kt = 0.5;
    m.ior = 1.5;
    return m;
}

// Shoots rays from outside at random points p of the scene's single primitive (of size `size`),
// then checks the rays the hit spawns: the reflected ray and a shadow ray towards the outside never
// meet the surface again; the refracted ray into a closed surface meets it again on the far side.
template <class Real>
void check_spawned_rays(const Scene& s, Rng& rng, double size, auto&& random_surface_point, bool closed) {
    ref::Renderer<Real> r(s);
    int tested = 0;
    for (int i = 0; i < 2000; ++i) {
        const auto [p, n] = random_surface_point(rng);
        glm::dvec3 d = unit_vector(rng);
        if (glm::dot(d, n) > 0) d = -d;        // from outside
        if (glm::dot(d, n) > -1e-3) continue;  // not grazing
        ref::Ray<Real> ray;
        ray.origin = ref::Vec3<Real>(p - size * uniform(rng, 0.01, 3.0) * d);
        ray.direction = ref::Vec3<Real>(d);
        const auto hit = r.intersect(ray, 0, 0);
        ASSERT_TRUE(hit) << "missed the primitive";
        // The first hit is p itself (the primitive is convex seen from outside), up to the rounding
        // of the ray's origin, which moves the hit by ~u·|origin| over the cosine (>= 1e-3).
        const double u = std::numeric_limits<Real>::epsilon() / 2;
        const double slack = 1e-6 * size + 64 * u * 1e3 * (glm::length(glm::dvec3(ray.origin)) + glm::length(p));
        ASSERT_LT(glm::length(glm::dvec3(hit->point) - p), slack);
        ++tested;
        const ref::Children<Real> k = r.children(ray, *hit);
        ASSERT_TRUE(k.mirror);
        const auto again = r.intersect(k.mirror->ray, 0, 0);
        EXPECT_FALSE(again) << "reflected ray re-hit at t = " << (again ? double(again->t) : 0.0) << ", size " << size
                            << ", |p| " << glm::length(p);
        // A shadow ray from the same origin towards a random direction outside.
        glm::dvec3 l = unit_vector(rng);
        if (glm::dot(l, glm::dvec3(hit->geometric_normal)) < 0) l = -l;
        ref::Ray<Real> shadow = k.mirror->ray;
        shadow.direction = ref::Vec3<Real>(l);
        EXPECT_FALSE(r.occluded(shadow, 0, 0));
        if (k.transmitted && closed) {
            const auto far = r.intersect(k.transmitted->ray, 0, 0);
            ASSERT_TRUE(far) << "refracted ray escaped a closed surface";
            // Leaving through the back of the surface, away from the entry point: a chord of a
            // sphere entered at >= 0.06° from grazing (|<d,n>| >= 1e-3) is >= 1e-3 of the radius.
            EXPECT_GT(glm::dot(far->geometric_normal, k.transmitted->ray.direction), Real(0));
            EXPECT_GT(double(far->t), 1e-4 * size) << "re-hit near the entry point";
        }
    }
    EXPECT_GT(tested, 1000);
}

class SpawnedRays : public testing::TestWithParam<std::uint64_t> {};

TEST_P(SpawnedRays, LeaveSpheresFrom1e8To1e8) {
    Rng rng(GetParam());
    for (int trial = 0; trial < 12; ++trial) {
        Scene s;
        s.materials = {mirror_glass()};
        const auto [c, radius] = place(rng, 1e-8, 1e8, 1e-9);
        s.spheres = {Sphere{c, radius, 0}};
        check_spawned_rays<double>(
            s, rng, radius,
            [&](Rng& g) {
                const glm::dvec3 n = unit_vector(g);
                return std::pair{c + radius * n, n};
            },
            true);
    }
}

TEST_P(SpawnedRays, LeaveTrianglesAndPlanesFrom1e8To1e8) {
    Rng rng(GetParam());
    for (int trial = 0; trial < 12; ++trial) {
        const auto [at, size] = place(rng, 1e-8, 1e8, 1e-9);
        const glm::dvec3 e1 = size * unit_vector(rng), e2 = size * unit_vector(rng);
        Scene tri;
        tri.materials = {mirror_glass()};
        tri.meshes = {test::triangle_mesh(at, at + e1, at + e2, 0)};
        const glm::dvec3 n = glm::normalize(glm::cross(e1, e2));
        check_spawned_rays<double>(
            tri, rng, size,
            [&](Rng& g) {
                double a = uniform(g, 0, 1), b = uniform(g, 0, 1);
                if (a + b > 1) a = 1 - a, b = 1 - b;
                return std::pair{at + a * e1 + b * e2, n};
            },
            false);
        Scene plane;
        plane.materials = {mirror_glass()};
        plane.planes = {test::plane(at, n, 0)};
        check_spawned_rays<double>(
            plane, rng, size,
            [&](Rng& g) {
                return std::pair{at + uniform(g, -1, 1) * e1 + uniform(g, -1, 1) * e2, n};
            },
            false);
    }
}

TEST_P(SpawnedRays, LeaveConesFrom1e8To1e8) {
    Rng rng(GetParam());
    for (int trial = 0; trial < 12; ++trial) {
        const auto [base, size] = place(rng, 1e-8, 1e8, 1e-9);
        Cone c;
        c.base = base;
        const glm::dvec3 axis = unit_vector(rng);
        c.apex = c.base + 2.0 * size * axis;
        c.base_radius = size;
        c.apex_radius = trial % 2 ? size : 0.3 * size;
        Scene s;
        s.materials = {mirror_glass()};
        s.cones = {c};
        check_spawned_rays<double>(
            s, rng, size,
            [&](Rng& g) {
                // A point on the surface and the outward normal: gradient of |radial| − r(s).
                const glm::dvec3 e = glm::normalize(glm::cross(axis, unit_vector(g)));
                const double h = uniform(g, 0.05, 0.95) * 2.0 * size;
                const double k = (c.apex_radius - c.base_radius) / (2.0 * size);
                const glm::dvec3 p = c.base + h * axis + (c.base_radius + k * h) * e;
                return std::pair{p, glm::normalize(e - k * axis)};
            },
            false);
    }
}

INSTANTIATE_TEST_SUITE_P(Seeds, SpawnedRays, testing::Values(11u, 12u, 13u));

TEST(SpawnedRays, FloatInstantiationLeavesSpheresToo) {
    Rng rng(5);
    for (int trial = 0; trial < 8; ++trial) {
        Scene s;
        s.materials = {mirror_glass()};
        const auto [c, radius] = place(rng, 1e-3, 1e3, 1e-2);
        s.spheres = {Sphere{c, radius, 0}};
        check_spawned_rays<float>(
            s, rng, radius,
            [&](Rng& g) {
                const glm::dvec3 n = unit_vector(g);
                return std::pair{c + radius * n, n};
            },
            true);
    }
}

// ---- watertight: rays from inside a closed mesh all hit ----------------------------------------
Mesh icosahedron(glm::dvec3 centre, double radius) {
    const double t = (1 + std::sqrt(5.0)) / 2;
    Mesh m;
    for (const glm::dvec3 v : {glm::dvec3(-1, t, 0), glm::dvec3(1, t, 0), glm::dvec3(-1, -t, 0), glm::dvec3(1, -t, 0),
                               glm::dvec3(0, -1, t), glm::dvec3(0, 1, t), glm::dvec3(0, -1, -t), glm::dvec3(0, 1, -t),
                               glm::dvec3(t, 0, -1), glm::dvec3(t, 0, 1), glm::dvec3(-t, 0, -1), glm::dvec3(-t, 0, 1)})
        m.positions.push_back(centre + radius * glm::normalize(v));
    m.triangles = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                   {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                   {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    return m;
}

class Watertight : public testing::TestWithParam<double> {};

TEST_P(Watertight, RaysFromInsideAllHitThroughVerticesAndEdges) {
    const double scale = GetParam();
    Scene s;
    s.materials = {test::plain(Color(0.1), Color(0.5))};
    const glm::dvec3 centre = scale * glm::dvec3(0.3, -0.7, 1.1);
    s.meshes = {icosahedron(centre, scale)};
    ref::Renderer<double> r(s);
    const Mesh& m = s.meshes[0];
    Rng rng(7);
    std::vector<glm::dvec3> targets = m.positions;  // every vertex...
    for (const auto& tri : m.triangles)             // ...and every edge's midpoint
        for (int k = 0; k < 3; ++k)
            targets.push_back(0.5 * (m.positions[static_cast<std::size_t>(tri[k])] +
                                     m.positions[static_cast<std::size_t>(tri[(k + 1) % 3])]));
    int misses = 0, rays = 0;
    for (int i = 0; i < 300; ++i) {
        const glm::dvec3 origin = centre + 0.5 * scale * uniform(rng, 0, 1) * unit_vector(rng);
        for (const glm::dvec3& t : targets) {
            ++rays;
            if (!r.intersect(test::ray_towards(t, origin), 0, 0)) ++misses;
        }
        for (int j = 0; j < 20; ++j) {
            ref::Ray<double> ray;
            ray.origin = origin;
            ray.direction = unit_vector(rng);
            ++rays;
            if (!r.intersect(ray, 0, 0)) ++misses;
        }
    }
    EXPECT_EQ(misses, 0) << "of " << rays << " rays";
}

INSTANTIATE_TEST_SUITE_P(Scales, Watertight, testing::Values(1e-6, 1.0, 1e6));

// ---- NaN and Inf rays terminate ---------------------------------------------------------------
TEST(BadRays, NanAndInfRaysTerminateBlackAndAreCounted) {
    const Scene s = random_soup({9, 1.0});
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (ref::Acceleration a : {ref::Acceleration::Bvh, ref::Acceleration::BruteForce}) {
        ref::Renderer<double> r(s, ref::Options{a});
        for (const auto& [o, d] : {std::pair{glm::dvec3(nan, 0, 0), glm::dvec3(0, 0, 1)},
                                   std::pair{glm::dvec3(0, 0, 0), glm::dvec3(nan, nan, nan)},
                                   std::pair{glm::dvec3(inf, 0, 0), glm::dvec3(-1, 0, 0)},
                                   std::pair{glm::dvec3(0, 0, 0), glm::dvec3(inf, 0, 0)},
                                   std::pair{glm::dvec3(0, 0, 0), glm::dvec3(0, 0, 0)}}) {
            ref::Ray<double> ray;
            ray.origin = o;
            ray.direction = d;
            // The queries terminate, and report no hit or a finite one.
            const auto hit = r.intersect(ray, 0, 0);
            if (hit) {
                EXPECT_TRUE(std::isfinite(hit->t));
            }
            (void)r.occluded(ray, 0, 0);
            ref::RayCounts counts;
            EXPECT_EQ(r.trace(ray, 1, Color(1.0), 0, 0, &counts), Color(0.0));
            EXPECT_EQ(counts.invalid, 1u);
            EXPECT_EQ(counts.eye_hit + counts.shadow + counts.reflected, 0u);
        }
    }
}

TEST(BadRays, NonFiniteColoursNeverReachTheFilm) {
    // An infinitely bright light makes Inf colours (and 0·Inf NaNs would follow in sums): the film
    // gets black there, and the samples are counted as invalid.
    Scene s = random_soup({10, 1.0});
    s.camera.eye = {0, 0, 30};
    s.camera.width = s.camera.height = 16;
    s.lights = {test::point_light({0, 20, 20}, Color(std::numeric_limits<double>::infinity()))};
    ref::Renderer<double> r(s);
    ref::RayCounts counts;
    const Image img = r.render(&counts, 2);
    EXPECT_TRUE(test::all_finite(img));
    EXPECT_GT(counts.invalid, 0u);
}

}  // namespace
}  // namespace luz
