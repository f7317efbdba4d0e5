// The box of child `c` of a BVH node (LuzBvhNode keeps each coordinate of its four children's
// boxes as one float4, a child per lane), as two corners: for tests that look at one child.
#pragma once

#include "shared/types.h"

struct ChildBox {
    float lo[3], hi[3];
};

inline ChildBox child_box(const LuzBvhNode& n, int c) {
    const float* lx = &n.lo_x.x;
    const float* ly = &n.lo_y.x;
    const float* lz = &n.lo_z.x;
    const float* hx = &n.hi_x.x;
    const float* hy = &n.hi_y.x;
    const float* hz = &n.hi_z.x;
    return ChildBox{{lx[c], ly[c], lz[c]}, {hx[c], hy[c], hz[c]}};
}
