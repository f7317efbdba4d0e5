// The sphere test in double, for the scenes whose spheres float cannot place (host/scene/
// features.cpp decides: a sphere whose float hit point's error bound exceeds 1e-3 of the scene's
// smallest feature, e.g. a ground sphere of radius 1e6 under a unit scene, whose surface float
// puts within about γ(10)·r = 0.6 units). Built only into those scenes' kernels (LUZ_SPHERE_FP64,
// on devices with cl_khr_fp64; the float kernels are unchanged), and shared by the per-ray test
// (geom/sphere4.h) and the packet test (stages/packet.h), lane by lane, so the two agree bit for bit.
//
// The same operations as sphere4_intersect (Haines et al.'s stable quadratic, roots within their
// error of 0 rejected), from the float scene and ray: o − c is then exact in double for any
// coordinates within 2^29 of each other's ulps, and c = |f|² − r² rounds relative to r² at
// u = 2^-53, so the rejection band γ(8)·(|f|² + r²)/|q| shrinks from half a unit to 1e-9 units on
// that ground sphere. The root is rounded to float once.
#pragma once

#include "geom/vec.h"

#if defined(__OPENCL_VERSION__) && LUZ_SPHERE_FP64 && !defined(LUZ_REAL_IS_DOUBLE)
#pragma OPENCL EXTENSION cl_khr_fp64 : enable
#define LUZ_GAMMA_D(n) (((double)(n)*0x1p-53) / (1 - (double)(n)*0x1p-53))

// Whether the sphere (cx, cy, cz, radius) has a root in (tmin, tmax) for the ray o + t·d; *t the nearest.
LUZ_INLINE bool sphere_root_fp64(float cx, float cy, float cz, float radius, float3 o, float3 d, float tmin, float tmax,
                                 LUZ_PRIVATE float* t) {
    const double fx = (double)o.x - cx, fy = (double)o.y - cy, fz = (double)o.z - cz;
    const double dx = d.x, dy = d.y, dz = d.z;
    const double a = (dx * dx + dy * dy) + dz * dz;
    const double b = (fx * dx + fy * dy) + fz * dz;
    const double k = b / a;
    const double lx = fx - k * dx, ly = fy - k * dy, lz = fz - k * dz;
    const double rr = (double)radius * radius;
    const double disc = rr - ((lx * lx + ly * ly) + lz * lz);
    if (!(disc >= 0)) return false;
    const double ff = (fx * fx + fy * fy) + fz * fz;
    const double c = ff - rr;
    const double q = -(b + copysign(sqrt(disc * a), b));
    const double t0 = c / q, t1 = q / a;
    const double tn = fmin(t0, t1), tf = fmax(t0, t1);
    const double lo = fmax((double)tmin, LUZ_GAMMA_D(8) * (ff + rr) / fabs(q));
    if (tn > lo && tn < tmax) {
        *t = (float)tn;
        return true;
    }
    if (tf > lo && tf < tmax) {
        *t = (float)tf;
        return true;
    }
    return false;
}

// The hit point re-projected onto the sphere in double (stages/surface.h), rounded to float once;
// its error bound is geom/offset.h's sphere_fp64_point_error.
LUZ_INLINE float3 sphere_point_fp64(float4 sp, float3 o, float3 d, float t, LUZ_PRIVATE float3* normal) {
    const double3 c = convert_double3(sp.xyz);
    const double3 v = convert_double3(o) + convert_double3(d) * (double)t - c;
    const double l2 = (v.x * v.x + v.y * v.y) + v.z * v.z;
    const double3 n = l2 > 0 ? v * (1.0 / sqrt(l2)) : (double3)(0.0, 1.0, 0.0);
    *normal = convert_float3(n);
    return convert_float3(c + n * (double)sp.w);
}
#endif
