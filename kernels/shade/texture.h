// Kd textures (scene.h): bilinear image lookup with repeat wrapping, and the checkerboard.
// Images live in a plain buffer of float4 texels rather than an OpenCL image: the filtering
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
LUZ_INLINE int floor_to_int(float x) { return (int)fmax(fmin(floor(x), 1e9f), -1e9f); }

LUZ_INLINE float3 texel(LUZ_GLOBAL const float4* texels, LUZ_GLOBAL const LuzTexture* tex, int x, int y) {
    const int ix = wrap_index(x, tex->width), iy = wrap_index(y, tex->height);
    return f4_xyz(texels[tex->offset + iy * tex->width + ix]);
}

LUZ_INLINE float3 texture_lookup(LUZ_GLOBAL const LuzTexture* tex, LUZ_GLOBAL const float4* texels, float u, float v) {
    if (tex->kind == LUZ_TEX_CHECKER) {
        const float scale = tex->colour_a.w;
        const int parity = (floor_to_int(u * scale) + floor_to_int(v * scale)) & 1;
        return parity ? f4_xyz(tex->colour_b) : f4_xyz(tex->colour_a);
    }
    // Texel centres at (i + 0.5)/width; v = 1 is the top row.
    const float x = u * (float)tex->width - 0.5f;
    const float y = (1.0f - v) * (float)tex->height - 0.5f;
    const float x0 = floor(x), y0 = floor(y);
    const float fx = x - x0, fy = y - y0;
    const int ix = floor_to_int(x0), iy = floor_to_int(y0);
    const float3 c00 = texel(texels, tex, ix, iy), c10 = texel(texels, tex, ix + 1, iy);
    const float3 c01 = texel(texels, tex, ix, iy + 1), c11 = texel(texels, tex, ix + 1, iy + 1);
    const float3 top = c00 * (1.0f - fx) + c10 * fx;
    const float3 bottom = c01 * (1.0f - fx) + c11 * fx;
    return top * (1.0f - fy) + bottom * fy;
}
