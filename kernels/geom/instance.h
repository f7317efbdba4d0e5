// An instance's transforms (shared/types.h, LuzInstance) applied to rays, points and normals.
// The kernels enter an instance with the ray in object space and give the hit back in world
// space as the flattened copy would have it (scene.h: Instance), so that the two images agree:
// the triangle's vertices go to world space before the point, the normals and the error bounds
// are computed from them (stages/surface.h).
#pragma once

#include "geom/vec.h"
#include "shared/types.h"

// Row k of a 3x4 matrix applied to a point (w = 1) or a vector (w = 0).
LUZ_INLINE real3 rows_point(LUZ_GLOBAL const float4* m, real3 p) {
    return make_real3((real)m[0].x * p.x + (real)m[0].y * p.y + (real)m[0].z * p.z + (real)m[0].w,
                      (real)m[1].x * p.x + (real)m[1].y * p.y + (real)m[1].z * p.z + (real)m[1].w,
                      (real)m[2].x * p.x + (real)m[2].y * p.y + (real)m[2].z * p.z + (real)m[2].w);
}

LUZ_INLINE real3 rows_vector(LUZ_GLOBAL const float4* m, real3 v) {
    return make_real3((real)m[0].x * v.x + (real)m[0].y * v.y + (real)m[0].z * v.z,
                      (real)m[1].x * v.x + (real)m[1].y * v.y + (real)m[1].z * v.z,
                      (real)m[2].x * v.x + (real)m[2].y * v.y + (real)m[2].z * v.z);
}

// |M|·|v| + |t| per row: the magnitudes a transformed point's rounding scales with.
LUZ_INLINE real3 rows_magnitude(LUZ_GLOBAL const float4* m, real3 a) {
    return make_real3(
        fabs((real)m[0].x) * a.x + fabs((real)m[0].y) * a.y + fabs((real)m[0].z) * a.z + fabs((real)m[0].w),
        fabs((real)m[1].x) * a.x + fabs((real)m[1].y) * a.y + fabs((real)m[1].z) * a.z + fabs((real)m[1].w),
        fabs((real)m[2].x) * a.x + fabs((real)m[2].y) * a.y + fabs((real)m[2].z) * a.z + fabs((real)m[2].w));
}

// A normal by the inverse transpose of to_world, which is the transpose of to_object's 3x3 part:
// n' = Σ_k n_k · (row k of to_object), normalised.
LUZ_INLINE real3 instance_normal(LUZ_GLOBAL const LuzInstance* in, real3 n) {
    LUZ_GLOBAL const float4* m = in->to_object;
    return safe_normalize3(make_real3((real)m[0].x * n.x + (real)m[1].x * n.y + (real)m[2].x * n.z,
                                      (real)m[0].y * n.x + (real)m[1].y * n.y + (real)m[2].y * n.z,
                                      (real)m[0].z * n.x + (real)m[1].z * n.y + (real)m[2].z * n.z));
}

// What a world point of an instance's surface adds to the error bound of the same point computed
// from world vertices (triangle_own_point_error): the vertices' own rounding in to_world (γ(3) of
// |M|·|p_o| + |t| each, and the interpolation of those errors) and that of taking a spawned ray's
// origin back into object space (γ(3) of |M⁻¹|·|p| + |t'|, carried to world by |M|). |p_o| is
// bounded by |M⁻¹|·|p| + |t'|, so both terms are γ of A = |M|·(|M⁻¹|·|p| + |t'|) + |t|: γ(8) of it,
// with room for the products' own rounding.
LUZ_INLINE real3 instance_point_error(LUZ_GLOBAL const LuzInstance* in, real3 p) {
    const real3 object = rows_magnitude(in->to_object, fabs(p));
    return rows_magnitude(in->to_world, object) * LUZ_GAMMA(8);
}

// The world vertices' own rounding in to_world (γ(3) of |M|·|p_o,i| + |t| each), interpolated
// as the point is: the weights are a partition of 1 within rounding, so γ(4) of |M|·Σ|b_i·p_o,i| +
// |t|. `object` is Σ|b_i·p_o,i|. instance_point_error's |p| alone does not bound it where the
// vertices lie far from the point (a large triangle met near the origin), which the vertices'
// largest coordinate did while it was the triangles' bound (triangle_point_error).
LUZ_INLINE real3 instance_vertices_error(LUZ_GLOBAL const LuzInstance* in, real3 object) {
    return rows_magnitude(in->to_world, object) * LUZ_GAMMA(4);
}

LUZ_INLINE void instance_triangle_to_world(LUZ_GLOBAL const LuzInstance* in, LUZ_PRIVATE real3* p0,
                                           LUZ_PRIVATE real3* p1, LUZ_PRIVATE real3* p2) {
    *p0 = rows_point(in->to_world, *p0);
    *p1 = rows_point(in->to_world, *p1);
    *p2 = rows_point(in->to_world, *p2);
}

// Each vertex normal by the inverse transpose and normalised before they are interpolated, as the
// loader bakes them into a flattened copy (under a non-uniform scale the interpolation of the
// object's normals, transformed after, would weigh the three differently).
LUZ_INLINE void instance_normals_to_world(LUZ_GLOBAL const LuzInstance* in, LUZ_PRIVATE real3* n0,
                                          LUZ_PRIVATE real3* n1, LUZ_PRIVATE real3* n2) {
    *n0 = instance_normal(in, *n0);
    *n1 = instance_normal(in, *n1);
    *n2 = instance_normal(in, *n2);
}
