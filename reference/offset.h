// Where a spawned ray starts and where a shadow ray stops (docs/reference.md, "Spawned rays").
//
// The method is pbrt-v4's (§6.8.6, "Robust Spawned Ray Origins"), in Real: every hit carries a
// conservative bound on the rounding error of its point, per coordinate; the origin is pushed
// along the geometric normal, to the side the new ray leaves on, by the projection of that
// error box onto the normal, and then each coordinate is rounded one more ulp away so the push
// survives its own rounding. The distance scales with the magnitudes that entered the point, so
// it works from 1e-8 to 1e8 alike; there is no fixed epsilon. Spawned rays then use tmin = 0.
#pragma once

#include "vec.h"

#include <cmath>
#include <limits>

namespace luz::ref {

template <class Real>
Vec3<Real> offset_origin(const Vec3<Real>& point, const Vec3<Real>& error, const Vec3<Real>& normal,
                         const Vec3<Real>& direction) {
    const Real distance = glm::dot(glm::abs(normal), error);
    Vec3<Real> offset = distance * normal;
    if (glm::dot(direction, normal) < 0) offset = -offset;
    Vec3<Real> origin = point + offset;
    const Real inf = std::numeric_limits<Real>::infinity();
    for (int i = 0; i < 3; ++i) {
        if (offset[i] > 0) origin[i] = std::nextafter(origin[i], inf);
        else if (offset[i] < 0) origin[i] = std::nextafter(origin[i], -inf);
    }
    return origin;
}

// The far end of a shadow ray towards a light point at `distance` from its origin: just short of
// it by more than the rounding error of any t computed near the light, so that a surface through
// the light point (a light set on a wall) does not shadow it.
template <class Real> Real shadow_ray_end(Real distance, const Vec3<Real>& origin, const Vec3<Real>& light) {
    const Real slack = gamma<Real>(16) * (max_abs(origin) + max_abs(light) + distance);
    return distance - slack;
}

}  // namespace luz::ref
