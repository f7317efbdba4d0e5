// The shadow terminator of coarse smooth meshes (docs/reference.md, "Spawned rays"): Hanika,
// "Hacking the Shadow Terminator" (Ray Tracing Gems II, ch. 4), applied where Blender's Cycles
// applies it (shadow rays from triangles shaded by interpolated normals, blended in near the
// terminator only). Written from the chapter, independently of the kernels' geom/terminator.h.
//
// The hit p of a flat facet is moved to where the smooth surface of the vertex normals would be:
// projected onto each vertex's tangent plane where it lies below it, the projections interpolated
// with p's barycentrics b_k:  p' = p − Σ b_k·min(0, <p − p_k, n_k>)·n_k.  A shadow ray towards a
// light above the facet (<Ng,L> >= 0) starts from p + a·(p' − p), with Cycles' blend
//   a = clamp(2 − (<Ng,L> + <N,L>)/c, 0, 1) where <N,L> < c, else clamp(1 − <Ng,L>/c, 0, 1), c = 0.1.
#pragma once

#include "offset.h"
#include "reference.h"
#include "vec.h"

#include <algorithm>

namespace luz::ref {

template <class Real>
Vec3<Real> terminator_lift(const Vec3<Real>& p, const Vec3<Real> (&vertex)[3], const Vec3<Real> (&normal)[3], const Real (&b)[3]) {
    Vec3<Real> lift(0);
    for (int k = 0; k < 3; ++k) lift += (b[k] * std::min(Real(0), glm::dot(p - vertex[k], normal[k]))) * normal[k];
    return p - lift;
}

template <class Real> Real terminator_amount(Real n_dot_l, Real ng_dot_l) {
    const Real c = Real(0.1);
    const Real a = n_dot_l < c ? Real(2) - (ng_dot_l + n_dot_l) / c : Real(1) - ng_dot_l / c;
    return std::clamp(a, Real(0), Real(1));
}

// Where a shadow ray towards unit direction l starts before its offset: p, or near the terminator
// p moved towards its lift (ng and n on the viewer's side, as the shading uses them). A lifted
// origin lies above the facet (on ng's side) whichever side of it the light is on.
template <class Real>
Vec3<Real> terminator_start(const Vec3<Real>& p, const Vec3<Real>& lifted, const Vec3<Real>& ng, const Vec3<Real>& n,
                            const Vec3<Real>& l) {
    const Real a = terminator_amount(glm::dot(n, l), glm::dot(ng, l));
    return a > 0 ? p + a * (lifted - p) : p;
}

// A shadow ray from a lifted origin towards a light below the facet's plane may cross its own
// facet: like Cycles (a shadow ray never hits the primitive it leaves), it then goes on from the
// far side of that facet. `renderer` is a ref::Renderer; returns the origin to trace from.
template <class Renderer, class Real>
Vec3<Real> past_own_facet(const Renderer& renderer, const Vec3<Real>& origin, const Vec3<Real>& l, Real tmax, int triangle, int px,
                          int py) {
    Ray<Real> ray;
    ray.origin = origin;
    ray.direction = l;
    ray.tmax = tmax;
    const auto own = renderer.intersect(ray, px, py);
    if (!own || own->kind != Kind::Triangle || own->index != triangle) return origin;
    return offset_origin(own->point, own->error, own->geometric_normal, l);
}

// The rounding bound of the lift (the differences p − p_k, the dot products, the sum): a few
// roundings of the coordinates involved.
template <class Real> Vec3<Real> terminator_error(const Vec3<Real>& p, const Vec3<Real> (&vertex)[3]) {
    Real m = max_abs(p);
    for (const Vec3<Real>& v : vertex) m = std::max(m, max_abs(v));
    return Vec3<Real>(gamma<Real>(8) * m);
}

}  // namespace luz::ref
