// Deterministic sample patterns shared by every pixel (scene.h states them for both engines):
// the Hammersley set on the unit square for area lights, and the 4×4 Bayer matrix of the
// screen-door (mask) transparency.
#pragma once

#include "shared/compat.h"

// Van der Corput radical inverse in base 2 of a 32-bit index, as a real in [0, 1).
LUZ_INLINE real radical_inverse2(uint i) {
    i = (i << 16) | (i >> 16);
    i = ((i & 0x55555555u) << 1) | ((i & 0xAAAAAAAAu) >> 1);
    i = ((i & 0x33333333u) << 2) | ((i & 0xCCCCCCCCu) >> 2);
    i = ((i & 0x0F0F0F0Fu) << 4) | ((i & 0xF0F0F0F0u) >> 4);
    i = ((i & 0x00FF00FFu) << 8) | ((i & 0xFF00FF00u) >> 8);
    return (real)(i >> 8) * (1.0f / 16777216.0f);  // the top 24 bits: exact in real
}

LUZ_INLINE real2 hammersley(int i, int n) { return make_real2(((real)i + 0.5f) / (real)n, radical_inverse2((uint)i)); }

// True where the screen-door pattern drops a surface of transparency kt at pixel (x, y).
LUZ_INLINE bool mask_drops(int x, int y, real kt) {
    // bayer4 = {{0,8,2,10},{12,4,14,6},{3,11,1,9},{15,7,13,5}}, packed 4 bits per entry.
    const uint rows[4] = {0xA280u, 0x6E4Cu, 0x91B3u, 0x5D7Fu};
    const uint b = (rows[y & 3] >> (4 * (x & 3))) & 15u;
    return ((real)b + 0.5f) * (1.0f / 16.0f) < kt;
}
