#include "image/encoding.h"

#include <algorithm>
#include <cmath>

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

}  // namespace

std::uint8_t encode_8bit(float c, bool linear) { return static_cast<std::uint8_t>(std::lround(255.0f * encoded(c, linear))); }

std::uint16_t encode_16bit(float c, bool linear) {
    return static_cast<std::uint16_t>(std::lround(65535.0f * encoded(c, linear)));
}

}  // namespace luz
