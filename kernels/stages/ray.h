// The private ray record of the stages.
#pragma once

#include "geom/vec.h"

typedef struct Ray {
    float3 o, d;  // origin, direction (unit for camera, mirror and refracted rays)
    float tmin, tmax;
    int px, py;   // address of the eye sample this ray belongs to (screen-door mask pattern)
} Ray;

LUZ_INLINE bool ray_is_finite(const Ray* r) {
    return is_finite3(r->o) && is_finite3(r->d) && dot3(r->d, r->d) > 0.0f;
}
