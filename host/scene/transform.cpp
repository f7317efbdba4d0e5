#include "transform.h"

#include "geometry.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace luz {

namespace {

glm::dmat3 rotation_about(int axis, double degrees) {
    const double a = degrees * std::numbers::pi / 180.0;
    const double c = std::cos(a), s = std::sin(a);
    glm::dmat3 m(1.0);  // column-major: m[column][row]
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    m[i][i] = c;
    m[i][j] = s;
    m[j][i] = -s;
    m[j][j] = c;
    return m;
}

glm::dmat3 scaling(const dvec3& s) {
    glm::dmat3 m(1.0);
    m[0][0] = s.x;
    m[1][1] = s.y;
    m[2][2] = s.z;
    return m;
}

}  // namespace

Transform::Transform(const dvec3& translate, const dvec3& rotate_deg, const dvec3& scale)
    : translate_(translate),
      scale_(scale),
      rotation_(rotation_about(2, rotate_deg.z) * rotation_about(1, rotate_deg.y) * rotation_about(0, rotate_deg.x)),
      linear_(rotation_ * scaling(scale)),
      identity_(translate == dvec3(0.0) && rotate_deg == dvec3(0.0) && scale == dvec3(1.0)) {}

Transform::Transform(const glm::dmat4& m)
    : translate_(m[3]),
      general_(true),
      linear_(m),
      normal_(glm::transpose(glm::inverse(glm::dmat3(m)))),
      identity_(m == glm::dmat4(1.0)) {}

bool Transform::is_uniform() const {
    // linearᵀ·linear = s²·I, to rounding.
    const glm::dmat3 g = glm::transpose(linear_) * linear_;
    const double s2 = std::max({g[0][0], g[1][1], g[2][2]});
    const double tol = 1e-12 * s2;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
            if (std::abs(g[c][r] - (c == r ? s2 : 0.0)) > tol) return false;
    return true;
}

dvec3 Transform::normal(const dvec3& n) const {
    // (R·S)^-T = R·S^-1 for a rotation R and a diagonal S: exact where a general inverse rounds.
    dvec3 m = general_ ? normal_ * n : rotation_ * (n / scale_);
    normalize_safely(m);
    return m;
}

double Transform::length_factor() const { return general_ ? glm::length(linear_[0]) : std::abs(scale_.x); }

glm::dmat4 Transform::matrix() const {
    glm::dmat4 m(linear_);
    m[3] = glm::dvec4(translate_, 1.0);
    return m;
}

void transform_mesh(Mesh& mesh, const Transform& t) {
    if (t.is_identity()) return;
    for (dvec3& p : mesh.positions) p = t.point(p);
    for (dvec3& n : mesh.normals) n = t.normal(n);
    if (t.mirrors()) {
        for (auto& tri : mesh.triangles) std::swap(tri.y, tri.z);
        for (auto& tri : mesh.triangle_normals) std::swap(tri.y, tri.z);
        for (auto& tri : mesh.triangle_uvs) std::swap(tri.y, tri.z);
    }
}

}  // namespace luz
