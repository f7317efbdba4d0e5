// The seed's local illumination terms (docs/model.md): Lambert, Phong and Blinn highlights and the
// distance attenuation f(d). Pure functions; dot products are clamped to max(0, ·) where they
// multiply light.
#pragma once

#include "geom/vec.h"
#include "shared/types.h"

// f(d) = min(1, 1/(a0 + a1·d + a2·d²)); a denominator of 0 (a0 = 0 at d = 0) gives 1.
LUZ_INLINE real attenuation_factor(real4 a, real d) {
    const real denom = a.x + a.y * d + a.z * d * d;
    return denom > 1.0f ? 1.0f / denom : 1.0f;
}

// c^ns for c in (0, 1] and ns > 0, as exp2(ns·log2 c). PoCL's pow() took 40 % of a render of SPD
// balls; its exp2() and log2() (inlined, but general: every input range and special case, and
// a vector form that rounds differently from the scalar one) still took 7 % of a Whitted render
// of teapot_s12 (docs/bench.md). Written out below for this one range as a few multiply-adds on
// the bits, they are the same operations scalar or vectorised, so the packet and per-pixel
// kernels still agree bit for bit. With c <= 1,
// ns·log2 c <= 0: no overflow for any ns. The relative error is about ns·|log2 c|·2^-23 from
// the rounding of the product (as with the library's functions) plus a few ulps from the
// polynomials (tests/engine/test_kernel_headers.cpp checks it against pow in double).
#if defined(__OPENCL_VERSION__) && defined(LUZ_REAL_IS_DOUBLE)
LUZ_INLINE real unit_power(real c, real ns) { return exp2(ns * log2(c)); }
#else
// log2 x for x in (0, 1]: x = m·2^e with m in [√½, √2), log2 m = (2/ln 2)·atanh(t) with
// t = (m − 1)/(m + 1), |t| <= 0.172, whose series to t^9 leaves 1e-9.
LUZ_INLINE real unit_log2(real x) {
    int e = 0;
    if (x < 0x1p-126f) {  // a denormal: scaled into the normal range first
        x *= 0x1p24f;
        e = -24;
    }
    const int bits = as_int(x);
    e += ((bits >> 23) & 0xff) - 127;
    real m = as_float((bits & 0x007fffff) | 0x3f800000);  // in [1, 2)
    if (m > 1.41421356f) {
        m *= 0.5f;
        e += 1;
    }
    const real t = (m - 1.0f) / (m + 1.0f), t2 = t * t;
    const real series =
        2.88539008f + t2 * (0.961796694f + t2 * (0.577078016f + t2 * (0.412198583f + t2 * 0.320598898f)));
    return (real)e + t * series;
}
// 2^y for y <= 0: y = n + f with n an integer and |f| <= 1/2, 2^f by its Taylor series to f^6
// (1.2e-7, evaluated in Estrin's order: the highlight is latency-bound, one lane at a time), 2^n
// on the bits. Below 2^-126 (y < -126) it gives 0: at most 1.2e-38 from the exact value, where
// the highlight's term no longer shows in any image.
LUZ_INLINE real nonpositive_exp2(real y) {
    if (!(y >= -126.0f)) return 0.0f;
    const int n = (int)(y - 0.5f);  // rounds toward 0, so n = ceil(y − 1/2) (PoCL's floor() cost 2 % here)
    const real f = y - (real)n, f2 = f * f;
    const real p =
        (1.0f + f * 0.693147181f) +
        f2 * ((0.240226507f + f * 0.0555041087f) + f2 * ((0.00961812911f + f * 0.00133335581f) + f2 * 0.000154035304f));
    return p * as_float((n + 127) << 23);
}
LUZ_INLINE real unit_power(real c, real ns) { return nonpositive_exp2(ns * unit_log2(c)); }

// Inlined everywhere (LUZ_INLINE), so the x86 calling convention of 16-wide vectors without
// AVX-512, which clang warns about for each signature, never applies (as in stages/packet.h).
#ifdef __clang__
#pragma clang diagnostic ignored "-Wpsabi"
#endif
// unit_power for sixteen lanes at once (the packet kernel's highlights, stages/packet_trace.h):
// unit_log2 and nonpositive_exp2 above, operation for operation, their branches as selects.
// Every step is IEEE per lane with contraction off, so each lane is unit_power's bit for bit
// (KernelLighting.UnitPowerLanesAreUnitPowerBitForBit).
LUZ_INLINE float16 unit_log2_lanes(float16 x) {
    const int16 denormal = x < (float16)(0x1p-126f);
    x = select(x, x * (float16)(0x1p24f), denormal);
    int16 e = select((int16)(0), (int16)(-24), denormal);
    const int16 bits = as_int16(x);
    e = e + (((bits >> 23) & (int16)(0xff)) - (int16)(127));
    float16 m = as_float16((bits & (int16)(0x007fffff)) | (int16)(0x3f800000));
    const int16 high = m > (float16)(1.41421356f);
    m = select(m, m * (float16)(0.5f), high);
    e = e - high;  // high is -1 where m was halved: e + 1
    const float16 t = (m - (float16)(1.0f)) / (m + (float16)(1.0f)), t2 = t * t;
    const float16 series =
        (float16)(2.88539008f) +
        t2 * ((float16)(0.961796694f) +
              t2 * ((float16)(0.577078016f) + t2 * ((float16)(0.412198583f) + t2 * (float16)(0.320598898f))));
    return convert_float16(e) + t * series;
}
LUZ_INLINE float16 nonpositive_exp2_lanes(float16 y) {
    const int16 in_range = y >= (float16)(-126.0f);
    // The lanes out of range give 0 below; clamped first so that their conversion is defined.
    const float16 yc = select((float16)(-126.0f), y, in_range);
    const int16 n = convert_int16(yc - (float16)(0.5f));
    const float16 f = yc - convert_float16(n), f2 = f * f;
    const float16 p =
        ((float16)(1.0f) + f * (float16)(0.693147181f)) +
        f2 * (((float16)(0.240226507f) + f * (float16)(0.0555041087f)) +
              f2 * (((float16)(0.00961812911f) + f * (float16)(0.00133335581f)) + f2 * (float16)(0.000154035304f)));
    return select((float16)(0.0f), p * as_float16((n + (int16)(127)) << 23), in_range);
}
LUZ_INLINE float16 unit_power_lanes(float16 c, float16 ns) { return nonpositive_exp2_lanes(ns * unit_log2_lanes(c)); }
#endif

// The cosine the highlight raises to ns: <R,V> with R = 2N<N,L> − L (Phong) or <N,H> with
// H = (L+V)/|L+V| (Blinn), into *c; false where L = −V leaves Blinn no halfway vector, and no
// highlight. N, L, V unit.
LUZ_INLINE bool specular_cosine(int model, real3 n, real3 l, real3 v, real* c) {
    if (model == LUZ_SPEC_BLINN) {
        const real3 h = l + v;
        const real h2 = dot3(h, h);
        if (!(h2 > 1e-30f)) return false;
        *c = dot3(n, h) / sqrt(h2);
    } else {
        const real3 r = n * (2.0f * dot3(n, l)) - l;
        *c = dot3(r, v);
    }
    return true;
}

// Whether the highlight max(0, c)^ns needs the power unit_power(fmin(c, 1), ns); where not, its
// value into *value: 0^0 = 1 as pow() defines it (and the reference computes: with ns = 0 the
// highlight is the constant Ks wherever the light is in front), 0 where c <= 0.
LUZ_INLINE bool specular_needs_power(real c, real ns, real* value) {
    if (ns == 0.0f) {
        *value = 1.0f;
        return false;
    }
    if (!(c > 0.0f)) {
        *value = 0.0f;
        return false;
    }
    return true;
}

// <R,V>^ns (Phong) or <N,H>^ns (Blinn), clamped at 0. N, L, V unit; <N,L> > 0 is the caller's
// precondition.
LUZ_INLINE real specular_term(int model, real ns, real3 n, real3 l, real3 v) {
    real c, value;
    if (!specular_cosine(model, n, l, v, &c)) return 0.0f;
    if (!specular_needs_power(c, ns, &value)) return value;
    return unit_power(fmin(c, (real)1), ns);
}
