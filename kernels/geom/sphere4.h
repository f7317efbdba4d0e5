// Four spheres at once (one BVH leaf, structure of arrays): the stable quadratic of
// geom/sphere.h evaluated lane by lane with 4-wide arithmetic. Every lane computes exactly what
// sphere_intersect computes for that sphere (same operations in the same order, no contraction),
// so the two agree bit for bit; the leaf test costs about one scalar test.
#pragma once

#include "geom/vec.h"

// Lanes hit in (tmin, tmax) among the first `count`, as bits; *t4 holds each hit lane's nearest
// root. a = dot(d, d), inv_a = 1/a.
LUZ_INLINE int sphere4_intersect(real4 cx, real4 cy, real4 cz, real4 r, real3 o, real3 d, real a, real inv_a,
                                 real tmin, real tmax, int count, LUZ_PRIVATE real4* t4) {
    const real4 fx = make_real4_s(o.x) - cx, fy = make_real4_s(o.y) - cy, fz = make_real4_s(o.z) - cz;
    const real4 b = (fx * d.x + fy * d.y) + fz * d.z;
    const real4 k = b * inv_a;
    const real4 lx = fx - k * d.x, ly = fy - k * d.y, lz = fz - k * d.z;
    const real4 disc = r * r - ((lx * lx + ly * ly) + lz * lz);
    const real_mask4 lanes = lanes_below(count);
    const real_mask4 ok = (disc >= make_real4_s(0)) & lanes;
    if (lane_bits(ok) == 0) return 0;
    const real4 c = ((fx * fx + fy * fy) + fz * fz) - r * r;
    const real4 q = -(b + copysign(sqrt(max(disc, make_real4_s(0)) * a), b));
    const real4 t0 = c / q, t1 = q * inv_a;
    const real4 tn = min(t0, t1), tf = max(t0, t1);
    const real_mask4 near_ok = ok & (tn > make_real4_s(tmin)) & (tn < make_real4_s(tmax));
    const real_mask4 far_ok = ok & (tf > make_real4_s(tmin)) & (tf < make_real4_s(tmax));
    *t4 = select(tf, tn, near_ok);
    return lane_bits(near_ok | far_ok);
}
