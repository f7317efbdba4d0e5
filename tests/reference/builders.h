// Small helpers for the reference renderer's tests: scenes built in code, rays aimed at points,
// and images written where the test log says (LUZ_TEST_OUTPUT_DIR, never the working directory).
#pragma once

#include "reference.h"

#include "image/image_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace luz::test {

inline constexpr double pi = 3.14159265358979323846;
inline double radians(double degrees) { return degrees * pi / 180.0; }

// A material with only the given coefficients (everything else 0).
inline Material plain(Color ka, Color kd, Color ks = Color(0.0), double ns = 1.0) {
    Material m;
    m.ka = ka;
    m.kd = kd;
    m.ks = ks;
    m.ns = ns;
    return m;
}

inline Light point_light(glm::dvec3 position, Color intensity) {
    Light l;
    l.kind = LightKind::Point;
    l.position = position;
    l.intensity = intensity;
    return l;
}

inline Light directional_light(glm::dvec3 travel_direction, Color intensity) {
    Light l;
    l.kind = LightKind::Directional;
    l.direction = glm::normalize(travel_direction);
    l.intensity = intensity;
    return l;
}

inline Plane plane(glm::dvec3 point, glm::dvec3 normal, int material) {
    Plane p;
    p.point = point;
    p.normal = glm::normalize(normal);
    // Any unit u_axis perpendicular to the normal, and v_axis = cross(normal, u_axis) (scene.h).
    const glm::dvec3 helper = std::abs(p.normal.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
    p.u_axis = glm::normalize(helper - glm::dot(helper, p.normal) * p.normal);
    p.v_axis = glm::cross(p.normal, p.u_axis);
    p.material = material;
    return p;
}

// A mesh of one triangle (counter-clockwise p0, p1, p2), optionally with vertex normals.
inline Mesh triangle_mesh(glm::dvec3 p0, glm::dvec3 p1, glm::dvec3 p2, int material) {
    Mesh m;
    m.positions = {p0, p1, p2};
    m.triangles = {{0, 1, 2}};
    m.material = material;
    return m;
}

inline void add_vertex_normals(Mesh& m, glm::dvec3 n0, glm::dvec3 n1, glm::dvec3 n2) {
    m.normals = {glm::normalize(n0), glm::normalize(n1), glm::normalize(n2)};
    m.triangle_normals = {{0, 1, 2}};
}

// A quad (two triangles, counter-clockwise a, b, c, d) appended to a mesh.
inline void add_quad(Mesh& m, glm::dvec3 a, glm::dvec3 b, glm::dvec3 c, glm::dvec3 d) {
    const int base = static_cast<int>(m.positions.size());
    m.positions.insert(m.positions.end(), {a, b, c, d});
    m.triangles.push_back({base, base + 1, base + 2});
    m.triangles.push_back({base, base + 2, base + 3});
}

// The unit ray from `from` towards `target`.
template <class Real = double>
ref::Ray<Real> ray_towards(glm::dvec3 target, glm::dvec3 from) {
    ref::Ray<Real> r;
    r.origin = ref::Vec3<Real>(from);
    r.direction = ref::Vec3<Real>(glm::normalize(target - from));
    return r;
}

// Where a test writes what a human should look at.
inline std::string output_path(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(LUZ_TEST_OUTPUT_DIR) / "reference";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

inline bool all_finite(const Image& image) {
    for (float v : image.rgb)
        if (!std::isfinite(v)) return false;
    return true;
}

}  // namespace luz::test
