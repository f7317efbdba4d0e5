// Small vector helpers with a fixed rounding order. The built-in dot() may be evaluated with
// fused multiply-adds on some devices; the watertight triangle test and the cross-checks need
// the plain products and sums, so geometry code uses dot3/cross3.
#pragma once

#include "shared/compat.h"

LUZ_INLINE real dot3(real3 a, real3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

LUZ_INLINE real3 cross3(real3 a, real3 b) {
    return make_real3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

LUZ_INLINE real length3(real3 a) { return sqrt(dot3(a, a)); }

// normalize(), but a zero vector stays zero instead of becoming NaN.
LUZ_INLINE real3 safe_normalize3(real3 a) {
    const real l2 = dot3(a, a);
    return l2 > 0.0f ? a * (1.0f / sqrt(l2)) : a;
}

LUZ_INLINE real max3(real3 a) { return fmax(a.x, fmax(a.y, a.z)); }

// & rather than &&: three compares and no branches (the short-circuit form took 6 % of a
// render whose rays all miss, checked for every sample and ray).
LUZ_INLINE bool is_finite3(real3 a) { return isfinite(a.x) & isfinite(a.y) & isfinite(a.z); }
