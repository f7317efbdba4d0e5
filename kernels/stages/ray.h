// The private ray record of the stages.
#pragma once

#include "geom/vec.h"

typedef struct Ray {
    real3 o, d;  // origin, direction (unit for camera, mirror and refracted rays)
    real tmin, tmax;
    // The address of the eye sample this ray belongs to (screen-door mask pattern): shorts (an
    // image side is at most 16384, host/scene/limits.h; the pattern reads the two lowest bits),
    // so that `leaves` keeps the record at 48 bytes (the packet kernel keeps arrays of rays).
    short px, py;
    // The triangle a spawned ray leaves, -1 for none: a ray leaving a plane never meets it again,
    // so the traversal drops that triangle's hits, which can only be the re-test's rounding (the
    // offset then has to clear only the point's own error, geom/offset.h). A world triangle is
    // its slot; an instance's triangle is ~slot (negative: no world slot matches it, so the
    // world's walk compares as it is) with the instance in leaves_instance (instance_ray_of).
    int leaves;
#if defined(LUZ_HAS_INSTANCES) && LUZ_HAS_INSTANCES
    int leaves_instance;  // the instance whose triangle ~leaves is, -1: a world triangle or none
#endif
} Ray;

// A hit in the stages' own precision (LuzHit, the float record of the stage kernels' buffers,
// only at the boundary).
typedef struct Hit {
    real t;
    real u, v;  // barycentrics of p1 and p2 (triangles), or the shape's parameters
    int prim;   // primitive id (shared/types.h), LUZ_NO_HIT on a miss
#if defined(LUZ_HAS_INSTANCES) && LUZ_HAS_INSTANCES
    int instance;  // the instance the triangle was met in (LuzInstance), -1: world geometry
#endif
} Hit;

// The instance of a hit, read and written through these so that code which sets it needs no
// `#if` of its own: without instances there is no member and every hit is world geometry.
#if defined(LUZ_HAS_INSTANCES) && LUZ_HAS_INSTANCES
LUZ_INLINE int hit_instance(const Hit* h) { return h->instance; }
LUZ_INLINE void set_hit_instance(Hit* h, int instance) { h->instance = instance; }
#else
LUZ_INLINE int hit_instance(const Hit* h) { return (void)h, -1; }
LUZ_INLINE void set_hit_instance(Hit* h, int instance) { (void)h, (void)instance; }
#endif

// What the ray leaves (Ray::leaves), set and read through these so that code which sets it needs
// no `#if` of its own: without instances there is no leaves_instance.
#if defined(LUZ_HAS_INSTANCES) && LUZ_HAS_INSTANCES
LUZ_INLINE void set_ray_leaves(Ray* r, int leaves, int instance) {
    r->leaves = leaves;
    r->leaves_instance = instance;
}
LUZ_INLINE int ray_leaves_instance(const Ray* r) { return r->leaves_instance; }
#else
LUZ_INLINE void set_ray_leaves(Ray* r, int leaves, int instance) { (void)instance, r->leaves = leaves; }
LUZ_INLINE int ray_leaves_instance(const Ray* r) { return (void)r, -1; }
#endif

// A ray that leaves no surface (eye rays, the stage kernels' rays).
LUZ_INLINE void ray_leaves_nothing(Ray* r) { set_ray_leaves(r, -1, -1); }

// The lane bit of the triangle the ray leaves among the four of a leaf from slot0 (0: not there).
LUZ_INLINE int leaving_bit(const Ray* r, int slot0) {
    const int k = r->leaves - slot0;
    return k >= 0 && k < 4 ? 1 << k : 0;
}

LUZ_INLINE bool ray_is_finite(const Ray* r) {
    return is_finite3(r->o) & is_finite3(r->d) & (dot3(r->d, r->d) > 0.0f);  // no branches (geom/vec.h)
}
