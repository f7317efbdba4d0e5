// Spawned-ray origins: the integer-ULP offset of Wächter and Binder, "A Fast and Robust Method
// for Avoiding Self-Intersection" (Ray Tracing Gems, ch. 6): the hit point moves off the
// surface along the normal by a number of ULPs (near zero, where ULPs vanish, by a small fixed
// distance), which covers the hit point's rounding error at every scale without a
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

// Wächter and Binder use 256 ULPs for hit points computed as o + t·d. Luz computes them from
// the primitive (a sphere's point re-projected, a triangle's from its barycentrics), whose error
// is a few ULPs of the magnitude (pbrt-v4 bounds it by γ7). Four ULPs suffice where the
// intersection test itself rejects roots within its error of 0 (spheres, geom/sphere4.h); the
// other shapes scale their magnitude up (stages/surface.h: triangles and cones 16 ULPs, planes 8),
// since a ray leaving them at a grazing angle re-tests them with a larger error. Larger offsets
// cost accuracy: 16 ULPs at a translation of 1e5 were 0.125 world units for spheres, light
// leaking under them (tests/hard); 256 cost 4 dB of PSNR against the reference on SPD balls.
#define LUZ_OFFSET_INT_SCALE 4.0f
// Wächter and Binder switch to a fixed offset below 1/32, where a point's own ULPs vanish. Here
// the ULPs are those of the primitive's magnitude, which vanishes only for a microscopic object
// at the origin; a fixed 2^-16 below 1/32 was 15 % of the size of a scene built at scale 1e-4
// (acne and leaks, tests/hard). So the fixed offset is kept for (near-)denormal magnitudes.
#define LUZ_OFFSET_ORIGIN 1e-30f
#define LUZ_OFFSET_FLOAT_SCALE 1e-34f

LUZ_INLINE real offset_component(real p, real n, real mag) {
    const real m = fmax(fabs(p), mag);
    if (m < LUZ_OFFSET_ORIGIN) return p + LUZ_OFFSET_FLOAT_SCALE * n;
    const real ulp = as_real(as_real_bits(m) + 1) - m;
    return p + n * (LUZ_OFFSET_INT_SCALE * ulp);
}

LUZ_INLINE real3 offset_ray_origin(real3 p, real3 n, real3 mag) {
    return make_real3(offset_component(p.x, n.x, mag.x), offset_component(p.y, n.y, mag.y),
                       offset_component(p.z, n.z, mag.z));
}

// The offset the stages use: the robust one above, or, when the host defines LUZ_FIXED_OFFSET
// (the speed-against-error report compares them), a fixed distance along the normal — the
// classic epsilon that this method replaces.
LUZ_INLINE real3 surface_offset(real3 p, real3 n, real3 mag) {
#ifdef LUZ_FIXED_OFFSET
    (void)mag;
    return p + n * (real)(LUZ_FIXED_OFFSET);
#else
    return offset_ray_origin(p, n, mag);
#endif
}

// The origin of a ray leaving p in direction dir: offset to the side of ng that dir points to.
LUZ_INLINE real3 spawn_origin(real3 p, real3 ng, real3 mag, real3 dir) {
    return surface_offset(p, dot3(dir, ng) >= 0.0f ? ng : -ng, mag);
}
