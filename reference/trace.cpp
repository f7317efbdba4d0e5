// The ray tree (docs/model.md "Ray tracing", scene.h "How a hit combines" and "The ray tree"):
// shade the hit locally, then follow the mirror ray and the transmitted ray, recursively.
#include "materials.h"
#include "offset.h"
#include "world.h"

#include <algorithm>

namespace luz::ref {

template <class Real>
Children<Real> Renderer<Real>::children(const Ray<Real>& ray, const Hit<Real>& hit) const {
    const World<Real>& w = *world_;
    const Material& m = w.scene.materials[static_cast<std::size_t>(hit.material)];
    const Combination weights = combination(m);
    Children<Real> out;
    out.local_weight = weights.local;

    // The normal that bends rays: the interpolated one on smooth triangles (Gouraud and Phong),
    // else the face normal; turned to the side the ray came from like the shading normal
    // (shade.cpp): the geometric side decides, for the turn and for entering or leaving (scene.h).
    const bool flat = hit.kind == Kind::Triangle && m.shading == MeshShading::Flat;
    const bool back_side = glm::dot(ray.direction, hit.geometric_normal) > 0;
    Vec3<Real> n = flat ? hit.geometric_normal : hit.shading_normal;
    if (back_side) n = -n;
    const Vec3<Real>& d = ray.direction;

    Color mirror = weights.mirror;
    Color transmitted = weights.transmitted;
    std::optional<Vec3<Real>> transmitted_direction;
    if (any_positive(transmitted)) {
        if (!weights.refracts) {
            transmitted_direction = d;  // Interpolated and Filtered: straight on
        } else {
            // Snell (docs/model.md): eta = eta_i/eta_r, cos_i = <N,V>, cos_r = sqrt(1 − eta²(1 − cos_i²)),
            // T = −eta·V + (eta·cos_i − cos_r)·N. The geometric side decides entering or leaving.
            const Real eta = back_side ? Real(m.ior / m.ior_outside) : Real(m.ior_outside / m.ior);
            const Real cos_i = -glm::dot(n, d);
            const Real k = Real(1) - eta * eta * (Real(1) - cos_i * cos_i);
            if (k < 0) {  // total internal reflection: the transmitted share joins the mirror ray
                mirror += transmitted;
                transmitted = Color(0.0);
                out.total_internal_reflection = true;
            } else {
                transmitted_direction = glm::normalize(eta * d + (eta * cos_i - std::sqrt(k)) * n);
            }
        }
    }
    if (any_positive(mirror)) {
        const Vec3<Real> r = glm::normalize(d - Real(2) * glm::dot(d, n) * n);
        SecondaryRay<Real> s;
        s.ray.origin = offset_origin(hit.point, hit.error, hit.geometric_normal, r);
        s.ray.direction = r;
        s.weight = mirror;
        out.mirror = s;
    }
    if (transmitted_direction && any_positive(transmitted)) {
        SecondaryRay<Real> s;
        s.ray.origin = offset_origin(hit.point, hit.error, hit.geometric_normal, *transmitted_direction);
        s.ray.direction = *transmitted_direction;
        s.weight = transmitted;
        out.transmitted = s;
    }
    return out;
}

template <class Real>
Color Renderer<Real>::trace(const Ray<Real>& ray, int depth, const Color& weight, int px, int py,
                            RayCounts* counts) const {
    const World<Real>& w = *world_;
    // A NaN or Inf component, or no direction at all: terminate, never propagate NaN.
    if (!is_finite(ray.origin) || !is_finite(ray.direction) || !(glm::dot(ray.direction, ray.direction) > 0)) {
        if (counts) ++counts->invalid;
        return Color(0.0);
    }
    const std::optional<Hit<Real>> hit = intersect(ray, px, py);
    if (!hit) return w.scene.background;
    if (depth == 1 && counts) ++counts->eye_hit;

    Color colour(0.0);
    const Children<Real> kids = children(ray, *hit);
    // Shaded even where the local weight is 0 (kt = 1): scene.h counts the shadow rays of every
    // hit, with no weight condition, and the kernels count the same.
    colour += kids.local_weight * shade_local(ray, *hit, px, py, counts);

    // A child of depth k+1 is spawned only if k+1 <= max_depth, its accumulated weight has a
    // positive channel and (cut-off on) its largest channel reaches the cut-off (scene.h).
    auto follow = [&](const SecondaryRay<Real>& child, std::uint64_t RayCounts::*counter) {
        const Color accumulated = weight * child.weight;
        if (depth + 1 > w.scene.max_depth || !any_positive(accumulated)) return;
        if (w.scene.cutoff > 0 && std::max({accumulated.r, accumulated.g, accumulated.b}) < w.scene.cutoff) return;
        if (counts) ++(counts->*counter);
        colour += child.weight * trace(child.ray, depth + 1, accumulated, px, py, counts);
    };
    if (kids.mirror) follow(*kids.mirror, &RayCounts::reflected);
    if (kids.transmitted) follow(*kids.transmitted, &RayCounts::refracted);
    return colour;
}

template Children<float> Renderer<float>::children(const Ray<float>&, const Hit<float>&) const;
template Children<double> Renderer<double>::children(const Ray<double>&, const Hit<double>&) const;
template Color Renderer<float>::trace(const Ray<float>&, int, const Color&, int, int, RayCounts*) const;
template Color Renderer<double>::trace(const Ray<double>&, int, const Color&, int, int, RayCounts*) const;

}  // namespace luz::ref
