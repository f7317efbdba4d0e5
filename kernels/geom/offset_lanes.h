// geom/offset.h's offset rule for sixteen lanes at once (float16, the packet kernel's shading:
// stages/packet_trace.h). Each step is the scalar rule's operation in the same order (a
// comparison where it takes one, luz_next_up/down's bit steps), with its branches as selects, so
// every lane is offset_ray_origin's bit for bit (KernelOffset.LanesAreOffsetRayOriginBitForBit).
// Float only: the packet kernel has no double form.
#pragma once

#include "geom/offset.h"

#ifndef LUZ_REAL_IS_DOUBLE
// Inlined everywhere (LUZ_INLINE), so the x86 calling convention of 16-wide vectors without
// AVX-512, which clang warns about for each signature, never applies (as in stages/packet.h).
#ifdef __clang__
#pragma clang diagnostic ignored "-Wpsabi"
#endif
// luz_next_up / luz_next_down (std::nextafter towards ±infinity on the host) per lane: the bits
// plus or minus one, wrapping as the scalar form's uint does (a NaN's bits past INT_MAX).
LUZ_INLINE float16 next_up_lanes(float16 v) {
    const int16 zero = v == (float16)(0.0f);
    const int16 b = as_int16(select(v, (float16)(0.0f), zero));  // -0 becomes +0
    const float16 up = as_float16(b + select((int16)(-1), (int16)(1), v >= (float16)(0.0f)));
    return select(up, v, v == (float16)(INFINITY));
}
LUZ_INLINE float16 next_down_lanes(float16 v) {
    const int16 zero = v == (float16)(0.0f);
    const int16 b = as_int16(select(v, (float16)(-0.0f), zero));  // +0 becomes -0
    const float16 down = as_float16(b + select((int16)(1), (int16)(-1), v > (float16)(0.0f)));
    return select(down, v, v == (float16)(-INFINITY));
}
// offset_coordinate: p pushed by `push`, then one ulp further the same way.
LUZ_INLINE float16 offset_coordinate_lanes(float16 p, float16 push) {
    const float16 o = p + push;
    return select(select(o, next_down_lanes(o), push < (float16)(0.0f)), next_up_lanes(o), push > (float16)(0.0f));
}
// |x| as offset_distance writes it (x < 0 ? -x : x: -0 stays -0).
LUZ_INLINE float16 offset_abs_lanes(float16 x) { return select(x, -x, x < (float16)(0.0f)); }

// offset_ray_origin (p, unit normal n, error err, each by coordinate) into o.
LUZ_INLINE void offset_ray_origin_lanes(float16 px, float16 py, float16 pz, float16 nx, float16 ny, float16 nz, float16 ex,
                                        float16 ey, float16 ez, LUZ_PRIVATE float16* ox, LUZ_PRIVATE float16* oy,
                                        LUZ_PRIVATE float16* oz) {
    const float16 d = offset_abs_lanes(nx) * ex + offset_abs_lanes(ny) * ey + offset_abs_lanes(nz) * ez;
    const float16 push = fmax(d, (float16)(1.17549435e-38f));
    *ox = offset_coordinate_lanes(px, push * nx);
    *oy = offset_coordinate_lanes(py, push * ny);
    *oz = offset_coordinate_lanes(pz, push * nz);
}
#endif
