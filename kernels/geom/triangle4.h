// Watertight ray/triangle intersection, four triangles at once (one BVH leaf, structure of
// arrays, a lane each): Woop, Benthin and Wald, "Watertight Ray/Triangle Intersection", JCGT
// 2(1), 2013. The ray is sheared so that it runs along +z; the three edge functions are
// evaluated in that 2D frame, exactly antisymmetric for an edge two triangles share (hence no
// ray slips through; FP contraction is off, compat.h, for that reason). The ray's permutation
// (kx, ky, kz) selects which coordinate array plays x, y and z, so it costs nothing per
// triangle. (pbrt-v4 also rejects hits within its bound on t's error, δt; for grazing rays that
// bound exceeds the distance itself — det is tiny — and it dropped clearly valid far hits, so
// spawned rays rely on the origin offset alone here, geom/offset.h.)
#pragma once

#include "geom/triangle_fp64.h"
#include "geom/vec.h"

// Per-ray setup: the permutation, the shear and the origin's permuted coordinates.
typedef struct TriangleRay4 {
    int kx, ky, kz;
    real sx, sy, sz;
    real ox, oy, oz;  // o[kx], o[ky], o[kz]
    // d[kx], d[ky], d[kz]: the double test's shear (geom/triangle_fp64.h). Set in every kernel,
    // so that no function body needs an #if; the float ones never read them (their stores cost
    // 0.12 % of teapot_s12's kernel instructions, scripts/kernel-instructions.sh at 384²).
    real dx, dy, dz;
} TriangleRay4;

LUZ_INLINE real component(real3 v, int k) { return k == 0 ? v.x : (k == 1 ? v.y : v.z); }
#if defined(__OPENCL_VERSION__) && LUZ_TRIANGLE_FP64 && !defined(LUZ_REAL_IS_DOUBLE)
LUZ_INLINE real lane4(real4 v, int l) { return l == 0 ? v.x : (l == 1 ? v.y : (l == 2 ? v.z : v.w)); }
#endif

LUZ_INLINE TriangleRay4 triangle4_ray_setup(real3 o, real3 d) {
    const real ax = fabs(d.x), ay = fabs(d.y), az = fabs(d.z);
    TriangleRay4 r;
    r.kz = (ax > ay) ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    r.kx = r.kz == 2 ? 0 : r.kz + 1;
    r.ky = r.kx == 2 ? 0 : r.kx + 1;
    const real dz = component(d, r.kz);
    if (dz < 0) {  // keep the winding: swap kx and ky
        const int s = r.kx;
        r.kx = r.ky;
        r.ky = s;
    }
    r.sx = component(d, r.kx) / dz;
    r.sy = component(d, r.ky) / dz;
    r.sz = 1 / dz;
    r.ox = component(o, r.kx);
    r.oy = component(o, r.ky);
    r.oz = component(o, r.kz);
    r.dx = component(d, r.kx);
    r.dy = component(d, r.ky);
    r.dz = dz;
    return r;
}

// The lanes whose edge functions mix signs: the ray passes outside the triangle.
LUZ_INLINE real_mask4 signs_mixed4(real4 u, real4 v, real4 w) {
    const real4 zero = make_real4_s(0);
    return ((u < zero) | (v < zero) | (w < zero)) & ((u > zero) | (v > zero) | (w > zero));
}

// The edge functions u, v, w of four sheared triangles (a, b, c in the ray's frame), and the
// lanes where they mix signs.
LUZ_INLINE real_mask4 edge_functions4(real4 ax, real4 ay, real4 bx, real4 by, real4 cx, real4 cy, LUZ_PRIVATE real4* u,
                                      LUZ_PRIVATE real4* v, LUZ_PRIVATE real4* w) {
    *u = cx * by - cy * bx;
    *v = ax * cy - ay * cx;
    *w = bx * ay - by * ax;
    return signs_mixed4(*u, *v, *w);
}

// edge_functions4, with double on the device its exact fallback: an edge function of exactly
// zero may be a rounding artefact, so they are redone in double (the paper's fallback), so that a
// ray through a shared edge or vertex hits exactly one side. Only the lanes with a zero, as the
// scalar test does per triangle.
#if defined(LUZ_DEVICE_HAS_FP64) && !defined(LUZ_REAL_IS_DOUBLE)
LUZ_INLINE real_mask4 edges4(real4 ax, real4 ay, real4 bx, real4 by, real4 cx, real4 cy, LUZ_PRIVATE real4* u,
                             LUZ_PRIVATE real4* v, LUZ_PRIVATE real4* w) {
    const real_mask4 mixed = edge_functions4(ax, ay, bx, by, cx, cy, u, v, w);
    const real4 zero = make_real4_s(0);
    const int4 zero_lanes = (*u == zero) | (*v == zero) | (*w == zero);
    if (lane_bits(zero_lanes) == 0) return mixed;
    const double4 dax = convert_double4(ax), day = convert_double4(ay), dbx = convert_double4(bx);
    const double4 dby = convert_double4(by), dcx = convert_double4(cx), dcy = convert_double4(cy);
    *u = select(*u, convert_float4(dcx * dby - dcy * dbx), zero_lanes);
    *v = select(*v, convert_float4(dax * dcy - day * dcx), zero_lanes);
    *w = select(*w, convert_float4(dbx * day - dby * dax), zero_lanes);
    return signs_mixed4(*u, *v, *w);
}
#else
LUZ_INLINE real_mask4 edges4(real4 ax, real4 ay, real4 bx, real4 by, real4 cx, real4 cy, LUZ_PRIVATE real4* u,
                             LUZ_PRIVATE real4* v, LUZ_PRIVATE real4* w) {
    return edge_functions4(ax, ay, bx, by, cx, cy, u, v, w);
}
#endif

// 1 + 2^-20: more than the relative error of det·tmax and tt/det (a few ulps of float).
#define LUZ_TRIANGLE_TMAX_SLACK 1.00000095367431640625f

// p0[k], p1[k], p2[k]: coordinate k of the three vertices of the four triangles. Returns the
// lanes hit in (tmin, tmax] among the first `count` as bits, with t and the barycentrics of p1
// and p2 per lane. tmax is inclusive so that the caller can break exact ties between surfaces
// (stages/traverse.h); callers that need the open interval compare t with tmax themselves.
#if LUZ_TRIANGLES_IN_DOUBLE
// Scenes whose triangles float cannot place: each lane in double (geom/triangle_fp64.h).
LUZ_INLINE int triangle4_intersect(const TriangleRay4* r, const LUZ_PRIVATE real4* p0, const LUZ_PRIVATE real4* p1,
                                   const LUZ_PRIVATE real4* p2, real tmin, real tmax, int count, LUZ_PRIVATE real4* t4,
                                   LUZ_PRIVATE real4* b1, LUZ_PRIVATE real4* b2) {
    float t[4] = {0.0f, 0.0f, 0.0f, 0.0f}, u[4] = {0.0f, 0.0f, 0.0f, 0.0f}, v[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const float3 o = make_float3(r->ox, r->oy, r->oz), d = make_float3(r->dx, r->dy, r->dz);
    int bits = 0;
    for (int i = 0; i < count; ++i) {
        const float3 a = make_float3(lane4(p0[r->kx], i), lane4(p0[r->ky], i), lane4(p0[r->kz], i));
        const float3 b = make_float3(lane4(p1[r->kx], i), lane4(p1[r->ky], i), lane4(p1[r->kz], i));
        const float3 c = make_float3(lane4(p2[r->kx], i), lane4(p2[r->ky], i), lane4(p2[r->kz], i));
        if (triangle_hit_fp64(a, b, c, o, d, tmin, tmax, &t[i], &u[i], &v[i])) bits |= 1 << i;
    }
    *t4 = make_real4(t[0], t[1], t[2], t[3]);
    *b1 = make_real4(u[0], u[1], u[2], u[3]);
    *b2 = make_real4(v[0], v[1], v[2], v[3]);
    return bits;
}
#else
LUZ_INLINE int triangle4_intersect(const TriangleRay4* r, const LUZ_PRIVATE real4* p0, const LUZ_PRIVATE real4* p1,
                                   const LUZ_PRIVATE real4* p2, real tmin, real tmax, int count, LUZ_PRIVATE real4* t4,
                                   LUZ_PRIVATE real4* b1, LUZ_PRIVATE real4* b2) {
    const real4 ox = make_real4_s(r->ox), oy = make_real4_s(r->oy), oz = make_real4_s(r->oz);
    const real4 az_ = p0[r->kz] - oz, bz_ = p1[r->kz] - oz, cz_ = p2[r->kz] - oz;
    const real4 ax = (p0[r->kx] - ox) - az_ * r->sx, ay = (p0[r->ky] - oy) - az_ * r->sy;
    const real4 bx = (p1[r->kx] - ox) - bz_ * r->sx, by = (p1[r->ky] - oy) - bz_ * r->sy;
    const real4 cx = (p2[r->kx] - ox) - cz_ * r->sx, cy = (p2[r->ky] - oy) - cz_ * r->sy;
    real4 u, v, w;
    const real_mask4 mixed = edges4(ax, ay, bx, by, cx, cy, &u, &v, &w);
    const real4 zero = make_real4_s(0);
    const real4 det = u + v + w;
    const real4 tt = u * (az_ * r->sz) + v * (bz_ * r->sz) + w * (cz_ * r->sz);
    // Compare t·det with the bounds scaled by det, each side of the sign: no division for a miss.
    // The far bound is widened by a few ulps (the roundings of det·tmax and of tt/det), and the
    // hits are then held to t <= tmax exactly, so that a t equal to tmax is never lost to the
    // rounding of the scaled comparison.
    const real_mask4 pos = det > zero, neg = det < zero;
    const real4 lo = det * tmin, hi = det * (tmax * LUZ_TRIANGLE_TMAX_SLACK);
    const real_mask4 in_range = (pos & (tt > lo) & (tt <= hi)) | (neg & (tt < lo) & (tt >= hi));
    int bits = lane_bits(~mixed & in_range & lanes_below(count));
    if (bits == 0) return 0;
    const real4 inv = make_real4_s(1) / det;
    *t4 = tt * inv;
    bits &= lane_bits(*t4 <= make_real4_s(tmax));
    *b1 = v * inv;  // v multiplies p1's coordinates in tt: the barycentric of p1
    *b2 = w * inv;
    return bits;
}
#endif
