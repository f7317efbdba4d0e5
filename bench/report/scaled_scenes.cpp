#include "report/scaled_scenes.h"

#include "scene/load.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>

namespace luz::report {

namespace {

// An icosahedron subdivided `levels` times, on the unit sphere, counter-clockwise from outside.
Mesh icosphere(int levels) {
    const double t = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<glm::dvec3> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                 {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
    for (auto& v : p) v = glm::normalize(v);
    std::vector<glm::ivec3> f = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                 {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int l = 0; l < levels; ++l) {
        std::map<std::pair<int, int>, int> mid;
        auto midpoint = [&](int a, int b) {
            const auto key = std::minmax(a, b);
            if (auto it = mid.find(key); it != mid.end()) return it->second;
            p.push_back(glm::normalize(p[static_cast<std::size_t>(a)] + p[static_cast<std::size_t>(b)]));
            return mid[key] = static_cast<int>(p.size()) - 1;
        };
        std::vector<glm::ivec3> g;
        for (const glm::ivec3& tri : f) {
            const int a = midpoint(tri.x, tri.y), b = midpoint(tri.y, tri.z), c = midpoint(tri.z, tri.x);
            g.insert(g.end(), {{tri.x, a, c}, {tri.y, b, a}, {tri.z, c, b}, {a, b, c}});
        }
        f = std::move(g);
    }
    Mesh m;
    m.positions = p;
    for (glm::ivec3 tri : f) {  // orient every face outwards
        const glm::dvec3 a = p[static_cast<std::size_t>(tri.x)], b = p[static_cast<std::size_t>(tri.y)],
                         c = p[static_cast<std::size_t>(tri.z)];
        if (glm::dot(glm::cross(b - a, c - a), a + b + c) < 0) std::swap(tri.y, tri.z);
        m.triangles.push_back(tri);
    }
    return m;
}

Material material(const std::string& name, double kd, double ks, double kr) {
    Material m;
    m.name = name;
    m.ka = Color(0.1);
    m.kd = Color(kd);
    m.ks = Color(ks);
    m.ns = 30;
    m.kr = Color(kr);
    m.shading = MeshShading::Flat;
    return m;
}

}  // namespace

std::vector<Placement> standard_placements() {
    return {
        {"scale 1e-4", 1e-4, glm::dvec3(0.0)},    {"scale 1", 1.0, glm::dvec3(0.0)},
        {"scale 1e4", 1e4, glm::dvec3(0.0)},      {"scale 1e6", 1e6, glm::dvec3(0.0)},
        {"translated 1e5", 1.0, glm::dvec3(1e5)},
    };
}

Scene offset_test_scene(const Placement& pl, int width, int height) {
    const double s = pl.scale;
    auto at = [&](const glm::dvec3& p) { return p * s + pl.translate; };
    Scene scene;
    scene.source = "<offset test scene, " + pl.name + ">";
    scene.camera.eye = at({0.0, 2.5, 6.0});
    scene.camera.look_at = at({0.0, 0.5, 0.0});
    scene.camera.up = {0.0, 1.0, 0.0};
    scene.camera.fov_y_deg = 40.0;
    scene.camera.width = width;
    scene.camera.height = height;
    scene.background = Color(0.2, 0.25, 0.35);
    scene.ambient = Color(0.1);
    scene.max_depth = 3;
    scene.materials = {material("floor", 0.7, 0.0, 0.0), material("grey", 0.6, 0.3, 0.0),
                       material("mirror", 0.2, 0.5, 0.6)};
    Light light;
    light.kind = LightKind::Point;
    light.position = at({3.0, 6.0, 4.0});
    light.intensity = Color(0.9);
    scene.lights = {light};

    Mesh floor;
    floor.name = "floor";
    floor.positions = {at({-6, 0, -6}), at({6, 0, -6}), at({6, 0, 6}), at({-6, 0, 6})};
    floor.triangles = {{0, 2, 1}, {0, 3, 2}};  // facing +y
    floor.material = 0;
    Mesh ball = icosphere(2);
    ball.name = "icosphere";
    for (auto& p : ball.positions) p = at(p * 0.6 + glm::dvec3(1.3, 0.6, 0.0));
    ball.material = 1;
    scene.meshes = {floor, ball};
    scene.spheres = {Sphere{at({-1.1, 0.7, 0.0}), 0.7 * s, 1}, Sphere{at({0.1, 0.3, 1.4}), 0.3 * s, 2}};
    validate_scene(scene);
    return scene;
}

Scene shadow_mask_scene(const Scene& scene) {
    Scene m = scene;
    for (Material& mat : m.materials) {
        mat.ka = Color(0.0);
        mat.kd = Color(1.0);
        mat.ks = Color(0.0);
        mat.kr = Color(0.0);
        mat.kt = 0.0;
        mat.transparency = Transparency::None;
        mat.texture = -1;
    }
    m.ambient = Color(0.0);
    m.background = Color(0.0);
    m.max_depth = 1;
    m.cutoff = 0.0;
    validate_scene(m);
    return m;
}

}  // namespace luz::report
