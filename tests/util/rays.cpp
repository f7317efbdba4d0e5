#include "util/rays.h"

#include <algorithm>
#include <cmath>

namespace luz::test {

double uniform(Rng& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }

glm::dvec3 unit_vector(Rng& rng) {
    for (;;) {
        const glm::dvec3 v(uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1));
        const double l = glm::length(v);
        if (l > 1e-3 && l <= 1) return v / l;
    }
}

double log_uniform(Rng& rng, double lo, double hi) {
    const double m = std::exp(uniform(rng, std::log(lo), std::log(hi)));
    return uniform(rng, 0, 1) < 0.5 ? -m : m;
}

namespace {

// Rounded to float through a volatile: GCC 12.2 at -O2/-O3 miscompiles the plain round trip
// (double)(float)x when a loop applies it to the x, y, z of an array of dvec3 in place (the
// vectorised loop's scalar epilogue converts z only and leaves x and y unrounded; reproduced
// with 15 lines in docs/crosscheck.md). The volatile keeps the vectoriser off this statement.
double f(double v) {
    volatile float rounded = static_cast<float>(v);
    return static_cast<double>(rounded);
}
glm::dvec3 f(const glm::dvec3& v) { return {f(v.x), f(v.y), f(v.z)}; }

}  // namespace

Scene float_exact(Scene s) {
    for (Sphere& sp : s.spheres) {
        sp.centre = f(sp.centre);
        sp.radius = f(sp.radius);
    }
    for (Mesh& m : s.meshes) {
        for (glm::dvec3& p : m.positions) p = f(p);
        for (glm::dvec3& n : m.normals) n = f(n);
    }
    for (Cone& c : s.cones) {
        c.base = f(c.base);
        c.apex = f(c.apex);
        c.base_radius = f(c.base_radius);
        c.apex_radius = f(c.apex_radius);
    }
    for (Plane& p : s.planes) p.point = f(p.point);
    return s;
}

LuzRay TestRay::device() const {
    LuzRay r;
    r.origin = make_float4(static_cast<float>(o.x), static_cast<float>(o.y), static_cast<float>(o.z), 0.0f);
    r.direction = make_float4(static_cast<float>(d.x), static_cast<float>(d.y), static_cast<float>(d.z),
                              static_cast<float>(tmax));
    return r;
}

TestRay make_ray(const glm::dvec3& o, const glm::dvec3& d, double tmax) {
    TestRay r;
    r.o = f(o);
    r.d = f(glm::normalize(d));
    r.tmax = std::isinf(tmax) ? tmax : f(tmax);
    return r;
}

void scene_bounds(const Scene& s, glm::dvec3& lo, glm::dvec3& hi) {
    lo = glm::dvec3(1e300);
    hi = glm::dvec3(-1e300);
    auto grow = [&](const glm::dvec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    };
    for (const Sphere& sp : s.spheres) {
        grow(sp.centre - glm::dvec3(sp.radius));
        grow(sp.centre + glm::dvec3(sp.radius));
    }
    for (const Mesh& m : s.meshes)
        for (const glm::dvec3& p : m.positions) grow(p);
    for (const Cone& c : s.cones) {
        const double r = std::max(c.base_radius, c.apex_radius);
        grow(c.base - glm::dvec3(r));
        grow(c.base + glm::dvec3(r));
        grow(c.apex - glm::dvec3(r));
        grow(c.apex + glm::dvec3(r));
    }
    if (lo.x > hi.x) {  // planes only
        lo = glm::dvec3(-10);
        hi = glm::dvec3(10);
    }
}

namespace {

glm::dvec3 point_in(Rng& rng, const glm::dvec3& lo, const glm::dvec3& hi) {
    return {uniform(rng, lo.x, hi.x), uniform(rng, lo.y, hi.y), uniform(rng, lo.z, hi.z)};
}

glm::dvec3 point_around(Rng& rng, const glm::dvec3& lo, const glm::dvec3& hi) {
    const glm::dvec3 c = 0.5 * (lo + hi), e = 0.75 * (hi - lo) + glm::dvec3(1e-3);
    return point_in(rng, c - e, c + e);
}

struct FlatTriangle {
    glm::dvec3 p[3];
};
std::vector<FlatTriangle> triangles_of(const Scene& s) {
    std::vector<FlatTriangle> out;
    for (const Mesh& m : s.meshes)
        for (const glm::ivec3& t : m.triangles)
            out.push_back({{m.positions[static_cast<std::size_t>(t.x)], m.positions[static_cast<std::size_t>(t.y)],
                            m.positions[static_cast<std::size_t>(t.z)]}});
    return out;
}

double box_size(const glm::dvec3& lo, const glm::dvec3& hi) { return glm::length(hi - lo); }

}  // namespace

RaySet random_rays(const Scene& s, std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    glm::dvec3 lo, hi;
    scene_bounds(s, lo, hi);
    RaySet set{"random", {}};
    while (set.rays.size() < n) {
        const glm::dvec3 o = point_around(rng, lo, hi), target = point_in(rng, lo, hi);
        if (glm::length(target - o) > 0) set.rays.push_back(make_ray(o, target - o));
    }
    return set;
}

RaySet edge_and_vertex_rays(const Scene& s, std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    glm::dvec3 lo, hi;
    scene_bounds(s, lo, hi);
    const std::vector<FlatTriangle> tris = triangles_of(s);
    RaySet set{"edges and vertices", {}};
    if (tris.empty()) return set;
    const double size = box_size(lo, hi);
    while (set.rays.size() < n) {
        const FlatTriangle& t = tris[std::uniform_int_distribution<std::size_t>(0, tris.size() - 1)(rng)];
        const int e = std::uniform_int_distribution<int>(0, 2)(rng);
        // Half at vertices, half along edges.
        const double a = set.rays.size() % 2 ? 0.0 : uniform(rng, 0, 1);
        const glm::dvec3 target = t.p[e] + a * (t.p[(e + 1) % 3] - t.p[e]);
        const glm::dvec3 o = target + unit_vector(rng) * (size * uniform(rng, 0.2, 1.0));
        set.rays.push_back(make_ray(o, target - o));
    }
    return set;
}

RaySet grazing_rays(const Scene& s, std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    glm::dvec3 lo, hi;
    scene_bounds(s, lo, hi);
    const std::vector<FlatTriangle> tris = triangles_of(s);
    const double size = box_size(lo, hi);
    RaySet set{"grazing", {}};
    while (set.rays.size() < n) {
        const double eps = std::pow(10.0, -uniform(rng, 3, 7)) * (uniform(rng, 0, 1) < 0.5 ? -1 : 1);
        const bool sphere = !s.spheres.empty() && (tris.empty() || set.rays.size() % 2 == 0);
        if (sphere) {
            const Sphere& sp = s.spheres[std::uniform_int_distribution<std::size_t>(0, s.spheres.size() - 1)(rng)];
            const glm::dvec3 d = unit_vector(rng);
            glm::dvec3 side = glm::cross(d, unit_vector(rng));
            if (glm::length(side) < 1e-6) continue;
            side = glm::normalize(side);
            const glm::dvec3 tangent_point = sp.centre + side * (sp.radius * (1 + eps));
            const glm::dvec3 o = tangent_point - d * (sp.radius + size * uniform(rng, 0.1, 1.0));
            set.rays.push_back(make_ray(o, d));
        } else if (!tris.empty()) {
            const FlatTriangle& t = tris[std::uniform_int_distribution<std::size_t>(0, tris.size() - 1)(rng)];
            const glm::dvec3 n = glm::cross(t.p[1] - t.p[0], t.p[2] - t.p[0]);
            if (!(glm::length(n) > 0)) continue;
            const glm::dvec3 normal = glm::normalize(n);
            const double b1 = uniform(rng, 0, 1), b2 = uniform(rng, 0, 1 - b1);
            const glm::dvec3 target = t.p[0] + b1 * (t.p[1] - t.p[0]) + b2 * (t.p[2] - t.p[0]);
            glm::dvec3 in_plane = glm::cross(normal, unit_vector(rng));
            if (glm::length(in_plane) < 1e-6) continue;
            in_plane = glm::normalize(in_plane);
            const glm::dvec3 d = glm::normalize(in_plane + normal * eps);
            set.rays.push_back(make_ray(target - d * (size * uniform(rng, 0.1, 1.0)), d));
        } else {
            break;
        }
    }
    return set;
}

RaySet segments(const Scene& s, std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    glm::dvec3 lo, hi;
    scene_bounds(s, lo, hi);
    RaySet set{"segments", {}};
    while (set.rays.size() < n) {
        const glm::dvec3 a = point_around(rng, lo, hi), b = point_around(rng, lo, hi);
        const double len = glm::length(b - a);
        if (len > 0) set.rays.push_back(make_ray(a, b - a, len));
    }
    return set;
}

Scene log_scale_scene(std::uint64_t seed, int spheres, int triangles, double resolution) {
    Rng rng(seed);
    Scene s;
    s.materials.push_back(Material{});
    auto place = [&](double& size) {
        for (;;) {
            const glm::dvec3 p(log_uniform(rng, 1e-8, 1e8), log_uniform(rng, 1e-8, 1e8), log_uniform(rng, 1e-8, 1e8));
            size = std::fabs(log_uniform(rng, 1e-8, 1e8));
            if (size >= resolution * std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)})) return p;
        }
    };
    for (int i = 0; i < spheres; ++i) {
        Sphere sp;
        sp.centre = place(sp.radius);
        s.spheres.push_back(sp);
    }
    Mesh m;
    for (int i = 0; i < triangles; ++i) {
        double size = 0;
        const glm::dvec3 p = place(size);
        const int base = static_cast<int>(m.positions.size());
        m.positions.push_back(p);
        m.positions.push_back(p + unit_vector(rng) * size);
        m.positions.push_back(p + unit_vector(rng) * size);
        m.triangles.push_back({base, base + 1, base + 2});
    }
    if (!m.triangles.empty()) s.meshes.push_back(m);
    return float_exact(s);
}

RaySet log_scale_rays(const Scene& s, std::size_t n, std::uint64_t seed) {
    Rng rng(seed);
    const std::vector<FlatTriangle> tris = triangles_of(s);
    RaySet set{"log-uniform 1e-8..1e8", {}};
    while (set.rays.size() < n) {
        glm::dvec3 target;
        if (!s.spheres.empty() && (tris.empty() || set.rays.size() % 2 == 0)) {
            const Sphere& sp = s.spheres[std::uniform_int_distribution<std::size_t>(0, s.spheres.size() - 1)(rng)];
            target = sp.centre + unit_vector(rng) * (sp.radius * uniform(rng, 0, 1));
        } else {
            const FlatTriangle& t = tris[std::uniform_int_distribution<std::size_t>(0, tris.size() - 1)(rng)];
            const double b1 = uniform(rng, 0, 1), b2 = uniform(rng, 0, 1 - b1);
            target = t.p[0] + b1 * (t.p[1] - t.p[0]) + b2 * (t.p[2] - t.p[0]);
        }
        const glm::dvec3 o(log_uniform(rng, 1e-8, 1e8), log_uniform(rng, 1e-8, 1e8), log_uniform(rng, 1e-8, 1e8));
        if (glm::length(target - o) > 0) set.rays.push_back(make_ray(o, target - o));
    }
    return set;
}

}  // namespace luz::test
