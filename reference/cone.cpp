// Ray/cone intersection for NFF's open truncated cones and cylinders (no caps).
//
// With a the unit axis, h the height and k = (apex_radius − base_radius)/h, a point lies on the
// surface when its distance from the axis equals r(s) = base_radius + k·s at its height s along
// the axis, 0 <= s <= h. Squaring gives a quadratic in t; both radii are >= 0, so r(s) >= 0
// over [0, h] and the squared equation adds no false (mirror-nappe) roots there.
#include "shapes.h"

#include <algorithm>
#include <cmath>

namespace luz::ref {

namespace {

template <class Real>
struct ConeFrame {
    Vec3<Real> axis;  // unit, base to apex
    Real height;
    Real slope;  // k: change of radius per unit of height
};

template <class Real>
ConeFrame<Real> frame(const ConeShape<Real>& c) {
    const Vec3<Real> along = c.apex - c.base;
    const Real h = glm::length(along);
    return {along / h, h, (c.apex_radius - c.base_radius) / h};
}

// Any unit vector perpendicular to the unit vector a.
template <class Real>
Vec3<Real> perpendicular(const Vec3<Real>& a) {
    const Vec3<Real> helper = std::fabs(a.x) < Real(0.9) ? Vec3<Real>(1, 0, 0) : Vec3<Real>(0, 1, 0);
    return glm::normalize(glm::cross(a, helper));
}

}  // namespace

template <class Real>
std::optional<Candidate<Real>> intersect_cone(const ConeShape<Real>& cone, const Ray<Real>& ray) {
    const ConeFrame<Real> fr = frame(cone);
    const Vec3<Real> f = ray.origin - cone.base;
    const Real fa = glm::dot(f, fr.axis);
    const Real da = glm::dot(ray.direction, fr.axis);
    const Vec3<Real> fp = f - fa * fr.axis;              // origin, off the axis
    const Vec3<Real> dp = ray.direction - da * fr.axis;  // direction, across the axis
    const Real g = cone.base_radius + fr.slope * fa;     // r(s) at the origin's height
    const Real kd = fr.slope * da;                       // how fast r(s) grows along the ray
    // |fp + t·dp|² = (g + kd·t)²  ->  qa·t² + 2·qb·t + qc = 0
    const Real qa = glm::dot(dp, dp) - kd * kd;
    const Real qb = glm::dot(fp, dp) - g * kd;
    const Real qc = glm::dot(fp, fp) - g * g;

    Real roots[2];
    int count = 0;
    if (qa == 0) {  // parallel to a generator line of the cone: one root
        if (qb == 0) return std::nullopt;
        roots[count++] = -qc / (2 * qb);
    } else {
        const Real disc = qb * qb - qa * qc;
        if (!(disc >= 0)) return std::nullopt;
        const Real q = -(qb + std::copysign(std::sqrt(disc), qb));  // no cancellation
        roots[count++] = q / qa;
        roots[count++] = qc / q;
        if (count == 2 && roots[0] > roots[1]) std::swap(roots[0], roots[1]);
    }
    for (int i = 0; i < count; ++i) {
        const Real t = roots[i];
        if (!(t > ray.tmin && t < ray.tmax)) continue;
        const Real s = fa + t * da;
        if (s >= 0 && s <= fr.height) return Candidate<Real>{t};
    }
    return std::nullopt;
}

template <class Real>
Hit<Real> cone_hit(const ConeShape<Real>& cone, const Ray<Real>& ray, const Candidate<Real>& c) {
    const ConeFrame<Real> fr = frame(cone);
    Hit<Real> h;
    h.t = c.t;
    h.kind = Kind::Cone;
    h.material = cone.material;
    const Vec3<Real> w = ray.at(c.t) - cone.base;
    const Real s = std::clamp(glm::dot(w, fr.axis), Real(0), fr.height);
    const Vec3<Real> radial = w - s * fr.axis;
    const Real len = glm::length(radial);
    const Vec3<Real> e = len > 0 ? radial / len : perpendicular(fr.axis);  // at a pointed apex
    const Real r = cone.base_radius + fr.slope * s;
    // Back onto the surface, as for spheres: the error is then a few roundings of the cone's own
    // size and position; a spawned ray's test rounds relative to the same (|fp|² − g², as the
    // sphere's |f|² − r²). The bound covers both with room to spare.
    h.point = cone.base + s * fr.axis + r * e;
    h.error =
        Vec3<Real>(gamma<Real>(16) * (max_abs(cone.base) + fr.height + std::fmax(cone.base_radius, cone.apex_radius)));
    h.geometric_normal = glm::normalize(e - fr.slope * fr.axis);  // the gradient of |radial| − r(s)
    h.shading_normal = h.geometric_normal;
    h.uv = Vec2<Real>(0, s / fr.height);  // scene.h: u = 0, v = the fraction from base to apex
    h.u = h.uv.x;
    h.v = h.uv.y;
    return h;
}

template std::optional<Candidate<float>> intersect_cone(const ConeShape<float>&, const Ray<float>&);
template std::optional<Candidate<double>> intersect_cone(const ConeShape<double>&, const Ray<double>&);
template Hit<float> cone_hit(const ConeShape<float>&, const Ray<float>&, const Candidate<float>&);
template Hit<double> cone_hit(const ConeShape<double>&, const Ray<double>&, const Candidate<double>&);

}  // namespace luz::ref
