// Spawned-ray origins from error bounds carried with each hit: the one rule of the kernels, the
// reference (reference/offset.h), the fragility probe (host/verify/fragility.cpp) and the
// benchmarks' tracers (bench/support/float_offset.h, bench/embree/embree_world.h). Compiles as
// OpenCL C and as C++ (docs/error-bounds.md).
//
// The method is pbrt-v4's (src/pbrt/interaction.h and ray.h, OffsetRayOrigin; §6.8.6 of the
// book): every hit point carries a conservative bound on its rounding error per coordinate,
// from the shape's own error analysis (below, one function per kind). The origin of a new ray
// moves along the geometric normal, to the side the ray leaves on, by the projection of that
// error box onto the normal, d = Σ|n_k|·err_k; each coordinate then moves one more ulp away,
// so that the push survives its own rounding. The distance scales with the magnitudes that
// entered the point, not with the scene: there is no epsilon.
//
// This replaces Wächter and Binder's integer-ULP offset (Ray Tracing Gems ch. 6), which took
// 4 ulps of |c| + r for a sphere: half a unit on a ground sphere of radius 1e6 under a unit
// scene (issue 13), where that point, computed in double (geom/sphere_fp64.h), is off by u·|p|.
#pragma once

#include "geom/vec.h"

// ---- the rule, on scalars (C++: any floating type, for the reference's double and float) ----

#ifdef __OPENCL_VERSION__
typedef real luz_scalar;
#define LUZ_SCALAR_FN LUZ_INLINE
#define LUZ_NEXT_UP(x) luz_next_up(x)
#define LUZ_NEXT_DOWN(x) luz_next_down(x)
// pbrt-v4's NextFloatUp and NextFloatDown, on the bits: the same values as nextafter() towards
// ±INFINITY for every input. PoCL inlines its general nextafter(), but that handles any pair
// of arguments and took 6 % of a Whitted render of SPD teapot_s12 (docs/bench.md).
#ifdef LUZ_REAL_IS_DOUBLE
#define LUZ_AS_BITS as_ulong
#define LUZ_FROM_BITS as_double
#else
#define LUZ_AS_BITS as_uint
#define LUZ_FROM_BITS as_float
#endif
LUZ_INLINE real luz_next_up(real v) {
    if (isinf(v) && v > 0) return v;
    if (v == 0) v = 0;  // -0 becomes +0, whose successor is the smallest denormal
    return LUZ_FROM_BITS(v >= 0 ? LUZ_AS_BITS(v) + 1 : LUZ_AS_BITS(v) - 1);
}
LUZ_INLINE real luz_next_down(real v) {
    if (isinf(v) && v < 0) return v;
    if (v == 0) v = -(real)0;  // +0 becomes -0, whose predecessor is minus the smallest denormal
    return LUZ_FROM_BITS(v > 0 ? LUZ_AS_BITS(v) - 1 : LUZ_AS_BITS(v) + 1);
}
#else
#include <cmath>
#include <limits>
#define LUZ_SCALAR_FN           \
    template <class luz_scalar> \
    inline
#define LUZ_NEXT_UP(x) std::nextafter((x), std::numeric_limits<luz_scalar>::infinity())
#define LUZ_NEXT_DOWN(x) std::nextafter((x), -std::numeric_limits<luz_scalar>::infinity())
#endif

// How far the origin moves along the unit normal n: the error box projected onto n.
LUZ_SCALAR_FN luz_scalar offset_distance(luz_scalar nx, luz_scalar ny, luz_scalar nz, luz_scalar ex, luz_scalar ey,
                                         luz_scalar ez) {
    return (nx < 0 ? -nx : nx) * ex + (ny < 0 ? -ny : ny) * ey + (nz < 0 ? -nz : nz) * ez;
}

// One coordinate of the new origin: p pushed by `push`, then one ulp further the same way
// (pbrt-v4's NextFloatUp/NextFloatDown), so that rounding p + push cannot undo the push.
LUZ_SCALAR_FN luz_scalar offset_coordinate(luz_scalar p, luz_scalar push) {
    const luz_scalar o = p + push;
    return push > 0 ? LUZ_NEXT_UP(o) : push < 0 ? LUZ_NEXT_DOWN(o) : o;
}

// ---- the kernels' error bounds, per kind (float; used by stages/surface.h and, compiled as
// C++, by the probe, the benchmarks and the tests, so none of them restates a rule) ----------

// A sphere's hit re-projected onto it (stages/surface.h, as pbrt-v4's Sphere::Intersect does):
// n = normalize(o + t·d − c), p = c + r·n. Whatever error o + t·d had only moves the point along
// the surface; what remains is that of n (the dot product γ(3), sqrt 3 ulps, the division 2.5,
// the product 1: within γ(9) of each component, OpenCL's accuracy limits), of r·n (u) and of the
// sum c + r·n (u of |p|): γ(10)·r·|n_k| + γ(2)·|p_k| per coordinate, pbrt-v4's γ(5)|p| in object
// space plus its translation's γ(3), here derived for the kernels' operations. The sphere test
// itself rejects roots within its error of t = 0 (geom/sphere4.h), so the origin needs only to
// be on the right side of the surface, not beyond the test's own rounding.
LUZ_INLINE real3 sphere_point_error(real3 p, real3 n, real radius) {
    return fabs(n) * (radius * LUZ_GAMMA(10)) + fabs(p) * LUZ_GAMMA(2);
}

// The same point computed in double (LUZ_SPHERE_FP64, geom/sphere_fp64.h) and rounded to float
// once: u·|p_k| for the rounding, plus the double computation's γ(10)·r·|n_k| + γ(2)·|p_k| at
// u = 2^-53 (written with float's γ scaled by 2^-29: representable, and larger than the exact
// value, so still a bound).
LUZ_INLINE real3 sphere_fp64_point_error(real3 p, real3 n, real radius) {
    return fabs(p) * LUZ_GAMMA(1) + (fabs(n) * (radius * LUZ_GAMMA(10)) + fabs(p) * LUZ_GAMMA(2)) * 0x1p-29f;
}

// A triangle's hit point from its barycentrics, p = b0·p0 + b1·p1 + b2·p2 (stages/surface.h),
// bounded as pbrt-v4 bounds it (Triangle::Intersect, §6.8.5: γ(n) of Σ|b_i·p_i| per
// coordinate), with n derived for the kernels' operations. It is enough because a spawned ray
// never re-tests the triangle it leaves (stages/ray.h, Ray::leaves: a plane is not met twice),
// so the origin has only to be on the right side of the plane, not beyond the re-test's rounding
// (which is relative to every vertex coordinate: triangle_point_error below). pbrt's γ(7) counts
// the rounding of each b_i = e_i/det as well; here b1 and b2 are such quotients but
// b0 = 1 − b1 − b2, so the weights sum to 1 + δ with |δ| <= 2u whatever b1 and b2's errors, which
// only slide the point within the plane. The exact Σ b_i·p_i then lies within
// δ·|p_k| <= γ(2)·Σ|b_i·p_ik| of the plane, and the products and two sums round each term at
// most three times (γ(3)): γ(5) in all. At 1e5 from the origin that is ~3 ulps where the
// margin-free bound is 12.
LUZ_INLINE real3 triangle_own_point_error(real3 p0, real3 p1, real3 p2, real b0, real b1, real b2) {
    return (fabs(p0 * b0) + fabs(p1 * b1) + fabs(p2 * b2)) * LUZ_GAMMA(5);
}

// What a ray leaving a triangle must clear where it re-tests that triangle (the benchmarks'
// tracers, bench/embree/embree_world.h and bench/support; the self-intersection tests, whose
// stage-kernel rays say nothing of what they leave): a ray leaving at a grazing angle re-tests it
// with an error relative to every coordinate (the shear mixes them; the test keeps no t-error
// margin), so 16 roundings of the vertices' largest coordinate, in every direction, the size the
// kernels offset by from 0090a46 until Ray::leaves. Cones and planes keep the sizes they were
// offset by since then, written the same way.
// Triangle: 16 roundings of its vertices' largest coordinate.
LUZ_INLINE real3 triangle_point_error(real3 p0, real3 p1, real3 p2) {
    const real3 m3 = fmax(fabs(p0), fmax(fabs(p1), fabs(p2)));
    return make_real3_s(LUZ_GAMMA(16) * fmax(m3.x, fmax(m3.y, m3.z)));
}

// Cone (projected back onto its surface): 16 of its base's largest coordinate, length and larger radius.
LUZ_INLINE real3 cone_point_error(real3 base, real3 apex, real base_radius, real apex_radius) {
    const real3 b = fabs(base);
    return make_real3_s(LUZ_GAMMA(16) *
                        (fmax(b.x, fmax(b.y, b.z)) + length3(apex - base) + fmax(base_radius, apex_radius)));
}

// Plane (o + t·d projected onto it: the error of <n, p> − w): 8 of the point's largest coordinate.
LUZ_INLINE real3 plane_point_error(real3 p) {
    const real3 a = fabs(p);
    return make_real3_s(LUZ_GAMMA(8) * fmax(a.x, fmax(a.y, a.z)));
}

// ---- the rule on the kernels' vectors ----------------------------------------------------------

// The origin of a ray leaving p (error err) on the side of the unit normal n.
LUZ_INLINE real3 offset_ray_origin(real3 p, real3 n, real3 err) {
    const real d = offset_distance(n.x, n.y, n.z, err.x, err.y, err.z);
    // A point on an axis-aligned triangle in a coordinate plane (SPD teapot_s12's floor, z = 0)
    // has no error across it, d = 0: the origin would lie in the plane, so every ray from it
    // would enter the flat BVH boxes there (tnear = tfar = 0) and test their triangles, which
    // cannot be hit at t = 0 (+8 % of the kernel's instructions on teapot_s12). The smallest
    // normal float (a denormal could be flushed) keeps it out of them.
    const real push = fmax(d, (real)1.17549435e-38f);
    return make_real3(offset_coordinate(p.x, push * n.x), offset_coordinate(p.y, push * n.y),
                      offset_coordinate(p.z, push * n.z));
}

// The offset the stages use: the robust one above, or, when the host defines LUZ_FIXED_OFFSET
// (the speed-against-error report compares them), a fixed distance along the normal — the
// classic epsilon that this method replaces.
#ifdef LUZ_FIXED_OFFSET
#define LUZ_OFFSET_IS_FIXED 1
#define LUZ_OFFSET_DISTANCE ((real)(LUZ_FIXED_OFFSET))
#else
#define LUZ_OFFSET_IS_FIXED 0
#define LUZ_OFFSET_DISTANCE ((real)0)
#endif
LUZ_INLINE real3 surface_offset(real3 p, real3 n, real3 err) {
    if (LUZ_OFFSET_IS_FIXED) return p + n * LUZ_OFFSET_DISTANCE;
    return offset_ray_origin(p, n, err);
}

// The origin of a ray leaving p in direction dir: offset to the side of ng that dir points to
// (as pbrt does: a mirror ray off an interpolated normal can point below the geometric surface,
// and then it must start below it).
LUZ_INLINE real3 spawn_origin(real3 p, real3 ng, real3 err, real3 dir) {
    return surface_offset(p, dot3(dir, ng) >= 0.0f ? ng : -ng, err);
}
