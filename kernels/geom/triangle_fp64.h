// The triangle test in double, for the scenes whose triangles float cannot place (host/scene/
// features.cpp decides: a triangle whose longest edge is so many times the smallest feature of
// the other objects that float's rounding of it exceeds 1e-3 of that feature, e.g. a ground
// polygon 2e8 across under a unit scene, whose float edge functions are products of 1e8-sized
// differences, off by ~1e9 where the ray is a unit from an edge). Built only into those scenes'
// kernels (LUZ_TRIANGLE_FP64, on devices with cl_khr_fp64; the float kernels are unchanged), and
// shared by the per-ray test (geom/triangle4.h) and the packet test (stages/packet.h), lane by
// lane, so the two agree bit for bit.
//
// The same watertight test as triangle4_intersect (Woop, Benthin and Wald), from the float scene
// and ray, permuted by the float set-up's (kx, ky, kz): the differences p − o are exact in double
// for coordinates within 2^29 of each other's ulps, the shear is d's own ratios in double, and the
// edge functions round at u = 2^-53. t and the barycentrics are rounded to float once. The hit
// point is then taken along the ray (stages/surface.h: o + t·d, within a few ulps of |o| + |t·d|,
// triangle_ray_point_error below), not from the barycentrics, whose float rounding times
// vertices at 1e8 would slide it units along the plane.
#pragma once

#include "geom/instance.h"
#include "geom/vec.h"

// 1 in the float kernels whose triangles are tested in double (the functions below), 0 elsewhere:
// a constant for `if`s (stages/surface.h).
#if defined(__OPENCL_VERSION__) && LUZ_TRIANGLE_FP64 && !defined(LUZ_REAL_IS_DOUBLE)
#define LUZ_TRIANGLES_IN_DOUBLE 1
#else
#define LUZ_TRIANGLES_IN_DOUBLE 0
#endif

// A triangle's hit point along the ray, p = o + t·d (stages/surface.h's surface_at), where t
// comes from the test in double (below) rounded to float once: t within u of the exact crossing
// (the double test's own error is ~2^-29 of that for a ray that does not graze the plane), its
// product with d and the sum one rounding each: within
// γ(2)·|t·d_k| + u·|p_k| <= γ(3)·(|o_k| + |t·d_k|), and one γ more for the double test's part.
// As for triangle_own_point_error, a spawned ray skips the triangle it leaves, so this is the
// error that matters: the origin must be on the right side of the plane.
LUZ_INLINE real3 triangle_ray_point_error(real3 o, real3 d, real t) { return (fabs(o) + fabs(d * t)) * LUZ_GAMMA(4); }

// What an instance's triangle adds to triangle_ray_point_error (docs/error-bounds.md,
// "Instances"): the kernels met it with the ray carried into the mesh's space in float,
// o' = M⁻¹·o + t' and d' = M⁻¹·d (stages/instances.h), each off by γ(3) of |M⁻¹|·|o| + |t'| and
// |M⁻¹|·|d|, and took t there; the point o + t·d in world space then lies off the world image of
// the plane o' + t·d' met by M times those errors, |M|·γ(3)·(|M⁻¹|·(|o| + |t·d|) + |t'|), with u
// more for the float matrices not being each other's exact inverse; and a ray spawned there is
// carried back into the mesh's space by the same rounding (instance_point_error's second term).
// instance_point_error's γ(8) of |M|·(|M⁻¹|·a + |t'|) + |T| (T: to_world's translation) holds
// all three at a = |o| + |t·d|.
LUZ_INLINE real3 instance_ray_point_error(LUZ_GLOBAL const LuzInstance* in, real3 o, real3 d, real t) {
    return instance_point_error(in, fabs(o) + fabs(d * t));
}

#if LUZ_TRIANGLES_IN_DOUBLE
#pragma OPENCL EXTENSION cl_khr_fp64 : enable

// Whether the triangle (a, b, c) is hit in (tmin, tmax] by o + t·d, every vector already in the
// ray's permuted axes (x = kx, y = ky, z = kz, the winding kept by the set-up's swap); *t and the
// barycentrics of b and c in *b1, *b2.
LUZ_INLINE bool triangle_hit_fp64(float3 a, float3 b, float3 c, float3 o, float3 d, float tmin, float tmax,
                                  LUZ_PRIVATE float* t, LUZ_PRIVATE float* b1, LUZ_PRIVATE float* b2) {
    const double sz = 1.0 / (double)d.z, sx = (double)d.x * sz, sy = (double)d.y * sz;
    const double az = (double)a.z - o.z, bz = (double)b.z - o.z, cz = (double)c.z - o.z;
    const double ax = ((double)a.x - o.x) - az * sx, ay = ((double)a.y - o.y) - az * sy;
    const double bx = ((double)b.x - o.x) - bz * sx, by = ((double)b.y - o.y) - bz * sy;
    const double cx = ((double)c.x - o.x) - cz * sx, cy = ((double)c.y - o.y) - cz * sy;
    const double u = cx * by - cy * bx;
    const double v = ax * cy - ay * cx;
    const double w = bx * ay - by * ax;
    // An edge function of exactly zero counts for both sides, as in the float test without its
    // fallback: a ray through a shared edge hits one of its triangles at least.
    if ((u < 0 || v < 0 || w < 0) && (u > 0 || v > 0 || w > 0)) return false;
    const double det = u + v + w;
    if (det == 0) return false;
    const double tt = (u * az + v * bz + w * cz) * sz;
    const double td = tt / det;
    if (!(td > (double)tmin)) return false;
    const float tf = (float)td;
    if (!(tf <= tmax)) return false;  // inclusive, as triangle4_intersect (ties: stages/traverse.h)
    *t = tf;
    *b1 = (float)(v / det);
    *b2 = (float)(w / det);
    return true;
}

// The unit face normal, from the cross product in double: the float one's squared length
// overflows for edges beyond about 4e9 (a ground 2e10 across: (4e20)^2), which left no normal.
LUZ_INLINE float3 triangle_normal_fp64(float3 p0, float3 p1, float3 p2) {
    const double3 a = convert_double3(p1) - convert_double3(p0), b = convert_double3(p2) - convert_double3(p0);
    const double3 c = cross(a, b);
    const double l2 = dot(c, c);
    return l2 > 0 ? convert_float3(c * (1.0 / sqrt(l2))) : convert_float3(c);
}
#endif
