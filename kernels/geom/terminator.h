// The shadow terminator of coarse smooth meshes: Hanika, "Hacking the Shadow Terminator" (Ray
// Tracing Gems II, ch. 4), applied as Blender's Cycles applies it (kernel/light/sample.h,
// shadow_ray_offset: shadow rays only, from triangles shaded by interpolated normals, and only
// near the terminator).
//
// An interpolated normal lights a point of a flat facet that the facet itself shadows: near the
// terminator the shadow ray leaves at a grazing angle and the neighbouring facets, which bulge
// above the flat one towards the smooth surface the normals describe, block it: a notched,
// faceted shadow edge. Hanika moves the shadow ray's origin to where the smooth surface would
// be: the hit is projected onto each vertex's tangent plane when it lies below it, and the three
// projections are interpolated with the hit's barycentrics,
//   p' = p − Σ_k b_k · min(0, <p − p_k, n_k>) · n_k,
// which is p itself on a flat mesh (all n_k the face normal) and at the vertices. Cycles blends
// the lift in only where <N,L> or <Ng,L> is below a cut-off (0.1 by default), so that shadow
// rays away from the terminator, and contact shadows, start where they always did:
//   amount = clamp(2 − (<Ng,L> + <N,L>)/c, 0, 1) where <N,L> < c, else clamp(1 − <Ng,L>/c, 0, 1).
#pragma once

#include "geom/vec.h"

#define LUZ_TERMINATOR_CUTOFF 0.1f

// The lifted point; n0..n2 turned to the side the shading normal faces (the viewer's).
LUZ_INLINE real3 terminator_lift(real3 p, real3 p0, real3 p1, real3 p2, real3 n0, real3 n1, real3 n2, real b0, real b1, real b2) {
    const real d0 = fmin((real)0, dot3(p - p0, n0)), d1 = fmin((real)0, dot3(p - p1, n1)), d2 = fmin((real)0, dot3(p - p2, n2));
    return p - (n0 * (b0 * d0) + n1 * (b1 * d1) + n2 * (b2 * d2));
}

// How much of the lift a shadow ray towards l takes (Cycles' blend): n_dot_l = <N,L> with the
// shading normal, ng_dot_l = <Ng,L> with the geometric normal on the same side.
LUZ_INLINE real terminator_amount(real n_dot_l, real ng_dot_l) {
    const real c = LUZ_TERMINATOR_CUTOFF;
    const real a = n_dot_l < c ? 2.0f - (ng_dot_l + n_dot_l) / c : 1.0f - ng_dot_l / c;
    return clamp(a, (real)0, (real)1);
}
