// The instances for the lanes of a packet (stages/packet_trace.h), after the world's geometry
// as intersect_closest / intersect_any take them: each lane walks the top level alone from the
// tmax its world hits left (the packet walk knows one BVH level; an instance's lanes would each
// need the ray in its object space). Compiled in every kernel (stages/traverse.h has the top
// level, empty without instances); called under `if (LUZ_HAS_INSTANCES)` (packet_trace.h).
#pragma once

#include "stages/packet.h"

// The packet walks' kernels only: brute force has no top-level walk to hand lanes to.
#ifndef LUZ_BRUTE_FORCE

// intersect_closest's instance walk for the lanes of `lanes`: the finite rays the planes did
// not settle, their world hits (and tmax) already found.
LUZ_INLINE void instance_lanes_closest(const SceneData* s, const Ray* rays, int lanes, real* tmax, Hit* hits) {
    if (s->g.instance_root < 0) return;
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(lanes & (1 << l))) continue;
        TraversalRay tr = traversal_setup(&rays[l]);
        instances_closest(s, &rays[l], &tr, false, &tmax[l], &hits[l]);
    }
}

// The lanes of `lanes` that an instance blocks, as bits.
LUZ_INLINE int instance_lanes_any(const SceneData* s, const Ray* rays, int lanes, const real* tmax) {
    int blocked = 0;
    if (s->g.instance_root < 0) return blocked;
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(lanes & (1 << l))) continue;
        TraversalRay tr = traversal_setup(&rays[l]);
        Hit h;
        h.prim = LUZ_NO_HIT;
        set_hit_instance(&h, -1);
        if (instances_any(s, &rays[l], &tr, false, tmax[l], &h)) blocked |= 1 << l;
    }
    return blocked;
}
#endif  // !LUZ_BRUTE_FORCE
