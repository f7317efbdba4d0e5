// Watertight ray/triangle intersection: Woop, Benthin and Wald, "Watertight Ray/Triangle
// Intersection", JCGT 2(1), 2013. The ray is sheared so that it runs along +z; the three edge
// functions are evaluated in that 2D frame, exactly antisymmetric for an edge two triangles
// share (hence no ray slips through). FP contraction is off (compat.h) for that reason.
#pragma once

#include "geom/vec.h"

// Per-ray precomputation. The permutation (kx, ky, kz) is applied as dot products with
// one-hot/shear rows: sx_row·A = A[kx] − Sx·A[kz] exactly, since the products by 1 and 0 are
// exact and the sum adds one rounded product, as the paper's formula does.
typedef struct TriangleRay {
    real3 row_x;  // e_kx − Sx·e_kz
    real3 row_y;  // e_ky − Sy·e_kz
    real3 row_z;  // Sz·e_kz
} TriangleRay;

LUZ_INLINE real3 unit_axis(int k) {
    return make_real3(k == 0 ? 1.0f : 0.0f, k == 1 ? 1.0f : 0.0f, k == 2 ? 1.0f : 0.0f);
}

LUZ_INLINE TriangleRay triangle_ray_setup(real3 d) {
    const real ax = fabs(d.x), ay = fabs(d.y), az = fabs(d.z);
    const int kz = (ax > ay) ? (ax > az ? 0 : 2) : (ay > az ? 1 : 2);
    int kx = kz == 2 ? 0 : kz + 1;
    int ky = kx == 2 ? 0 : kx + 1;
    const real dz = kz == 0 ? d.x : (kz == 1 ? d.y : d.z);
    if (dz < 0.0f) {  // keep the winding: swap kx and ky
        const int s = kx;
        kx = ky;
        ky = s;
    }
    const real dx = kx == 0 ? d.x : (kx == 1 ? d.y : d.z);
    const real dy = ky == 0 ? d.x : (ky == 1 ? d.y : d.z);
    const real sx = dx / dz, sy = dy / dz, sz = 1.0f / dz;
    TriangleRay r;
    r.row_x = unit_axis(kx) - unit_axis(kz) * sx;
    r.row_y = unit_axis(ky) - unit_axis(kz) * sy;
    r.row_z = unit_axis(kz) * sz;
    return r;
}

// Returns the hit in (tmin, tmax): *t and the barycentrics *b1, *b2 of p1 and p2.
LUZ_INLINE bool triangle_intersect(const LUZ_PRIVATE TriangleRay* r, real3 o, real3 p0, real3 p1,
                                   real3 p2, real tmin, real tmax, LUZ_PRIVATE real* t,
                                   LUZ_PRIVATE real* b1, LUZ_PRIVATE real* b2) {
    const real3 a = p0 - o, b = p1 - o, c = p2 - o;
    const real ax = dot3(a, r->row_x), ay = dot3(a, r->row_y);
    const real bx = dot3(b, r->row_x), by = dot3(b, r->row_y);
    const real cx = dot3(c, r->row_x), cy = dot3(c, r->row_y);
    real u = cx * by - cy * bx;
    real v = ax * cy - ay * cx;
    real w = bx * ay - by * ax;
#ifdef LUZ_FP64
    // An edge function of exactly zero may be a rounding artefact: redo it in double (the paper's
    // fallback), so that a ray through a shared edge or vertex hits exactly one side.
    if (u == 0.0f || v == 0.0f || w == 0.0f) {
        u = (real)((double)cx * (double)by - (double)cy * (double)bx);
        v = (real)((double)ax * (double)cy - (double)ay * (double)cx);
        w = (real)((double)bx * (double)ay - (double)by * (double)ax);
    }
#endif
    if ((u < 0.0f || v < 0.0f || w < 0.0f) && (u > 0.0f || v > 0.0f || w > 0.0f)) return false;
    const real det = u + v + w;
    if (det == 0.0f) return false;
    const real az = dot3(a, r->row_z), bz = dot3(b, r->row_z), cz = dot3(c, r->row_z);
    const real tt = u * az + v * bz + w * cz;
    // Compare t·det with the bounds scaled by det, so no division happens for a miss.
    if (det > 0.0f) {
        if (!(tt > tmin * det && tt < tmax * det)) return false;
    } else {
        if (!(tt < tmin * det && tt > tmax * det)) return false;
    }
    const real inv = 1.0f / det;
    *t = tt * inv;
    *b1 = v * inv;  // v multiplies p1's coordinates in tt: the barycentric of p1
    *b2 = w * inv;
    return true;
}
