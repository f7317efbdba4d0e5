// Local shading (scene.h, "Materials"): ambient plus every light point that reaches the surface,
//   local = Ka·Ia + Σ f(d)·Il·[Kd·<N,L> + Ks·spec]
// with Ka and Kd multiplied by the texture. Flat and Phong triangles evaluate it at the hit with
// the face normal or the interpolated one; Gouraud triangles at their three vertices, each with
// its own normal, view direction and shadow rays, and interpolate the three colours with the
// hit's barycentrics.
#include "lighting.h"
#include "materials.h"
#include "offset.h"
#include "terminator.h"
#include "texture.h"
#include "world.h"

#include <limits>

namespace luz::ref {

namespace {

enum class NormalSource { Geometric, Interpolated, Vertices };

template <class Real> NormalSource normal_source(const World<Real>& w, const Hit<Real>& hit, const Material& m) {
    if (hit.kind != Kind::Triangle || !w.triangles[static_cast<std::size_t>(hit.index)].has_normals)
        return NormalSource::Geometric;
    switch (m.shading) {
    case MeshShading::Flat: return NormalSource::Geometric;
    case MeshShading::Gouraud: return NormalSource::Vertices;
    case MeshShading::Phong: return NormalSource::Interpolated;
    }
    return NormalSource::Geometric;
}

}  // namespace

template <class Real>
Color Renderer<Real>::shade_local(const Ray<Real>& ray, const Hit<Real>& hit, int px, int py, RayCounts* counts) const {
    const World<Real>& w = *world_;
    const Material& m = w.scene.materials[static_cast<std::size_t>(hit.material)];
    auto texture_at = [&](const glm::dvec2& uv) {
        return m.texture >= 0 ? texture_colour(w.scene.textures[static_cast<std::size_t>(m.texture)], uv) : Color(1.0);
    };

    // Every surface is two-sided, and the geometric side the ray came from decides which way
    // the normals face (scene.h): where the ray meets the back of the surface, the face normal
    // and the shading (or vertex) normals are all negated. An interpolated normal is therefore
    // never turned on its own at a silhouette.
    const Real side = glm::dot(ray.direction, hit.geometric_normal) > 0 ? Real(-1) : Real(1);

    // The lighting model at one point P seen from direction V with normal N (already turned) and
    // the texture colour there. `error` is P's rounding-error bound, for the shadow rays' origins;
    // `smooth`, where not null, P* − P of a smooth triangle (terminator.h), for the same.
    auto lighting = [&](const Vec3<Real>& p, const Vec3<Real>& error, const Vec3<Real>& n, const Vec3<Real>& v,
                        const Color& tex, const Vec3<Real>* smooth = nullptr) {
        const Color ka = m.ka * tex, kd = m.kd * tex;
        Color sum = ka * w.scene.ambient;
        for (const LightPoint<Real>& light : w.light_points) {
            Vec3<Real> l = light.position;
            Real d = std::numeric_limits<Real>::infinity();
            if (!light.at_infinity) {
                const Vec3<Real> to = light.position - p;
                d = glm::length(to);
                if (!(d > 0)) continue;  // a light on the surface: no direction to it
                l = to / d;
            }
            const Real n_dot_l = glm::dot(n, l);
            if (!(n_dot_l > 0)) continue;  // facing away: no shadow ray (scene.h)
            Vec3<Real> origin;
            if (!smooth || !smooth_shadow_origin(p, error, side * hit.geometric_normal, n, *smooth, l, &origin))
                origin = offset_origin(p, error, hit.geometric_normal, l);
            const Color through = shadow_transmission(origin, light.position, light.at_infinity, px, py, counts);
            if (!any_positive(through)) continue;
            const double f = light.at_infinity ? 1.0 : attenuation(light.attenuation, double(d));
            const double spec = double(specular(m.specular, n, l, v, m.ns));
            sum += f * light.intensity * through * (kd * double(n_dot_l) + m.ks * spec);
        }
        return sum;
    };

    const Vec3<Real> v = -ray.direction;
    switch (normal_source(w, hit, m)) {
    case NormalSource::Geometric: return lighting(hit.point, hit.error, side * hit.geometric_normal, v, texture_at(hit.uv));
    case NormalSource::Interpolated: {
        // Near the terminator the shadow rays start from the smooth surface (terminator.h).
        const TriangleShape<Real>& tri = w.triangles[static_cast<std::size_t>(hit.index)];
        const Vec3<Real> normals[3] = {side * tri.n[0], side * tri.n[1], side * tri.n[2]};
        const Real weights[3] = {Real(1) - hit.u - hit.v, hit.u, hit.v};
        const Vec3<Real> towards = smooth_surface_offset(hit.point, tri.p, normals, weights);
        return lighting(hit.point, hit.error, side * hit.shading_normal, v, texture_at(hit.uv), &towards);
    }
    case NormalSource::Vertices: {
        // Gouraud: the model at each vertex, with its normal, its own view direction (from the
        // vertex to the ray origin), its texture coordinates (the triangle's corners (0,0),
        // (1,0), (0,1) when it has none) and its own shadow rays; then interpolated.
        const TriangleShape<Real>& tri = w.triangles[static_cast<std::size_t>(hit.index)];
        const Real b[3] = {Real(1) - hit.u - hit.v, hit.u, hit.v};
        const glm::dvec2 corner_uv[3] = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
        Color sum(0.0);
        for (int k = 0; k < 3; ++k) {
            const Vec3<Real> vk = glm::normalize(ray.origin - tri.p[k]);
            const Color tex = texture_at(tri.has_uvs ? tri.uv[k] : corner_uv[k]);
            sum += double(b[k]) * lighting(tri.p[k], vertex_error(tri.p[k]), side * tri.n[k], vk, tex);
        }
        return sum;
    }
    }
    return Color(0.0);
}

template Color Renderer<float>::shade_local(const Ray<float>&, const Hit<float>&, int, int, RayCounts*) const;
template Color Renderer<double>::shade_local(const Ray<double>&, const Hit<double>&, int, int, RayCounts*) const;

}  // namespace luz::ref
