// Ray/sphere intersection with the numerically stable quadratic of Haines, Günther and
// Akenine-Möller, "Precision Improvements for Ray/Sphere Intersection" (Ray Tracing Gems,
// ch. 7): the discriminant from the perpendicular offset (not b² − 4ac), and the two roots as
// c/q and q/a so that neither suffers cancellation. The plain formula lost up to 2e-3 relative
// in t on grazing hits of tiny spheres here.
#pragma once

#include "geom/vec.h"

// sphere: xyz centre, w radius; a = dot(d, d) and inv_a = 1/a, once per ray. Returns the nearest root in
// (tmin, tmax) in *t. A miss costs no division or square root.
LUZ_INLINE bool sphere_intersect(real4 sphere, real3 o, real3 d, real a, real inv_a, real tmin, real tmax, LUZ_PRIVATE real* t) {
    const real3 f = o - f4_xyz(sphere);
    const real r = sphere.w;
    const real b = dot3(f, d);               // half the b of a·t² + b·t + c, sign kept
    const real3 l = f - d * (b * inv_a);     // component of f perpendicular to d
    const real disc = r * r - dot3(l, l);    // the discriminant divided by a
    if (!(disc >= 0.0f)) return false;        // also rejects NaN
    const real c = dot3(f, f) - r * r;
    const real q = -(b + copysign(sqrt(a * disc), b));
    if (q == 0.0f) return false;              // tangent at the origin itself
    real t0 = c / q;
    real t1 = q * inv_a;
    if (t0 > t1) {
        const real s = t0;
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
