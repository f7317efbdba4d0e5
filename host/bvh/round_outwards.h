// A primitive's double bounds as the builder's float box, rounded outwards: the lower corner to
// the largest float not above it, the upper to the smallest float not below it, per axis, so the
// float box contains the double one (float_box.h: every node box follows from these).
//
// Four lanes at once (SSE2; one coordinate at a time elsewhere) and without a branch. The scalar form (the nearest
// float, then one step where it lies on the wrong side) branched on the side for each of a box's six coordinates, and
// which side the nearest float falls is as good as random to the branch predictor: the
// conversion of 3.6 M triangles took 0.085 CPU-s on each of two threads, 0.015 with the
// rounding left out, ~10 % of the build's critical path. The results are the scalar form's,
// bit for bit (Bvh.OutwardRoundingIsTheNextFloatOnTheOutside checks them against
// std::nextafter): a NaN stays NaN, an infinity stays itself, a double beyond the largest float
// goes to the infinity on its side or to the largest float, and a tiny double that rounds to
// zero goes to the smallest denormal on its outer side.
#pragma once

#include "bvh/float_box.h"

#include <glm/glm.hpp>

#include <bit>
#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace luz::bvh {

#if defined(__SSE2__)
// The four lanes' results from the nearest floats `f` and where each lies on the wrong side
// (`wrong`: all ones); Up: outwards is towards +inf.
template <bool Up>
inline __m128 step_outwards(__m128 f, __m128i wrong) {
    const __m128i bits = _mm_castps_si128(f);
    const __m128 zero = _mm_setzero_ps();
    const __m128i positive = _mm_castps_si128(_mm_cmpgt_ps(f, zero)),
                  negative = _mm_castps_si128(_mm_cmplt_ps(f, zero));
    // One float outwards: for a non-zero float, the bit pattern's magnitude one up (away from
    // zero) or one down (towards it); zero goes to the smallest denormal of the side.
    const __m128i one_step = Up ? _mm_sub_epi32(negative, positive) : _mm_sub_epi32(positive, negative);
    const __m128i tiny = _mm_set1_epi32(Up ? 0x00000001 : static_cast<int>(0x80000001u));
    const __m128i nonzero = _mm_or_si128(positive, negative);  // not a NaN either, once `wrong` is set
    const __m128i stepped =
        _mm_or_si128(_mm_and_si128(nonzero, _mm_add_epi32(bits, one_step)), _mm_andnot_si128(nonzero, tiny));
    return _mm_castsi128_ps(_mm_or_si128(_mm_and_si128(wrong, stepped), _mm_andnot_si128(wrong, bits)));
}

// v's three coordinates rounded to float towards +inf (Up) or -inf (!Up); lane 3 is 0.
template <bool Up>
inline f4 round_directed(const glm::dvec3& v) {
    const __m128d xy = _mm_loadu_pd(&v.x), z0 = _mm_set_sd(v.z);
    const __m128 f = _mm_movelh_ps(_mm_cvtpd_ps(xy), _mm_cvtpd_ps(z0));  // the nearest floats
    const __m128d back_xy = _mm_cvtps_pd(f), back_z0 = _mm_cvtps_pd(_mm_movehl_ps(f, f));
    // All ones where the nearest float lies on the wrong side of v (never for a NaN: it
    // compares false), the 64-bit lanes' masks narrowed to 32.
    const __m128d wrong_xy = Up ? _mm_cmplt_pd(back_xy, xy) : _mm_cmpgt_pd(back_xy, xy);
    const __m128d wrong_z0 = Up ? _mm_cmplt_pd(back_z0, z0) : _mm_cmpgt_pd(back_z0, z0);
    const __m128i wrong =
        _mm_castps_si128(_mm_shuffle_ps(_mm_castpd_ps(wrong_xy), _mm_castpd_ps(wrong_z0), _MM_SHUFFLE(2, 0, 2, 0)));
    return step_outwards<Up>(f, wrong);
}
#else
// The same, one coordinate at a time: the nearest float, stepped by its bit pattern where it lies
// on the wrong side (std::nextafter's result without its libm call).
template <bool Up>
inline float round_directed(double v) {
    const float f = static_cast<float>(v);
    if (!(Up ? static_cast<double>(f) < v : static_cast<double>(f) > v)) return f;
    std::uint32_t bits = std::bit_cast<std::uint32_t>(f);
    if (f == 0.0f)
        bits = Up ? 0x00000001u : 0x80000001u;
    else if ((f > 0.0f) == Up)
        ++bits;
    else
        --bits;
    return std::bit_cast<float>(bits);
}
template <bool Up>
inline f4 round_directed(const glm::dvec3& v) {
    return f4{round_directed<Up>(v.x), round_directed<Up>(v.y), round_directed<Up>(v.z), 0.0f};
}
#endif

// The outward float box of [lo, hi]; lanes 3 are 0.
inline FloatBox round_outwards(const glm::dvec3& lo, const glm::dvec3& hi) {
    FloatBox b;
    b.lo = round_directed<false>(lo);
    b.hi = round_directed<true>(hi);
    return b;
}

}  // namespace luz::bvh
