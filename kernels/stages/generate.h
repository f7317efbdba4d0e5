// Camera rays (scene.h's convention): the image-plane point (sx, sy) in pixel units maps to
//   normalize(forward + (2·sx/width − 1)·right + (1 − 2·sy/height)·up)
// where right and up are pre-scaled by aspect·tan(fov/2) and tan(fov/2) on the host.
#pragma once

#include "stages/ray.h"
#include "stages/scene_data.h"

// A camera vector of the globals (eye, forward, right, up) in the kernels' precision: the double
// kernels add the low part the host splits off (LuzGlobals::eye_lo ...).
#ifdef LUZ_REAL_IS_DOUBLE
#define LUZ_CAMERA(v) (R3(g->v.xyz) + R3(g->v##_lo.xyz))
#else
#define LUZ_CAMERA(v) f4_xyz(g->v)
#endif

LUZ_INLINE Ray camera_ray(const LuzGlobals* g, real sx, real sy, int px, int py) {
    const real x = 2.0f * sx / (real)g->width - 1.0f;
    const real y = 1.0f - 2.0f * sy / (real)g->height;
    Ray r;
    r.o = LUZ_CAMERA(eye);
    r.d = safe_normalize3(LUZ_CAMERA(forward) + LUZ_CAMERA(right) * x + LUZ_CAMERA(up) * y);
    r.tmin = 0.0f;
    r.tmax = INFINITY;
    r.px = px;
    r.py = py;
    ray_leaves_nothing(&r);
    return r;
}
