// Kd textures (scene.h): bilinear image lookup with repeat wrapping, and the checkerboard.
// Images live in a plain buffer of real4 texels rather than an OpenCL image: the filtering
// arithmetic is then ours, the same on every device and the same as the reference's (image
// samplers filter with implementation-defined precision, often 8-bit weights on GPUs).
#pragma once

#include "geom/vec.h"
#include "shared/types.h"

LUZ_INLINE int wrap_index(int i, int n) {
    const int r = i % n;
    return r < 0 ? r + n : r;
}

// floor() as an int, clamped so that absurd coordinates cannot overflow the conversion.
LUZ_INLINE int floor_to_int(real x) { return (int)fmax(fmin(floor(x), (real)1e9), (real)-1e9); }

LUZ_INLINE real3 texel(LUZ_GLOBAL const float4* texels, LUZ_GLOBAL const LuzTexture* tex, int x, int y) {
    const int ix = wrap_index(x, tex->width), iy = wrap_index(y, tex->height);
    return R3(f4_xyz(texels[tex->offset + iy * tex->width + ix]));
}

LUZ_INLINE real3 texture_lookup(LUZ_GLOBAL const LuzTexture* tex, LUZ_GLOBAL const float4* texels, real u, real v) {
    if (tex->kind == LUZ_TEX_CHECKER) {
        const real scale = tex->colour_a.w;
        const int parity = (floor_to_int(u * scale) + floor_to_int(v * scale)) & 1;
        return parity ? R3(f4_xyz(tex->colour_b)) : R3(f4_xyz(tex->colour_a));
    }
    // Texel centres at (i + 0.5)/width; v = 1 is the top row.
    const real x = u * (real)tex->width - 0.5f;
    const real y = (1.0f - v) * (real)tex->height - 0.5f;
    const real x0 = floor(x), y0 = floor(y);
    const real fx = x - x0, fy = y - y0;
    const int ix = floor_to_int(x0), iy = floor_to_int(y0);
    const real3 c00 = texel(texels, tex, ix, iy), c10 = texel(texels, tex, ix + 1, iy);
    const real3 c01 = texel(texels, tex, ix, iy + 1), c11 = texel(texels, tex, ix + 1, iy + 1);
    const real3 top = c00 * (1.0f - fx) + c10 * fx;
    const real3 bottom = c01 * (1.0f - fx) + c11 * fx;
    return top * (1.0f - fy) + bottom * fy;
}
