// Ray/sphere intersection with the numerically stable quadratic of Haines, Günther and
// Akenine-Möller, "Precision Improvements for Ray/Sphere Intersection" (Ray Tracing Gems,
// ch. 7): the discriminant from the perpendicular offset (not b² − 4ac), and the two roots as
// c/q and q/a so that neither suffers cancellation. The plain formula lost up to 2e-3 relative
// in t on grazing hits of tiny spheres here.
#pragma once

#include "geom/vec.h"

// sphere: xyz centre, w radius; a = dot(d, d) and inv_a = 1/a, once per ray. Returns the nearest root in
// (tmin, tmax) in *t. A miss costs no division or square root.
LUZ_INLINE bool sphere_intersect(float4 sphere, float3 o, float3 d, float a, float inv_a, float tmin, float tmax, LUZ_PRIVATE float* t) {
    const float3 f = o - f4_xyz(sphere);
    const float r = sphere.w;
    const float b = dot3(f, d);               // half the b of a·t² + b·t + c, sign kept
    const float3 l = f - d * (b * inv_a);     // component of f perpendicular to d
    const float disc = r * r - dot3(l, l);    // the discriminant divided by a
    if (!(disc >= 0.0f)) return false;        // also rejects NaN
    const float c = dot3(f, f) - r * r;
    const float q = -(b + copysign(sqrt(a * disc), b));
    if (q == 0.0f) return false;              // tangent at the origin itself
    float t0 = c / q;
    float t1 = q * inv_a;
    if (t0 > t1) {
        const float s = t0;
        t0 = t1;
        t1 = s;
    }
    if (t0 > tmin && t0 < tmax) {
        *t = t0;
        return true;
    }
    if (t1 > tmin && t1 < tmax) {
        *t = t1;
        return true;
    }
    return false;
}
