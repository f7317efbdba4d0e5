// How linear film values become the integers of 8- and 16-bit images, and back: one rule for
// every writer (clamp to [0, 1], sRGB-encode unless linear, scale and round to nearest).
#pragma once

#include <cstdint>

namespace luz {

// Linear value -> sRGB-encoded value, both in [0, 1] (IEC 61966-2-1), and the inverse.
float srgb_encode(float linear);
float srgb_decode(float encoded);

// round(255·v) and round(65535·v), v = clamp(c, 0, 1), sRGB-encoded unless `linear`.
std::uint8_t encode_8bit(float c, bool linear);
// encode_8bit computed by the rule itself (encode_8bit reads sRGB codes from a table made by it:
// the tests compare the two).
std::uint8_t encode_8bit_by_rule(float c, bool linear);
std::uint16_t encode_16bit(float c, bool linear);

}  // namespace luz
