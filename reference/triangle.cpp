// Watertight ray/triangle intersection: Woop, Benthin and Wald, "Watertight Ray/Triangle
// Intersection", JCGT 2(1), 2013. The vertices are moved into a frame where the ray runs along
// +z from the origin, and the 2D edge functions U, V, W decide inside/outside; an edge shared by
// two triangles gives the same edge function (up to sign) in both, so no ray slips between
// them. Where an edge function comes out exactly 0 it is recomputed in a wider type, as the
// paper does (float -> double, double -> long double). Two-sided: both windings hit.
#include "shapes.h"

#include <cmath>
#include <type_traits>

namespace luz::ref {

namespace {

template <class Real>
using Wider = std::conditional_t<std::is_same_v<Real, float>, double, long double>;

int largest_axis(const glm::dvec3& v) { return v.x >= v.y ? (v.x >= v.z ? 0 : 2) : (v.y >= v.z ? 1 : 2); }

}  // namespace

template <class Real>
std::optional<Candidate<Real>> intersect_triangle(const TriangleShape<Real>& tri, const Ray<Real>& ray) {
    const Vec3<Real>& dir = ray.direction;
    // The ray's dominant axis becomes z; swapping x and y when it points down z keeps the
    // triangle's winding (and so the sign of the edge functions) as seen along the ray.
    const int kz = largest_axis(glm::abs(glm::dvec3(dir)));
    int kx = (kz + 1) % 3;
    int ky = (kx + 1) % 3;
    if (dir[kz] < 0) std::swap(kx, ky);
    const Real sx = dir[kx] / dir[kz];
    const Real sy = dir[ky] / dir[kz];
    const Real sz = Real(1) / dir[kz];

    const Vec3<Real> a = tri.p[0] - ray.origin;
    const Vec3<Real> b = tri.p[1] - ray.origin;
    const Vec3<Real> c = tri.p[2] - ray.origin;
    // Shear so the ray is the +z axis.
    const Real ax = a[kx] - sx * a[kz], ay = a[ky] - sy * a[kz];
    const Real bx = b[kx] - sx * b[kz], by = b[ky] - sy * b[kz];
    const Real cx = c[kx] - sx * c[kz], cy = c[ky] - sy * c[kz];

    Real u = cx * by - cy * bx;  // weight of p0
    Real v = ax * cy - ay * cx;  // weight of p1
    Real w = bx * ay - by * ax;  // weight of p2
    if (u == 0 || v == 0 || w == 0) {
        using W = Wider<Real>;
        u = Real(W(cx) * W(by) - W(cy) * W(bx));
        v = Real(W(ax) * W(cy) - W(ay) * W(cx));
        w = Real(W(bx) * W(ay) - W(by) * W(ax));
    }
    // Inside when all three have the same sign (0 counts as either: on an edge).
    if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return std::nullopt;
    const Real det = u + v + w;
    if (det == 0 || !std::isfinite(det)) return std::nullopt;  // edge-on, or a non-finite ray

    const Real az = sz * a[kz], bz = sz * b[kz], cz = sz * c[kz];
    const Real t = (u * az + v * bz + w * cz) / det;
    if (!(t > ray.tmin && t < ray.tmax)) return std::nullopt;
    return Candidate<Real>{t, v / det, w / det};
}

template <class Real>
Hit<Real> triangle_hit(const TriangleShape<Real>& tri, const Ray<Real>& ray, const Candidate<Real>& c) {
    (void)ray;
    Hit<Real> h;
    h.t = c.t;
    h.kind = Kind::Triangle;
    h.material = tri.material;
    const Real b0 = Real(1) - c.b1 - c.b2;
    // From the barycentrics rather than o + t·d: the point's error then scales with the
    // vertices' magnitudes only (pbrt-v4 §6.8.5: 7 roundings of |b0·p0| + |b1·p1| + |b2·p2|).
    h.point = b0 * tri.p[0] + c.b1 * tri.p[1] + c.b2 * tri.p[2];
    h.error = gamma<Real>(7) * (glm::abs(b0 * tri.p[0]) + glm::abs(c.b1 * tri.p[1]) + glm::abs(c.b2 * tri.p[2]));
    // A ray spawned here meets this triangle's test again, which works with the vertices moved
    // to the new origin and so rounds relative to their distances from it: near a vertex of a
    // big triangle that is far more than the point's own error. The offset must clear it too.
    Real reach = 0;
    for (const Vec3<Real>& p : tri.p) reach = std::fmax(reach, max_abs(p - h.point));
    h.error += Vec3<Real>(gamma<Real>(32) * reach);
    h.geometric_normal = glm::normalize(glm::cross(tri.p[1] - tri.p[0], tri.p[2] - tri.p[0]));
    h.shading_normal = h.geometric_normal;
    if (tri.has_normals) {
        const Vec3<Real> n = b0 * tri.n[0] + c.b1 * tri.n[1] + c.b2 * tri.n[2];
        // Opposite vertex normals can cancel; keep the face normal rather than divide by 0.
        if (glm::dot(n, n) > 0) h.shading_normal = glm::normalize(n);
        // Normals are trusted over the winding (pbrt's rule): where they shade, the face normal is
        // turned to the shading normal's side before shading's two-sided flip, so a clockwise
        // face with outward normals is lit like a counter-clockwise one (scene.h).
        if (tri.smooth && glm::dot(h.geometric_normal, h.shading_normal) < 0) h.geometric_normal = -h.geometric_normal;
    }
    h.u = c.b1;
    h.v = c.b2;
    if (tri.has_uvs) {
        const glm::dvec2 uv = double(b0) * tri.uv[0] + double(c.b1) * tri.uv[1] + double(c.b2) * tri.uv[2];
        h.uv = Vec2<Real>(uv);
    } else {
        h.uv = Vec2<Real>(c.b1, c.b2);  // scene.h: the barycentrics when the mesh has no uvs
    }
    return h;
}

template <class Real>
Vec3<Real> vertex_error(const Vec3<Real>& p) {
    return gamma<Real>(7) * glm::abs(p);
}

template std::optional<Candidate<float>> intersect_triangle(const TriangleShape<float>&, const Ray<float>&);
template std::optional<Candidate<double>> intersect_triangle(const TriangleShape<double>&, const Ray<double>&);
template Hit<float> triangle_hit(const TriangleShape<float>&, const Ray<float>&, const Candidate<float>&);
template Hit<double> triangle_hit(const TriangleShape<double>&, const Ray<double>&, const Candidate<double>&);
template Vec3<float> vertex_error(const Vec3<float>&);
template Vec3<double> vertex_error(const Vec3<double>&);

}  // namespace luz::ref
