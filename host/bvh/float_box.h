// The builder's box: four float lanes (x, y, z, unused) for the lower and the upper corner, so
// that growing a box is two 4-wide min/max operations (GCC/Clang vector extensions: SSE on
// x86, NEON on ARM, scalar elsewhere, with the same results).
//
// Boxes are floats from the start: each primitive's double bounds are rounded outwards once
// (bvh4.cpp), and since rounding is monotone, the union of rounded boxes is the rounded union:
// every node box is exactly the float box the old double builder rounded at the end.
#pragma once

#include <bit>
#include <cmath>
#if defined(__SSE__)
#include <xmmintrin.h>
#endif
#include <limits>

namespace luz::bvh {

typedef float f4 __attribute__((vector_size(16)));
typedef int i4 __attribute__((vector_size(16)));

#if defined(__SSE__)
// minps/maxps are exactly `a < b ? a : b` and `a > b ? a : b`, which GCC compiles to four
// instructions instead of one.
inline f4 vmin(f4 a, f4 b) { return _mm_min_ps(a, b); }
inline f4 vmax(f4 a, f4 b) { return _mm_max_ps(a, b); }
#else
inline f4 vmin(f4 a, f4 b) { return a < b ? a : b; }
inline f4 vmax(f4 a, f4 b) { return a > b ? a : b; }
#endif

struct FloatBox {
    f4 lo{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
          std::numeric_limits<float>::infinity(), 0.0f};
    f4 hi{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
          -std::numeric_limits<float>::infinity(), 0.0f};

    void grow(const FloatBox& b) {
        lo = vmin(lo, b.lo);
        hi = vmax(hi, b.hi);
    }
    void grow(f4 p) {
        lo = vmin(lo, p);
        hi = vmax(hi, p);
    }
    bool empty() const { return lo[0] > hi[0]; }
    // In double, as the SAH compares sums of areas.
    double area() const {
        if (empty()) return 0.0;
        const double ex = static_cast<double>(hi[0]) - lo[0], ey = static_cast<double>(hi[1]) - lo[1],
                     ez = static_cast<double>(hi[2]) - lo[2];
        return 2.0 * (ex * ey + ey * ez + ez * ex);
    }
};

// One primitive as the builder moves it: its box, its kind and its index in its kind's scene
// array (BvhPrimitive::index, what the leaves' order records).
// 32 bytes, so that partitioning moves two cache-line halves and no index indirection; the
// scene index rather than the position in the input, so that the collapse writes the leaves'
// order from the PrimRefs it reads in sequence (looking each one up in the input was a cache
// miss per primitive, half of the collapse's node making in `perf annotate`).
struct PrimRef {
    // box.lo[3] holds the kind, box.hi[3] the scene index, as bit patterns with the exponent
    // bits of 2.0f set: lane 3 takes part in the 4-wide arithmetic (min, max, the centroid), and
    // a normal float there costs nothing where a denormal would take a microcode assist.
    FloatBox box;
    int kind() const { return bits(box.lo[3]) & kPayloadMask; }
    int index() const { return bits(box.hi[3]) & kPayloadMask; }
    // The centroid as the SAH bins it (lanes 0..2; half of each corner, so huge boxes do not
    // overflow).
    f4 centroid() const { return box.lo * 0.5f + box.hi * 0.5f; }

    // kind and index in [0, kPayloadMask] (build_binary checks them).
    static PrimRef make(const FloatBox& b, int kind, int index) {
        PrimRef r;
        r.box = b;
        r.box.lo[3] = from_bits(kTag | kind);
        r.box.hi[3] = from_bits(kTag | index);
        return r;
    }

    static constexpr int kPayloadMask = 0x0FFFFFFF;  // indices < 2^28 (the device layout allows 2^27)

private:
    static constexpr int kTag = 0x40000000;  // 2.0f
    static int bits(float f) { return std::bit_cast<int>(f); }
    static float from_bits(int i) { return std::bit_cast<float>(i); }
};

static_assert(sizeof(PrimRef) == 32);

}  // namespace luz::bvh
