// Directions of the secondary rays: mirror reflection and Snell refraction (docs/model.md):
//   R = D − 2<N,D>N;   with V = −D, η = ηi/ηr, cos θi = <N,V>,
//   cos θr = sqrt(1 − η²(1 − cos²θi)),  T = −η·V + (η·cos θi − cos θr)·N,
// where N faces the incoming ray. A negative radicand is total internal reflection.
#pragma once

#include "geom/vec.h"

LUZ_INLINE real3 reflect_direction(real3 d, real3 n) { return d - n * (2.0f * dot3(n, d)); }

// Returns false on total internal reflection.
LUZ_INLINE bool refract_direction(real3 d, real3 n, real eta, LUZ_PRIVATE real3* t) {
    const real cos_i = -dot3(n, d);
    const real k = 1.0f - eta * eta * (1.0f - cos_i * cos_i);
    if (k < 0.0f) return false;
    *t = d * eta + n * (eta * cos_i - sqrt(k));
    return true;
}
