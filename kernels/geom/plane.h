// Ray/plane intersection for infinite planes (kept outside the BVH).
#pragma once

#include "geom/vec.h"

// plane_normal: xyz unit normal, w = dot(normal, point on the plane).
LUZ_INLINE bool plane_intersect(float4 plane_normal, float3 o, float3 d, float tmin, float tmax, LUZ_PRIVATE float* t) {
    const float3 n = f4_xyz(plane_normal);
    const float denom = dot3(n, d);
    if (denom == 0.0f) return false;
    const float tt = (plane_normal.w - dot3(n, o)) / denom;
    if (!(tt > tmin && tt < tmax)) return false;
    *t = tt;
    return true;
}
