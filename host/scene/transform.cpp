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

}  // namespace

Transform::Transform(const dvec3& translate, const dvec3& rotate_deg, const dvec3& scale)
    : translate_(translate),
      scale_(scale),
      rotation_(rotation_about(2, rotate_deg.z) * rotation_about(1, rotate_deg.y) * rotation_about(0, rotate_deg.x)),
      identity_(translate == dvec3(0.0) && rotate_deg == dvec3(0.0) && scale == dvec3(1.0)) {}

bool Transform::is_uniform() const {
    const double a = std::abs(scale_.x), b = std::abs(scale_.y), c = std::abs(scale_.z);
    const double tol = 1e-12 * std::max({a, b, c});
    return std::abs(a - b) <= tol && std::abs(a - c) <= tol;
}

dvec3 Transform::normal(const dvec3& n) const {
    // (R·S)^-T = R·S^-1 for a rotation R and a diagonal S.
    dvec3 m = rotation_ * (n / scale_);
    normalize_safely(m);
    return m;
}

double Transform::length_factor() const { return std::abs(scale_.x); }

}  // namespace luz
