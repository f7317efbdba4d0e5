// Vector types and the few numeric helpers the reference uses, templated on the scalar type.
//
// Geometry (rays, points, normals, distances, cosines) is computed in `Real`, so a float
// instantiation shows what precision alone costs; colours stay `luz::Color` (double) in both,
// because a colour sum of a handful of products is not where a float renderer loses accuracy.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <limits>

namespace luz::ref {

template <class Real>
using Vec2 = glm::vec<2, Real, glm::defaultp>;
template <class Real>
using Vec3 = glm::vec<3, Real, glm::defaultp>;

// Half an ulp at 1: the bound on the relative error of one correctly rounded operation.
template <class Real>
constexpr Real unit_roundoff() {
    return std::numeric_limits<Real>::epsilon() / 2;
}

// gamma(n) = n·u/(1 − n·u): the classic bound on the relative error of n chained roundings
// (Higham; pbrt-v4 §6.8.1). Used to size ray-origin offsets and box slack, never as a tolerance.
template <class Real>
constexpr Real gamma(int n) {
    return (Real(n) * unit_roundoff<Real>()) / (Real(1) - Real(n) * unit_roundoff<Real>());
}

template <class Real>
bool is_finite(const Vec3<Real>& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

template <class Real>
Real max_abs(const Vec3<Real>& v) {
    return std::fmax(std::fabs(v.x), std::fmax(std::fabs(v.y), std::fabs(v.z)));
}

template <class Real>
Vec3<Real> to_real(const glm::dvec3& v) {
    return Vec3<Real>(v);
}

}  // namespace luz::ref
