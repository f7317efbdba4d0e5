// Camera rays (scene.h's convention): the image-plane point (sx, sy) in pixel units maps to
//   normalize(forward + (2·sx/width − 1)·right + (1 − 2·sy/height)·up)
// where right and up are pre-scaled by aspect·tan(fov/2) and tan(fov/2) on the host.
#pragma once

#include "stages/ray.h"
#include "stages/scene_data.h"

LUZ_INLINE Ray camera_ray(const LuzGlobals* g, float sx, float sy, int px, int py) {
    const float x = 2.0f * sx / (float)g->width - 1.0f;
    const float y = 1.0f - 2.0f * sy / (float)g->height;
    Ray r;
    r.o = g->eye.xyz;
    r.d = safe_normalize3(g->forward.xyz + g->right.xyz * x + g->up.xyz * y);
    r.tmin = 0.0f;
    r.tmax = INFINITY;
    r.px = px;
    r.py = py;
    return r;
}
