#include "image/encoding.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace luz {

float srgb_encode(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

float srgb_decode(float c) {
    c = std::clamp(c, 0.0f, 1.0f);
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

namespace {

// NaN clamps to 0 on no platform: films hold none (the kernels write NaN samples as black).
float encoded(float c, bool linear) {
    c = std::clamp(c, 0.0f, 1.0f);
    return linear ? c : srgb_encode(c);
}

std::uint8_t rounded_8bit(float c, bool linear) {
    return static_cast<std::uint8_t>(std::lround(255.0f * encoded(c, linear)));
}

// The sRGB rule of rounded_8bit for every float in [0, 1] without its pow(): the floats are cut
// into buckets by their top 16 bits (sign, exponent and 7 bits of mantissa: 16,257 buckets up
// to 1.0), each bucket 2^-7 of its values wide, where the code grows by less than one (at most
// 0.9, near 1.0), so a bucket holds at most one step: its code at the bucket's first float, and
// the first float of the next code when that lies inside it, found by bisection on the bits with
// the rule itself. Writing a 1024² PNG spent as long in powf() as in zlib.
class Srgb8Table {
public:
    Srgb8Table() {
        for (std::uint32_t b = 0; b < kBuckets; ++b) {
            const std::uint32_t lo = b << 16, hi = std::min((b << 16) | 0xffffu, kOne);
            base_[b] = code(lo);
            step_[b] = std::numeric_limits<float>::infinity();
            if (code(hi) == base_[b]) continue;
            std::uint32_t a = lo, z = hi;  // code(a) == base, code(z) > base
            while (z - a > 1) {
                const std::uint32_t m = a + (z - a) / 2;
                (code(m) == base_[b] ? a : z) = m;
            }
            step_[b] = as_float(z);
        }
    }
    std::uint8_t encode(float c) const {
        c = std::clamp(c, 0.0f, 1.0f);
        if (!(c > 0.0f)) return rounded_8bit(c, false);  // 0, -0 (which clamp keeps) and NaN: the rule's own answer
        const std::uint32_t b = as_bits(c) >> 16;
        return static_cast<std::uint8_t>(base_[b] + (c >= step_[b] ? 1 : 0));
    }

private:
    static constexpr std::uint32_t kOne = 0x3f800000u;  // 1.0f
    static constexpr std::uint32_t kBuckets = (kOne >> 16) + 1;
    static std::uint32_t as_bits(float f) {
        std::uint32_t u;
        std::memcpy(&u, &f, sizeof u);
        return u;
    }
    static float as_float(std::uint32_t u) {
        float f;
        std::memcpy(&f, &u, sizeof f);
        return f;
    }
    static std::uint8_t code(std::uint32_t bits) { return rounded_8bit(as_float(bits), false); }
    std::uint8_t base_[kBuckets];
    float step_[kBuckets];
};

}  // namespace

std::uint8_t encode_8bit(float c, bool linear) {
    if (linear) return rounded_8bit(c, true);
    static const Srgb8Table table;
    return table.encode(c);
}

std::uint8_t encode_8bit_by_rule(float c, bool linear) { return rounded_8bit(c, linear); }

std::uint16_t encode_16bit(float c, bool linear) {
    return static_cast<std::uint16_t>(std::lround(65535.0f * encoded(c, linear)));
}

}  // namespace luz
