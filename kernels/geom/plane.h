// Ray/plane intersection for infinite planes (kept outside the BVH).
#pragma once

#include "geom/vec.h"

// plane_normal: xyz unit normal, w = dot(normal, point on the plane).
LUZ_INLINE bool plane_intersect(real4 plane_normal, real3 o, real3 d, real tmin, real tmax, LUZ_PRIVATE real* t) {
    const real3 n = f4_xyz(plane_normal);
    const real denom = dot3(n, d);
    if (denom == 0.0f) return false;
    const real tt = (plane_normal.w - dot3(n, o)) / denom;
    if (!(tt > tmin && tt < tmax)) return false;
    *t = tt;
    return true;
}
