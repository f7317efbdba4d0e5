// The shadow terminator of coarse smooth meshes: Hanika, "Hacking the Shadow Terminator" (Ray
// Tracing Gems II, ch. 4), applied as Blender's Cycles applies it (kernel/light/sample.h,
// shadow_ray_smooth_surface_offset and shadow_ray_offset): shadow rays only, from triangles
// shaded by interpolated normals, blended in near the terminator. Compiles as OpenCL C and as
// C++ (the stages' host tests); the reference has its own double version (reference/terminator.h).
//
// An interpolated normal lights points of a flat facet that face away from the light: there the
// shadow ray leaves below the facet's plane, into the mesh, and the mesh's far side shadows it
// (the notched, faceted shadow edge of a coarse sphere). Hanika starts the shadow ray from where
// the smooth surface of the vertex normals would be: the hit p is projected onto each vertex's
// tangent plane where it lies below it, and the projections are blended by p's barycentrics,
//   p' = p + Σ_k b_k · max(0, −<p − p_k, n_k>) · n_k,
// p itself at the vertices, on flat facets (every n_k the face normal) and in concave regions.
// Cycles blends the lift in only near the terminator, so that other shadow rays (contact
// shadows) start where they always did: with c = 0.1,
//   a = clamp(2 − (<Ng,L> + <N,L>)/c, 0, 1) where <N,L> < c, else clamp(1 − <Ng,L>/c, 0, 1),
// which is 1 wherever <Ng,L> <= 0 < <N,L>: the lift is whole on both sides of <Ng,L> = 0, so the
// origin does not jump there. A lifted ray starts above the facet (offset to ng's side, as
// Cycles' rays from the lifted point do not skip their own facet when the light is below it);
// one that still meets its own facet is shadowed by it, as in Cycles.
#pragma once

#include "geom/vec.h"

#define LUZ_TERMINATOR_CUTOFF 0.1f

// The lift p' − p of point p (barycentrics b0..b2) of the triangle p0 p1 p2 whose vertex normals
// n0..n2 are turned to the side its shading normal faces.
LUZ_INLINE real3 terminator_lift(real3 p, real3 p0, real3 p1, real3 p2, real3 n0, real3 n1, real3 n2, real b0, real b1,
                                 real b2) {
    const real d0 = fmax((real)0, -dot3(p - p0, n0)), d1 = fmax((real)0, -dot3(p - p1, n1)),
               d2 = fmax((real)0, -dot3(p - p2, n2));
    return n0 * (b0 * d0) + n1 * (b1 * d1) + n2 * (b2 * d2);
}

// How much of the lift a shadow ray towards L takes (Cycles' blend): n_dot_l = <N,L> with the
// shading normal, ng_dot_l = <Ng,L> with the geometric normal on the same side.
LUZ_INLINE real terminator_amount(real n_dot_l, real ng_dot_l) {
    const real c = LUZ_TERMINATOR_CUTOFF, inv = 1.0f / LUZ_TERMINATOR_CUTOFF;  // a product per ray, not a division
    const real a = n_dot_l < c ? (real)2 - (ng_dot_l + n_dot_l) * inv : (real)1 - ng_dot_l * inv;
    return clamp(a, (real)0, (real)1);
}

// The rounding bound of the lifted point p + lift·a, per coordinate, from p's own bound err (a
// triangle's: γ(16) of its vertices' largest coordinate M, geom/offset.h): the lift's own
// rounding (the differences p − p_k, the dot products and the blend: within γ(8)·M, since
// |p − p_k| <= 2M and the clamped d_k <= |p − p_k|) is within err again, and the sum rounds once
// more (u of the result; γ(2) for the product a·lift too). The origin is offset by it away from
// the facet, so a lift smaller than its own error still starts above the facet.
LUZ_INLINE real3 terminator_error(real3 lifted, real3 err) { return err * 2.0f + fabs(lifted) * LUZ_GAMMA(2); }
