// Where a spawned ray starts and where a shadow ray stops (docs/reference.md, "Spawned rays").
//
// The method is pbrt-v4's (§6.8.6, "Robust Spawned Ray Origins"), in Real: every hit carries a
// conservative bound on the rounding error of its point, per coordinate; the origin is pushed
// along the geometric normal, to the side the new ray leaves on, by the projection of that
// error box onto the normal, and then each coordinate is rounded one more ulp away so the push
// survives its own rounding. The distance scales with the magnitudes that entered the point, so
// it works from 1e-8 to 1e8 alike; there is no fixed epsilon. Spawned rays then use tmin = 0.
// The rule itself (the projection and the extra ulp) is kernels/geom/offset.h's, which the
// kernels, the fragility probe and the benchmarks use too: only the error bounds are the
// reference's own.
#pragma once

#include "geom/offset.h"  // kernels/: offset_distance, offset_coordinate
#include "vec.h"

#include <cmath>
#include <limits>

namespace luz::ref {

template <class Real>
Vec3<Real> offset_origin(const Vec3<Real>& point, const Vec3<Real>& error, const Vec3<Real>& normal,
                         const Vec3<Real>& direction) {
    // kernels/geom/offset.h's rule on the reference's own error bounds (the shapes' *_hit).
    const Real distance = offset_distance<Real>(normal.x, normal.y, normal.z, error.x, error.y, error.z);
    const Real side = glm::dot(direction, normal) < 0 ? Real(-1) : Real(1);
    Vec3<Real> origin;
    for (int i = 0; i < 3; ++i) origin[i] = offset_coordinate<Real>(point[i], side * distance * normal[i]);
    return origin;
}

// The far end of a shadow ray towards a light point at `distance` from its origin: just short of
// it by more than the rounding error of any t computed near the light, so that a surface through
// the light point (a light set on a wall) does not shadow it.
template <class Real>
Real shadow_ray_end(Real distance, const Vec3<Real>& origin, const Vec3<Real>& light) {
    const Real slack = gamma<Real>(16) * (max_abs(origin) + max_abs(light) + distance);
    return distance - slack;
}

}  // namespace luz::ref
