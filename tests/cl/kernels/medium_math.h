// Small vector helpers of the medium test kernel (a second file, so that the medium build also
// goes through an include).
#pragma once

inline float medium_max3(float3 v) { return fmax(v.x, fmax(v.y, v.z)); }

inline float3 medium_reflect(float3 d, float3 n) { return d - 2.0f * dot(d, n) * n; }

// 1/d with zero components replaced by a huge value of the same sign, for the slab test.
inline float3 medium_safe_inverse(float3 d) {
    const float big = 1e30f;
    float3 r;
    r.x = d.x != 0.0f ? 1.0f / d.x : copysign(big, d.x);
    r.y = d.y != 0.0f ? 1.0f / d.y : copysign(big, d.y);
    r.z = d.z != 0.0f ? 1.0f / d.z : copysign(big, d.z);
    return r;
}

// A spawned ray starts a little off the surface, scaled with the point's magnitude so that it
// does not re-hit the surface it leaves.
inline float3 medium_offset(float3 p, float3 n) {
    const float scale = 1e-4f * fmax(1.0f, medium_max3(fabs(p)));
    return p + n * scale;
}

// Reinhard, per channel: keeps the colour finite and below one.
inline float3 medium_tonemap(float3 c) { return c / (1.0f + c); }
