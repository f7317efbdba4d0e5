// Small vector helpers with a fixed rounding order. The built-in dot() may be evaluated with
// fused multiply-adds on some devices; the watertight triangle test and the cross-checks need
// the plain products and sums, so geometry code uses dot3/cross3.
#pragma once

#include "shared/compat.h"

LUZ_INLINE float dot3(float3 a, float3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

LUZ_INLINE float3 cross3(float3 a, float3 b) {
    return make_float3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

LUZ_INLINE float length3(float3 a) { return sqrt(dot3(a, a)); }

// normalize(), but a zero vector stays zero instead of becoming NaN.
LUZ_INLINE float3 safe_normalize3(float3 a) {
    const float l2 = dot3(a, a);
    return l2 > 0.0f ? a * (1.0f / sqrt(l2)) : a;
}

LUZ_INLINE float max3(float3 a) { return fmax(a.x, fmax(a.y, a.z)); }

LUZ_INLINE bool is_finite3(float3 a) { return isfinite(a.x) && isfinite(a.y) && isfinite(a.z); }
