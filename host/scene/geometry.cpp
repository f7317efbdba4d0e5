#include "geometry.h"

#include "limits.h"

#include <algorithm>
#include <cmath>

namespace luz {

namespace {

bool finite(const dvec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

bool degenerate_triangle(const dvec3& a, const dvec3& b, const dvec3& c) {
    if (!finite(a) || !finite(b) || !finite(c)) return true;
    const dvec3 e1 = b - a, e2 = c - a, e3 = c - b;
    const double longest2 = std::max({glm::dot(e1, e1), glm::dot(e2, e2), glm::dot(e3, e3)});
    const double twice_area = glm::length(glm::cross(e1, e2));
    // Written so that NaN (overflowing products) counts as degenerate too.
    return !(twice_area > limits::kDegenerate * longest2) || !std::isfinite(twice_area);
}

bool normalize_safely(dvec3& v) {
    const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
    if (!(m > 0.0) || !std::isfinite(m)) return false;
    const dvec3 scaled = v / m;  // largest component ±1: the length cannot overflow
    v = scaled / glm::length(scaled);
    return true;
}

dvec3 newell_normal(std::span<const dvec3> v) {
    dvec3 n(0.0);
    const std::size_t count = v.size();
    for (std::size_t i = 0; i < count; ++i) {
        const dvec3& a = v[i];
        const dvec3& b = v[(i + 1) % count];
        n.x += (a.y - b.y) * (a.z + b.z);
        n.y += (a.z - b.z) * (a.x + b.x);
        n.z += (a.x - b.x) * (a.y + b.y);
    }
    return n;
}

void assign_plane_axes(Plane& plane, const dvec3& u_hint) {
    const dvec3 n = plane.normal;
    dvec3 u = u_hint - glm::dot(u_hint, n) * n;
    if (!(glm::length(u) > 1e-9 * glm::length(u_hint))) {
        // The axis least aligned with n; strict '<' keeps the earlier axis on ties.
        dvec3 axis(1.0, 0.0, 0.0);
        double best = std::abs(n.x);
        if (std::abs(n.y) < best) {
            axis = dvec3(0.0, 1.0, 0.0);
            best = std::abs(n.y);
        }
        if (std::abs(n.z) < best) axis = dvec3(0.0, 0.0, 1.0);
        u = axis - glm::dot(axis, n) * n;
    }
    plane.u_axis = glm::normalize(u);
    plane.v_axis = glm::normalize(glm::cross(n, plane.u_axis));
}

}  // namespace luz
