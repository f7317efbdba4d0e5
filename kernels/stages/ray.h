// The private ray record of the stages.
#pragma once

#include "geom/vec.h"

typedef struct Ray {
    real3 o, d;  // origin, direction (unit for camera, mirror and refracted rays)
    real tmin, tmax;
    int px, py;   // address of the eye sample this ray belongs to (screen-door mask pattern)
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

LUZ_INLINE bool ray_is_finite(const Ray* r) {
    return is_finite3(r->o) & is_finite3(r->d) & (dot3(r->d, r->d) > 0.0f);  // no branches (geom/vec.h)
}
