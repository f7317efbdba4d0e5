// Ray/sphere intersection, four spheres at once (one BVH leaf, structure of arrays, a lane each),
// with the numerically stable quadratic of Haines, Günther and Akenine-Möller, "Precision
// Improvements for Ray/Sphere Intersection" (Ray Tracing Gems, ch. 7): the discriminant from the
// perpendicular offset (not b² − 4ac), and the two roots as c/q and q/a so that neither suffers
// cancellation. (The plain formula lost up to 2e-3 relative in t on grazing hits of tiny spheres
// here.) A root is kept only beyond its own rounding error: a ray leaving the surface it starts
// on (c ≈ 0) gets a spurious root of about δc/|q|, which this rejects — pbrt-v4 does the same
// with interval arithmetic — so spawned rays need only a small origin offset (geom/offset.h).
#pragma once

#include "geom/sphere_fp64.h"
#include "geom/vec.h"

// Lanes hit in (tmin, tmax) among the first `count`, as bits; *t4 holds each hit lane's nearest
// root. a = dot(d, d), inv_a = 1/a.
#if defined(__OPENCL_VERSION__) && LUZ_SPHERE_FP64 && !defined(LUZ_REAL_IS_DOUBLE)
// Scenes whose spheres float cannot place: each lane in double (geom/sphere_fp64.h), from the
// sphere and the ray alone (a and inv_a, the float test's, are not needed).
LUZ_INLINE int sphere4_intersect(real4 cx, real4 cy, real4 cz, real4 r, real3 o, real3 d, real a, real inv_a, real tmin,
                                 real tmax, int count, LUZ_PRIVATE real4* t4) {
    float t[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    const float ccx[4] = {cx.x, cx.y, cx.z, cx.w}, ccy[4] = {cy.x, cy.y, cy.z, cy.w}, ccz[4] = {cz.x, cz.y, cz.z, cz.w},
                cr[4] = {r.x, r.y, r.z, r.w};
    int bits = 0;
    for (int i = 0; i < count; ++i)
        if (sphere_root_fp64(ccx[i], ccy[i], ccz[i], cr[i], o, d, tmin, tmax, &t[i])) bits |= 1 << i;
    *t4 = make_real4(t[0], t[1], t[2], t[3]);
    return bits;
}
#else
LUZ_INLINE int sphere4_intersect(real4 cx, real4 cy, real4 cz, real4 r, real3 o, real3 d, real a, real inv_a, real tmin,
                                 real tmax, int count, LUZ_PRIVATE real4* t4) {
    const real4 fx = make_real4_s(o.x) - cx, fy = make_real4_s(o.y) - cy, fz = make_real4_s(o.z) - cz;
    const real4 b = (fx * d.x + fy * d.y) + fz * d.z;
    const real4 k = b * inv_a;
    const real4 lx = fx - k * d.x, ly = fy - k * d.y, lz = fz - k * d.z;
    const real4 disc = r * r - ((lx * lx + ly * ly) + lz * lz);
    const real_mask4 lanes = lanes_below(count);
    const real_mask4 ok = (disc >= make_real4_s(0)) & lanes;
    if (lane_bits(ok) == 0) return 0;
    const real4 ff = (fx * fx + fy * fy) + fz * fz, rr = r * r;
    const real4 c = ff - rr;
    const real4 q = -(b + copysign(sqrt(max(disc, make_real4_s(0)) * a), b));
    const real4 t0 = c / q, t1 = q * inv_a;
    const real4 tn = min(t0, t1), tf = max(t0, t1);
    // c carries at most γ(8)·(|f|² + r²) (f's rounding, the dot product, r², the difference),
    // hence c/q that over |q|; t1 = q/a is never near 0 when c is. Roots within it are not hits.
    const real4 dt = LUZ_GAMMA(8) * (ff + rr) / fabs(q);
    const real4 lo = max(make_real4_s(tmin), dt);
    const real_mask4 near_ok = ok & (tn > lo) & (tn < make_real4_s(tmax));
    const real_mask4 far_ok = ok & (tf > lo) & (tf < make_real4_s(tmax));
    *t4 = select(tf, tn, near_ok);
    return lane_bits(near_ok | far_ok);
}
#endif
