// Spawned-ray origins: the integer-ULP offset of Wächter and Binder, "A Fast and Robust Method
// for Avoiding Self-Intersection" (Ray Tracing Gems, ch. 6): the hit point moves off the
// surface along the normal by a number of float ULPs (near zero, where ULPs vanish, by a small
// fixed distance), which covers the hit point's rounding error at every scale without a
// scene-dependent epsilon.
//
// One refinement: the ULPs are those of the *magnitude the hit point was computed from*, not
// of the point itself. A sphere of radius 1e4 centred at x = 3000 has points with x ≈ 0 whose
// error is that of 3000 + 1e4·n.x, far above ULP(x); pbrt-v4's error bounds make the same
// observation (the error is relative to the operands). Callers pass `mag` >= |p| per component
// (for a sphere |centre| + radius, for a triangle its largest vertex coordinates); with
// mag = |p| this is exactly Wächter and Binder's method.
//
// The side is that of the new ray's direction (as pbrt does): a mirror ray off an interpolated
// normal can point below the geometric surface, and then it must start below it.
#pragma once

#include "geom/vec.h"

#define LUZ_OFFSET_ORIGIN (1.0f / 32.0f)
#define LUZ_OFFSET_FLOAT_SCALE (1.0f / 65536.0f)
// Wächter and Binder use 256 ULPs for hit points computed as o + t·d; Luz computes them from
// the primitive (a sphere's point re-projected, a triangle's from its barycentrics), whose error
// is a few ULPs of the magnitude (pbrt-v4 bounds it by γ7), so 16 suffice. Larger offsets shift
// every spawned ray and were measured to cost 4 dB of PSNR against the reference on SPD balls.
#define LUZ_OFFSET_INT_SCALE 16.0f

LUZ_INLINE float offset_component(float p, float n, float mag) {
    const float m = fmax(fabs(p), mag);
    if (m < LUZ_OFFSET_ORIGIN) return p + LUZ_OFFSET_FLOAT_SCALE * n;
    const float ulp = as_float(as_int(m) + 1) - m;
    return p + n * (LUZ_OFFSET_INT_SCALE * ulp);
}

LUZ_INLINE float3 offset_ray_origin(float3 p, float3 n, float3 mag) {
    return make_float3(offset_component(p.x, n.x, mag.x), offset_component(p.y, n.y, mag.y),
                       offset_component(p.z, n.z, mag.z));
}

// The offset the stages use: the robust one above, or, when the host defines LUZ_FIXED_OFFSET
// (the speed-against-error report compares them), a fixed distance along the normal — the
// classic epsilon that this method replaces.
LUZ_INLINE float3 surface_offset(float3 p, float3 n, float3 mag) {
#ifdef LUZ_FIXED_OFFSET
    (void)mag;
    return p + n * (float)(LUZ_FIXED_OFFSET);
#else
    return offset_ray_origin(p, n, mag);
#endif
}

// The origin of a ray leaving p in direction dir: offset to the side of ng that dir points to.
LUZ_INLINE float3 spawn_origin(float3 p, float3 ng, float3 mag, float3 dir) {
    return surface_offset(p, dot3(dir, ng) >= 0.0f ? ng : -ng, mag);
}
