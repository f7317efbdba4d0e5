// Ray intersection with an open truncated cone (a cylinder when the radii are equal), no caps,
// as NFF's `c` defines it. With the axis unit a, base B, s the height along the axis and the
// radius r(s) = r0 + k·s (k = (r1 − r0)/H), a point P is on the surface when
//   |P⊥|² = r(s)²,  P⊥ = (P − B) − ((P − B)·a)·a,  0 <= s <= H.
// Along the ray this is a quadratic in t, solved with the same stable form as the sphere.
#pragma once

#include "geom/vec.h"

typedef struct ConeFrame {
    real3 base, axis;  // axis unit
    real height, r0, r1, k;
} ConeFrame;

LUZ_INLINE ConeFrame cone_frame(real4 base, real4 apex) {
    ConeFrame f;
    const real3 h = f4_xyz(apex) - f4_xyz(base);
    f.height = length3(h);
    f.axis = h * (1.0f / f.height);
    f.base = f4_xyz(base);
    f.r0 = base.w;
    f.r1 = apex.w;
    f.k = (apex.w - base.w) / f.height;
    return f;
}

// Where the two roots nearly coincide (a ray through a thin part of the cone, as near a pointed
// apex: it enters and leaves within a short distance), the quadratic's coefficients, formed
// relative to the base and the ray's origin, have lost about half their digits to cancellation
// (seed/02-diffuse: 1e-4 relative in t next to the apex; docs/crosscheck.md, finding 5). Newton
// steps on F(t) = |P⊥|² − r(s)², evaluated at the point relative to the nearer end of the cone
// (small numbers, no cancellation), restore them: F is quadratic in t, so from an error e a
// step leaves about e²/separation, and three steps reach float precision from an error of a
// tenth of the separation. Each iterate must stay on its own root's side of the midpoint,
// where F' has the sign it has at that root (F = qa·(t − t0)·(t − t1): F'·qa < 0 at the smaller
// root, > 0 at the larger; `side` is −1 or +1): past the midpoint Newton would head for the
// other root. A step of more than a quarter of the separation is not taken either.
LUZ_INLINE real cone_refine_root(const ConeFrame* f, real3 o, real3 d, real t, real separation, real qa, real side) {
    const real da = dot3(d, f->axis);
    const real3 dp = d - f->axis * da;
    for (int i = 0; i < 3; ++i) {
        const real3 p = o + d * t;
        const bool near_top = dot3(p - f->base, f->axis) > 0.5f * f->height;
        const real3 q = p - (near_top ? f->base + f->axis * f->height : f->base);
        const real sq = dot3(q, f->axis);
        const real3 radial = q - f->axis * sq;
        const real r = (near_top ? f->r1 : f->r0) + f->k * sq;
        const real F = dot3(radial, radial) - r * r;
        const real dF = 2.0f * (dot3(radial, dp) - r * f->k * da);
        if (!(dF * qa * side > 0.0f)) break;  // the other side of the midpoint (or dF = 0, NaN)
        const real step = F / dF;
        if (!(fabs(step) <= 0.25f * separation)) break;
        t -= step;
    }
    return t;
}

// Nearest hit in (tmin, tmax) within the cone's height; *s_out gets the height fraction (0..1).
LUZ_INLINE bool cone_intersect(real4 base, real4 apex, real3 o, real3 d, real tmin, real tmax, LUZ_PRIVATE real* t,
                               LUZ_PRIVATE real* s_out) {
    const ConeFrame f = cone_frame(base, apex);
    const real3 w = o - f.base;
    const real wa = dot3(w, f.axis), da = dot3(d, f.axis);
    const real3 wp = w - f.axis * wa;  // perpendicular parts
    const real3 dp = d - f.axis * da;
    const real rw = f.r0 + f.k * wa;  // radius at the origin's height
    const real qa = dot3(dp, dp) - f.k * f.k * da * da;
    const real qb = dot3(wp, dp) - f.k * rw * da;  // half b
    const real qc = dot3(wp, wp) - rw * rw;
    real t0, t1;
    if (qa == 0.0f) {
        // The ray runs parallel to a line of the surface: the equation is linear. (A merely
        // small qa is fine: the stable form then gives one finite root and one far away.)
        if (qb == 0.0f) return false;
        t0 = t1 = -qc / (2.0f * qb);
    } else {
        const real disc = qb * qb - qa * qc;
        if (!(disc >= 0.0f)) return false;
        const real q = -(qb + copysign(sqrt(disc), qb));
        if (q == 0.0f) {
            t0 = t1 = 0.0f;
        } else {
            t0 = qc / q;
            t1 = q / qa;
        }
        if (t0 > t1) {
            const real s = t0;
            t0 = t1;
            t1 = s;
        }
        const real separation = t1 - t0;
        if (separation < 0.05f * fmax(fabs(t0), fabs(t1))) {
            const real r0 = cone_refine_root(&f, o, d, t0, separation, qa, -1.0f);
            const real r1 = cone_refine_root(&f, o, d, t1, separation, qa, 1.0f);
            if (r0 <= r1) {  // each kept its side; otherwise the unrefined pair stands
                t0 = r0;
                t1 = r1;
            }
        }
    }
    for (int i = 0; i < 2; ++i) {
        const real tc = i == 0 ? t0 : t1;
        if (!(tc > tmin && tc < tmax)) continue;
        const real s = wa + tc * da;
        if (s < 0.0f || s > f.height) continue;
        if (f.r0 + f.k * s < 0.0f) continue;  // the other nappe of the double cone
        *t = tc;
        *s_out = s / f.height;
        return true;
    }
    return false;
}

// A hit point put back onto the surface (as for spheres: the error of o + t·d, which grows with
// t's error, becomes a few roundings of the cone's own size and position) and the outward unit
// normal there: the gradient of |P⊥| − r(s). Returns the projected point.
LUZ_INLINE real3 cone_surface(real4 base, real4 apex, real3 p, LUZ_PRIVATE real3* normal) {
    const ConeFrame f = cone_frame(base, apex);
    const real3 w = p - f.base;
    const real s = clamp(dot3(w, f.axis), (real)0, f.height);
    const real3 radial = w - f.axis * s;
    const real len = length3(radial);
    // At a pointed apex any direction perpendicular to the axis will do.
    const real3 helper = fabs(f.axis.x) < 0.9f ? make_real3(1.0f, 0.0f, 0.0f) : make_real3(0.0f, 1.0f, 0.0f);
    const real3 e = len > 0.0f ? radial * (1.0f / len) : safe_normalize3(cross3(f.axis, helper));
    *normal = safe_normalize3(e - f.axis * f.k);
    return f.base + f.axis * s + e * (f.r0 + f.k * s);
}
