// The shadow terminator of coarse smooth meshes (docs/reference.md, "The shadow terminator"):
// Hanika, "Hacking the Shadow Terminator" (Ray Tracing Gems II, ch. 4), where Blender's Cycles
// applies it: the shadow rays of triangles shaded by interpolated normals, near the terminator.
// Written from the chapter and Cycles' description, independently of kernels/geom/terminator.h.
//
// A hit P on a flat facet is carried towards the smooth surface its vertex normals describe: for
// each vertex k, P's height above that vertex's tangent plane is h_k = <P − P_k, N_k>; where it
// is negative (P below the plane) P is projected onto the plane, P_k* = P − min(0, h_k)·N_k, else
// P_k* = P; the three are blended by P's barycentrics, P* = Σ w_k·P_k*. A shadow ray towards L
// starts from P + a·(P* − P), where Cycles' blend is
//   a = clamp(2 − (<Ng,L> + <N,L>)/c, 0, 1) if <N,L> < c, else clamp(1 − <Ng,L>/c, 0, 1), c = 0.1,
// offset off the facet on the side P* lies (the one it is taken on: only where P* − P points
// above the facet), whichever side the light is on.
#pragma once

#include "offset.h"
#include "vec.h"

#include <algorithm>

namespace luz::ref {

// P* − P for the triangle with vertices `vertex` and unit vertex normals `normal` (on the side
// the shading uses), P with barycentric weights w.
template <class Real>
Vec3<Real> smooth_surface_offset(const Vec3<Real>& p, const Vec3<Real> (&vertex)[3], const Vec3<Real> (&normal)[3],
                                 const Real (&w)[3]) {
    Vec3<Real> blended(0);
    for (int k = 0; k < 3; ++k) {
        const Real height = glm::dot(p - vertex[k], normal[k]);
        const Vec3<Real> projected = height < 0 ? p - height * normal[k] : p;
        blended += w[k] * (projected - p);
    }
    return blended;
}

// Cycles' blend of that offset for a shadow ray with <N,L> = n_dot_l and <Ng,L> = ng_dot_l.
template <class Real>
Real smooth_offset_share(Real n_dot_l, Real ng_dot_l) {
    const Real cutoff = Real(0.1);
    const Real share = n_dot_l < cutoff ? Real(2) - (ng_dot_l + n_dot_l) / cutoff : Real(1) - ng_dot_l / cutoff;
    return std::min(Real(1), std::max(Real(0), share));
}

// The origin of the shadow ray from P (rounding bound `error`, unit geometric normal ng on the
// viewer's side) towards unit direction l, for a smooth triangle whose P* − P is `towards`, when
// the terminator rule moves it (true, *origin set); false where it does not (no share, or P*
// not above the facet), and the ray starts as any other.
template <class Real>
bool smooth_shadow_origin(const Vec3<Real>& p, const Vec3<Real>& error, const Vec3<Real>& ng, const Vec3<Real>& n,
                          const Vec3<Real>& towards, const Vec3<Real>& l, Vec3<Real>* origin) {
    if (!(glm::dot(towards, ng) > 0)) return false;
    const Real share = smooth_offset_share(glm::dot(n, l), glm::dot(ng, l));
    if (!(share > 0)) return false;
    const Vec3<Real> start = p + share * towards;
    // P's bound, once more for the offset's own roundings, and those of the sum.
    Vec3<Real> bound;
    for (int i = 0; i < 3; ++i) bound[i] = Real(2) * error[i] + gamma<Real>(4) * std::abs(start[i]);
    *origin = offset_origin(start, bound, ng, ng);
    return true;
}

}  // namespace luz::ref
