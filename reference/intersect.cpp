// Scene queries: the closest hit along a ray, and whether anything opaque lies on it.
#include "materials.h"
#include "world.h"

namespace luz::ref {

namespace {

// Visits every primitive that may meet the ray: through the BVH (planes are unbounded and
// always visited), or all of them. `tmax` may shrink while visiting; `visit` returns true to stop.
template <class Real, class Visit>
void for_each_candidate(const World<Real>& w, const Ray<Real>& ray, const Real& tmax, Visit&& visit) {
    if (w.options.acceleration == Acceleration::Bvh) {
        bool stopped = false;
        w.bvh.traverse(ray, tmax, [&](const PrimRef& p) { return stopped = visit(p); });
        if (stopped) return;
    } else {
        for (std::size_t i = 0; i < w.spheres.size(); ++i)
            if (visit(PrimRef{Kind::Sphere, static_cast<int>(i)})) return;
        for (std::size_t i = 0; i < w.triangles.size(); ++i)
            if (visit(PrimRef{Kind::Triangle, static_cast<int>(i)})) return;
        for (std::size_t i = 0; i < w.cones.size(); ++i)
            if (visit(PrimRef{Kind::Cone, static_cast<int>(i)})) return;
    }
    for (std::size_t i = 0; i < w.planes.size(); ++i)
        if (visit(PrimRef{Kind::Plane, static_cast<int>(i)})) return;
}

template <class Real>
int material_of(const World<Real>& w, const PrimRef& p) {
    const auto i = static_cast<std::size_t>(p.index);
    switch (p.kind) {
        case Kind::Sphere:
            return w.spheres[i].material;
        case Kind::Triangle:
            return w.triangles[i].material;
        case Kind::Cone:
            return w.cones[i].material;
        case Kind::Plane:
            return w.planes[i].material;
    }
    return 0;
}

template <class Real>
std::optional<Candidate<Real>> test(const World<Real>& w, const PrimRef& p, const Ray<Real>& ray) {
    const auto i = static_cast<std::size_t>(p.index);
    switch (p.kind) {
        case Kind::Sphere:
            return intersect_sphere(w.spheres[i], ray);
        case Kind::Triangle:
            return intersect_triangle(w.triangles[i], ray);
        case Kind::Cone:
            return intersect_cone(w.cones[i], ray);
        case Kind::Plane:
            return intersect_plane(w.planes[i], ray);
    }
    return std::nullopt;
}

template <class Real>
Hit<Real> complete(const World<Real>& w, const PrimRef& p, const Ray<Real>& ray, const Candidate<Real>& c) {
    const auto i = static_cast<std::size_t>(p.index);
    Hit<Real> h;
    switch (p.kind) {
        case Kind::Sphere:
            h = sphere_hit(w.spheres[i], ray, c);
            break;
        case Kind::Triangle:
            h = triangle_hit(w.triangles[i], ray, c);
            break;
        case Kind::Cone:
            h = cone_hit(w.cones[i], ray, c);
            break;
        case Kind::Plane:
            h = plane_hit(w.planes[i], ray, c);
            break;
    }
    h.index = p.index;
    return h;
}

bool before(const PrimRef& a, const PrimRef& b) { return a.kind != b.kind ? a.kind < b.kind : a.index < b.index; }

}  // namespace

template <class Real>
std::optional<Hit<Real>> Renderer<Real>::intersect(const Ray<Real>& ray, int px, int py) const {
    const World<Real>& w = *world_;
    Real closest = ray.tmax;
    std::optional<PrimRef> winner;
    Candidate<Real> best;
    for_each_candidate(w, ray, closest, [&](const PrimRef& p) {
        if (mask_drops(w.scene.materials[static_cast<std::size_t>(material_of(w, p))], px, py)) return false;
        const std::optional<Candidate<Real>> c = test(w, p, ray);
        if (!c) return false;
        // Equal distances go to the smaller (kind, index): the answer is then the same in any
        // visiting order, which is what makes the BVH agree exactly with brute force.
        if (c->t < closest || (c->t == closest && winner && before(p, *winner))) {
            closest = c->t;
            best = *c;
            winner = p;
        }
        return false;
    });
    if (!winner) return std::nullopt;
    return complete(w, *winner, ray, best);
}

template <class Real>
bool Renderer<Real>::occluded(const Ray<Real>& ray, int px, int py) const {
    const World<Real>& w = *world_;
    bool blocked = false;
    for_each_candidate(w, ray, ray.tmax, [&](const PrimRef& p) {
        const Material& m = w.scene.materials[static_cast<std::size_t>(material_of(w, p))];
        if (mask_drops(m, px, py) || any_positive(shadow_filter(m, w.scene.opaque_shadows))) return false;
        return blocked = test(w, p, ray).has_value();
    });
    return blocked;
}

template std::optional<Hit<float>> Renderer<float>::intersect(const Ray<float>&, int, int) const;
template std::optional<Hit<double>> Renderer<double>::intersect(const Ray<double>&, int, int) const;
template bool Renderer<float>::occluded(const Ray<float>&, int, int) const;
template bool Renderer<double>::occluded(const Ray<double>&, int, int) const;

}  // namespace luz::ref
