// Shadow rays (scene.h, "Shadows"): an opaque occluder blocks the light; a transparent one lets
// through kt (kt·Ot when Filtered) each time the ray crosses it; a dropped mask surface is not
// there. The ray is traced as segments from occluder to occluder, each segment one shadow ray
// in the counters.
#include "materials.h"
#include "offset.h"
#include "world.h"

namespace luz::ref {

template <class Real>
Color Renderer<Real>::shadow_transmission(const Vec3<Real>& origin, const Vec3<Real>& target, bool target_at_infinity,
                                          int px, int py, RayCounts* counts) const {
    const World<Real>& w = *world_;
    Color through(1.0);
    Vec3<Real> from = origin;
    for (std::size_t segment = 0;; ++segment) {
        if (segment == w.max_shadow_segments) {  // cannot happen unless an offset failed
            if (counts) ++counts->invalid;
            return Color(0.0);
        }
        Ray<Real> ray;
        ray.origin = from;
        if (target_at_infinity) {
            ray.direction = target;
        } else {
            const Vec3<Real> to = target - from;
            const Real distance = glm::length(to);
            ray.direction = to / distance;
            ray.tmax = shadow_ray_end(distance, from, target);
        }
        if (counts) ++counts->shadow;
        if (!(ray.tmax > 0)) return through;  // the light is right there: nothing in between

        if (!w.transparent_occluders) {  // the first opaque surface decides: an any-hit query
            return occluded(ray, px, py) ? Color(0.0) : through;
        }
        const std::optional<Hit<Real>> hit = intersect(ray, px, py);
        if (!hit) return through;
        through *= shadow_filter(w.scene.materials[static_cast<std::size_t>(hit->material)], w.scene.opaque_shadows);
        if (!any_positive(through)) return Color(0.0);
        from = offset_origin(hit->point, hit->error, hit->geometric_normal, ray.direction);
    }
}

template Color Renderer<float>::shadow_transmission(const Vec3<float>&, const Vec3<float>&, bool, int, int,
                                                    RayCounts*) const;
template Color Renderer<double>::shadow_transmission(const Vec3<double>&, const Vec3<double>&, bool, int, int,
                                                     RayCounts*) const;

}  // namespace luz::ref
