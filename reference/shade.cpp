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
#include <optional>

namespace luz::ref {

namespace {

enum class NormalSource { Geometric, Interpolated, Vertices };

template <class Real>
NormalSource normal_source(const World<Real>& w, const Hit<Real>& hit, const Material& m) {
    if (hit.kind != Kind::Triangle || !w.triangles[static_cast<std::size_t>(hit.index)].has_normals)
        return NormalSource::Geometric;
    switch (m.shading) {
        case MeshShading::Flat:
            return NormalSource::Geometric;
        case MeshShading::Gouraud:
            return NormalSource::Vertices;
        case MeshShading::Phong:
            return NormalSource::Interpolated;
    }
    return NormalSource::Geometric;
}

// The lighting model of one hit: at one point with its normal (flat and Phong shading), or at
// each vertex of a Gouraud triangle.
template <class Real>
class LocalModel {
public:
    LocalModel(const Renderer<Real>& r, const World<Real>& w, const Ray<Real>& ray, const Hit<Real>& hit, int px,
               int py, RayCounts* counts)
        : r_(r),
          w_(w),
          m_(w.scene.materials[static_cast<std::size_t>(hit.material)]),
          ray_(ray),
          hit_(hit),
          px_(px),
          py_(py),
          counts_(counts),
          // Every surface is two-sided, and the geometric side the ray came from decides which
          // way the normals face (scene.h): where the ray meets the back of the surface, the face
          // normal and the shading (or vertex) normals are all negated. An interpolated normal is
          // therefore never turned on its own at a silhouette.
          side_(glm::dot(ray.direction, hit.geometric_normal) > 0 ? Real(-1) : Real(1)) {}

    const Material& material() const { return m_; }

    // Flat shading, and triangles without vertex normals: the face normal.
    Color geometric() const {
        return at(hit_.point, hit_.error, side_ * hit_.geometric_normal, -ray_.direction, texture_at(hit_.uv));
    }

    // Phong: the interpolated normal. Near the terminator the shadow rays start from the smooth
    // surface (terminator.h).
    Color interpolated() const {
        const TriangleShape<Real>& tri = triangle();
        const Vec3<Real> normals[3] = {side_ * tri.n[0], side_ * tri.n[1], side_ * tri.n[2]};
        const Real weights[3] = {Real(1) - hit_.u - hit_.v, hit_.u, hit_.v};
        const Vec3<Real> towards = smooth_surface_offset(hit_.point, tri.p, normals, weights);
        return at(hit_.point, hit_.error, side_ * hit_.shading_normal, -ray_.direction, texture_at(hit_.uv), &towards);
    }

    // Gouraud: the model at each vertex, with its normal, its own view direction (from the
    // vertex to the ray origin), its texture coordinates (the triangle's corners (0,0), (1,0),
    // (0,1) when it has none) and its own shadow rays; then interpolated.
    Color gouraud() const {
        const TriangleShape<Real>& tri = triangle();
        const Real b[3] = {Real(1) - hit_.u - hit_.v, hit_.u, hit_.v};
        const glm::dvec2 corner_uv[3] = {{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}};
        Color sum(0.0);
        for (int k = 0; k < 3; ++k) {
            const Vec3<Real> vk = glm::normalize(ray_.origin - tri.p[k]);
            const Color tex = texture_at(tri.has_uvs ? tri.uv[k] : corner_uv[k]);
            sum += double(b[k]) * at(tri.p[k], vertex_error(tri.p[k]), side_ * tri.n[k], vk, tex);
        }
        return sum;
    }

private:
    const TriangleShape<Real>& triangle() const { return w_.triangles[static_cast<std::size_t>(hit_.index)]; }

    Color texture_at(const glm::dvec2& uv) const {
        return m_.texture >= 0 ? texture_colour(w_.scene.textures[static_cast<std::size_t>(m_.texture)], uv)
                               : Color(1.0);
    }

    // The model at one point P seen from direction V with normal N (already turned) and the
    // texture colour there. `error` is P's rounding-error bound, for the shadow rays' origins;
    // `smooth`, where not null, P* − P of a smooth triangle (terminator.h), for the same.
    Color at(const Vec3<Real>& p, const Vec3<Real>& error, const Vec3<Real>& n, const Vec3<Real>& v, const Color& tex,
             const Vec3<Real>* smooth = nullptr) const {
        const Color ka = m_.ka * tex, kd = m_.kd * tex;
        Color sum = ka * w_.scene.ambient;
        for (const LightPoint<Real>& light : w_.light_points)
            if (const std::optional<Color> c = from_light(light, p, error, n, v, kd, smooth)) sum += *c;
        return sum;
    }

    // One light point's term f(d)·Il·[Kd·<N,L> + Ks·spec], filtered by what its shadow ray
    // passes; none where the light is on the surface, behind it, or blocked.
    std::optional<Color> from_light(const LightPoint<Real>& light, const Vec3<Real>& p, const Vec3<Real>& error,
                                    const Vec3<Real>& n, const Vec3<Real>& v, const Color& kd,
                                    const Vec3<Real>* smooth) const {
        Vec3<Real> l = light.position;
        Real d = std::numeric_limits<Real>::infinity();
        if (!light.at_infinity) {
            const Vec3<Real> to = light.position - p;
            d = glm::length(to);
            if (!(d > 0)) return std::nullopt;  // a light on the surface: no direction to it
            l = to / d;
        }
        const Real n_dot_l = glm::dot(n, l);
        if (!(n_dot_l > 0)) return std::nullopt;  // facing away: no shadow ray (scene.h)
        Vec3<Real> origin;
        if (!smooth || !smooth_shadow_origin(p, error, side_ * hit_.geometric_normal, n, *smooth, l, &origin))
            origin = offset_origin(p, error, hit_.geometric_normal, l);
        const Color through = r_.shadow_transmission(origin, light.position, light.at_infinity, px_, py_, counts_);
        if (!any_positive(through)) return std::nullopt;
        const double f = light.at_infinity ? 1.0 : attenuation(light.attenuation, double(d));
        const double spec = double(specular(m_.specular, n, l, v, m_.ns));
        return f * light.intensity * through * (kd * double(n_dot_l) + m_.ks * spec);
    }

    const Renderer<Real>& r_;
    const World<Real>& w_;
    const Material& m_;
    const Ray<Real>& ray_;
    const Hit<Real>& hit_;
    int px_, py_;
    RayCounts* counts_;
    Real side_;
};

}  // namespace

template <class Real>
Color Renderer<Real>::shade_local(const Ray<Real>& ray, const Hit<Real>& hit, int px, int py, RayCounts* counts) const {
    const LocalModel<Real> model(*this, *world_, ray, hit, px, py, counts);
    switch (normal_source(*world_, hit, model.material())) {
        case NormalSource::Geometric:
            return model.geometric();
        case NormalSource::Interpolated:
            return model.interpolated();
        case NormalSource::Vertices:
            return model.gouraud();
    }
    return Color(0.0);
}

template Color Renderer<float>::shade_local(const Ray<float>&, const Hit<float>&, int, int, RayCounts*) const;
template Color Renderer<double>::shade_local(const Ray<double>&, const Hit<double>&, int, int, RayCounts*) const;

}  // namespace luz::ref
