// Spawned-ray origins: Wächter and Binder, "A Fast and Robust Method for Avoiding
// Self-Intersection" (Ray Tracing Gems, ch. 6). The hit point is moved off the surface along
// the normal by a number of float ULPs proportional to its magnitude (near the origin, where
// ULPs are tiny, by a small fixed distance), which covers the error of the hit point's
// computation at every scale without a scene-dependent epsilon. n must face the side the new
// ray leaves to.
#pragma once

#include "geom/vec.h"

#define LUZ_OFFSET_ORIGIN (1.0f / 32.0f)
#define LUZ_OFFSET_FLOAT_SCALE (1.0f / 65536.0f)
#define LUZ_OFFSET_INT_SCALE 256.0f

LUZ_INLINE float offset_component(float p, float n) {
    const int of = (int)(LUZ_OFFSET_INT_SCALE * n);
    const float pi = as_float(as_int(p) + (p < 0.0f ? -of : of));
    return fabs(p) < LUZ_OFFSET_ORIGIN ? p + LUZ_OFFSET_FLOAT_SCALE * n : pi;
}

LUZ_INLINE float3 offset_ray_origin(float3 p, float3 n) {
    return make_float3(offset_component(p.x, n.x), offset_component(p.y, n.y), offset_component(p.z, n.z));
}
