// Ray/sphere intersection with the numerically stable quadratic of Haines, Günther and
// Akenine-Möller, "Precision Improvements for Ray/Sphere Intersection" (Ray Tracing Gems, ch. 7):
// the discriminant is computed from the distance between the centre and the ray's closest
// point (no cancellation for small spheres far away), and the two roots as c/q and q/a
// (no cancellation between b and the root).
#include "shapes.h"

#include <algorithm>
#include <cmath>

namespace luz::ref {

template <class Real>
std::optional<Candidate<Real>> intersect_sphere(const SphereShape<Real>& s, const Ray<Real>& ray) {
    const Vec3<Real> f = ray.origin - s.centre;
    const Vec3<Real>& d = ray.direction;
    const Real a = glm::dot(d, d);
    const Real b = -glm::dot(f, d);              // the roots are (b ± sqrt(a·disc))/a
    const Vec3<Real> closest = f + (b / a) * d;  // from the centre to the ray's closest point
    const Real r2 = s.radius * s.radius;
    const Real disc = r2 - glm::dot(closest, closest);
    if (!(disc >= 0)) return std::nullopt;  // also rejects NaN
    const Real c = glm::dot(f, f) - r2;
    const Real q = b + std::copysign(std::sqrt(a * disc), b);
    Real t0 = c / q;
    Real t1 = q / a;
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > ray.tmin && t0 < ray.tmax) return Candidate<Real>{t0};
    if (t1 > ray.tmin && t1 < ray.tmax) return Candidate<Real>{t1};
    return std::nullopt;
}

template <class Real>
Hit<Real> sphere_hit(const SphereShape<Real>& s, const Ray<Real>& ray, const Candidate<Real>& c) {
    Hit<Real> h;
    h.t = c.t;
    h.kind = Kind::Sphere;
    h.material = s.material;
    // Back onto the sphere: the point's error is then that of c + r·n, a few roundings of
    // |c| + r, however far the ray came from (pbrt-v4 §6.8.5 re-projects the same way). A spawned
    // ray's test decides inside or outside by |o − c|² − r², which rounds by a few ulps of r²:
    // the offset must clear that too (about 3 roundings of r); the bound covers both, doubled.
    const Vec3<Real> n = glm::normalize(ray.at(c.t) - s.centre);
    h.point = s.centre + s.radius * n;
    h.geometric_normal = n;
    h.shading_normal = n;
    h.error = gamma<Real>(16) * (glm::abs(s.centre) + Vec3<Real>(s.radius));
    // scene.h: u = 0.5 + atan2(n.x, n.z)/(2π), v = 0.5 + asin(n.y)/π
    const Real pi = Real(3.14159265358979323846);
    h.uv.x = Real(0.5) + std::atan2(n.x, n.z) / (2 * pi);
    h.uv.y = Real(0.5) + std::asin(std::clamp(n.y, Real(-1), Real(1))) / pi;
    h.u = h.uv.x;
    h.v = h.uv.y;
    return h;
}

template std::optional<Candidate<float>> intersect_sphere(const SphereShape<float>&, const Ray<float>&);
template std::optional<Candidate<double>> intersect_sphere(const SphereShape<double>&, const Ray<double>&);
template Hit<float> sphere_hit(const SphereShape<float>&, const Ray<float>&, const Candidate<float>&);
template Hit<double> sphere_hit(const SphereShape<double>&, const Ray<double>&, const Candidate<double>&);

}  // namespace luz::ref
