// Ray/plane intersection: t = <point − o, n> / <d, n>; a ray parallel to the plane misses.
#include "shapes.h"

#include <cmath>

namespace luz::ref {

template <class Real>
std::optional<Candidate<Real>> intersect_plane(const PlaneShape<Real>& p, const Ray<Real>& ray) {
    const Real denom = glm::dot(ray.direction, p.normal);
    if (denom == 0) return std::nullopt;
    const Real t = glm::dot(p.point - ray.origin, p.normal) / denom;
    if (t > ray.tmin && t < ray.tmax) return Candidate<Real>{t};
    return std::nullopt;
}

template <class Real>
Hit<Real> plane_hit(const PlaneShape<Real>& p, const Ray<Real>& ray, const Candidate<Real>& c) {
    Hit<Real> h;
    h.t = c.t;
    h.kind = Kind::Plane;
    h.material = p.material;
    // Project o + t·d back onto the plane: the error is then that of a few operations on the
    // magnitudes of the point and the plane's anchor, not of t·d. A spawned ray's test,
    // <point − o, n>, rounds relative to the same magnitudes (a dozen roundings in all); the
    // bound allows for both with room to spare.
    Vec3<Real> q = ray.at(c.t);
    q -= glm::dot(q - p.point, p.normal) * p.normal;
    h.point = q;
    h.geometric_normal = p.normal;
    h.shading_normal = p.normal;
    h.error = Vec3<Real>(gamma<Real>(32) * (max_abs(q) + max_abs(p.point)));
    // scene.h: u = <P − point, u_axis>, v = <P − point, v_axis>
    h.uv = Vec2<Real>(glm::dot(q - p.point, p.u_axis), glm::dot(q - p.point, p.v_axis));
    h.u = h.uv.x;
    h.v = h.uv.y;
    return h;
}

template std::optional<Candidate<float>> intersect_plane(const PlaneShape<float>&, const Ray<float>&);
template std::optional<Candidate<double>> intersect_plane(const PlaneShape<double>&, const Ray<double>&);
template Hit<float> plane_hit(const PlaneShape<float>&, const Ray<float>&, const Candidate<float>&);
template Hit<double> plane_hit(const PlaneShape<double>&, const Ray<double>&, const Candidate<double>&);

}  // namespace luz::ref
