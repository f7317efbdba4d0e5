#include "stage_scenes.h"

#include "util/rays.h"
#include "util/scenes.h"

#include "scene/load.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace luz::test {

Mesh tetrahedron(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c, const glm::dvec3& d) {
    Mesh m;
    m.positions = {a, b, c, d};
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
    // Outward: flip any face whose normal points towards the centroid.
    const glm::dvec3 centre = 0.25 * (a + b + c + d);
    for (glm::ivec3& t : m.triangles) {
        const glm::dvec3 p0 = m.positions[static_cast<std::size_t>(t.x)],
                         p1 = m.positions[static_cast<std::size_t>(t.y)],
                         p2 = m.positions[static_cast<std::size_t>(t.z)];
        if (glm::dot(glm::cross(p1 - p0, p2 - p0), p0 - centre) < 0) std::swap(t.y, t.z);
    }
    return m;
}

Mesh icosphere(const glm::dvec3& c, double r, int levels) {
    const double g = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<glm::dvec3> v = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                                 {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
    for (glm::dvec3& p : v) p = glm::normalize(p);
    std::vector<glm::ivec3> f = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                 {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            if (auto it = mid.find(key); it != mid.end()) return it->second;
            v.push_back(glm::normalize(v[static_cast<std::size_t>(a)] + v[static_cast<std::size_t>(b)]));
            return mid[key] = static_cast<int>(v.size()) - 1;
        };
        std::vector<glm::ivec3> next;
        for (const glm::ivec3& t : f) {
            const int a = midpoint(t.x, t.y), b = midpoint(t.y, t.z), cc = midpoint(t.z, t.x);
            next.push_back({t.x, a, cc});
            next.push_back({t.y, b, a});
            next.push_back({t.z, cc, b});
            next.push_back({a, b, cc});
        }
        f = std::move(next);
    }
    Mesh m;
    for (const glm::dvec3& p : v) m.positions.push_back(c + r * p);
    // Vertex normals (unit, exact directions from the centre) for the shading tests.
    for (const glm::dvec3& p : v) m.normals.push_back(p);
    m.triangles = f;
    m.triangle_normals = f;
    return m;
}

const std::vector<std::string>& stage_scene_names() {
    static const std::vector<std::string> names = {"spheres",      "triangles",    "planes",        "cones",    "mixed",
                                                   "spd_balls_s3", "spd_tetra_s4", "spd_teapot_s3", "log_scale"};
    return names;
}

namespace {

Scene spd(const std::string& file) {
    Scene s = load_scene(source_path("tests/scenes/spd/" + file));
    apply_spd_profile(s);
    return s;
}

void add_random_spheres(Scene& s, Rng& rng, int n) {
    for (int i = 0; i < n; ++i) {
        Sphere sp;
        sp.centre = {uniform(rng, -10, 10), uniform(rng, -10, 10), uniform(rng, -10, 10)};
        sp.radius = uniform(rng, 0.05, 1.0);
        s.spheres.push_back(sp);
    }
}

void add_random_triangles(Scene& s, Rng& rng, int n) {
    Mesh m;
    for (int i = 0; i < n; ++i) {
        const glm::dvec3 p(uniform(rng, -10, 10), uniform(rng, -10, 10), uniform(rng, -10, 10));
        const int b = static_cast<int>(m.positions.size());
        m.positions.push_back(p);
        m.positions.push_back(p + unit_vector(rng) * uniform(rng, 0.1, 2.0));
        m.positions.push_back(p + unit_vector(rng) * uniform(rng, 0.1, 2.0));
        m.triangles.push_back({b, b + 1, b + 2});
    }
    s.meshes.push_back(m);
}

void add_random_cones(Scene& s, Rng& rng, int n) {
    for (int i = 0; i < n; ++i) {
        Cone c;
        c.base = {uniform(rng, -10, 10), uniform(rng, -10, 10), uniform(rng, -10, 10)};
        c.apex = c.base + unit_vector(rng) * uniform(rng, 0.3, 3.0);
        c.base_radius = uniform(rng, 0.1, 1.0);
        // A third cylinders, a third pointed cones, a third truncated.
        c.apex_radius = i % 3 == 0 ? c.base_radius : i % 3 == 1 ? 0.0 : uniform(rng, 0.05, 1.0);
        s.cones.push_back(c);
    }
}

void add_planes(Scene& s) {
    for (const auto& [point, normal] :
         {std::pair{glm::dvec3(0, -12, 0), glm::dvec3(0, 1, 0)}, std::pair{glm::dvec3(13, 0, 0), glm::dvec3(-1, 0, 0)},
          std::pair{glm::dvec3(0, 0, -11.5), glm::dvec3(0, 0, 1)}}) {
        Plane p;
        p.point = point;
        p.normal = normal;
        p.u_axis = glm::abs(normal.x) > 0.5 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
        p.v_axis = glm::cross(p.normal, p.u_axis);
        s.planes.push_back(p);
    }
}

}  // namespace

StageScene make_stage_scene(const std::string& name) {
    Rng rng(std::hash<std::string>{}(name));
    Scene s;
    s.materials.push_back(Material{});
    if (name == "spheres")
        add_random_spheres(s, rng, 300);
    else if (name == "triangles") {
        add_random_triangles(s, rng, 600);
        s.meshes.push_back(icosphere({2, 1, -3}, 4.0, 3));
        s.meshes.push_back(tetrahedron({-9, -9, -9}, {-5, -9, -8}, {-7, -5, -9}, {-7, -7, -5}));
    } else if (name == "planes")
        add_planes(s);
    else if (name == "cones")
        add_random_cones(s, rng, 60);
    else if (name == "mixed") {
        add_random_spheres(s, rng, 100);
        add_random_triangles(s, rng, 200);
        add_random_cones(s, rng, 20);
        add_planes(s);
    } else if (name == "spd_balls_s3")
        s = spd("balls_s3.nff");
    else if (name == "spd_tetra_s4")
        s = spd("tetra_s4.nff");
    else if (name == "spd_teapot_s3")
        s = spd("teapot_s3.nff");
    else if (name == "log_scale")
        return {name, log_scale_scene(99, 200, 200, 1e-3)};
    // One opaque material everywhere: the any-hit stage reports any surface, the reference's
    // occluded() any opaque one.
    for (Material& m : s.materials) {
        m.transparency = Transparency::None;
        m.kt = 0;
    }
    s.camera.width = 64;
    s.camera.height = 64;
    validate_scene(s);
    return {name, float_exact(s)};
}

}  // namespace luz::test
