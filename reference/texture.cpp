#include "texture.h"

#include <cmath>

namespace luz::ref {

namespace {

// A true modulo: texel indices wrap in both directions (repeat).
long wrap(long i, long n) { return ((i % n) + n) % n; }

Color texel(const Texture& t, long x, long y) {
    const std::size_t i = (static_cast<std::size_t>(wrap(y, t.height)) * static_cast<std::size_t>(t.width) +
                           static_cast<std::size_t>(wrap(x, t.width))) *
                          3;
    return Color(t.texels[i], t.texels[i + 1], t.texels[i + 2]);
}

Color bilinear(const Texture& t, const glm::dvec2& uv) {
    // Texel centres sit at half-integers: x = u·width − 0.5, y = (1 − v)·height − 0.5 (row 0 at v = 1).
    const double x = uv.x * t.width - 0.5;
    const double y = (1.0 - uv.y) * t.height - 0.5;
    const double x0 = std::floor(x), y0 = std::floor(y);
    const double fx = x - x0, fy = y - y0;
    // Wrap before converting: a huge u (a plane's uv grows without bound) must not overflow.
    const long ix = wrap(static_cast<long>(std::fmod(x0, double(t.width))), t.width);
    const long iy = wrap(static_cast<long>(std::fmod(y0, double(t.height))), t.height);
    const Color top = (1.0 - fx) * texel(t, ix, iy) + fx * texel(t, ix + 1, iy);
    const Color bottom = (1.0 - fx) * texel(t, ix, iy + 1) + fx * texel(t, ix + 1, iy + 1);
    return (1.0 - fy) * top + fy * bottom;
}

Color checker(const Texture& t, const glm::dvec2& uv) {
    const double squares = std::floor(uv.x * t.scale) + std::floor(uv.y * t.scale);
    return std::fmod(squares, 2.0) == 0.0 ? t.colour_a : t.colour_b;  // fmod keeps the sign: ±0 even, ±1 odd
}

}  // namespace

Color texture_colour(const Texture& texture, const glm::dvec2& uv) {
    if (!std::isfinite(uv.x) || !std::isfinite(uv.y)) return Color(0.0);
    if (texture.kind == TextureKind::Checker) return checker(texture, uv);
    if (texture.width <= 0 || texture.height <= 0 || texture.texels.empty()) return Color(1.0);
    return bilinear(texture, uv);
}

}  // namespace luz::ref
