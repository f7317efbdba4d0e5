// The top level of the two-level BVH: a walk over the instances' boxes (world space) whose
// leaves hand the ray, taken into each instance's object space, to the ordinary traversal of
// that instance's mesh (subtree_closest / subtree_any from its bottom-level root). Included by
// stages/traverse.h in kernels with LUZ_HAS_INSTANCES only.
#pragma once

#include "geom/instance.h"

// The ray in an instance's object space: the same t along it (the direction is not
// renormalised), so hits and tmax compare across instances and with the world's geometry.
LUZ_INLINE Ray instance_ray(LUZ_GLOBAL const LuzInstance* in, const Ray* r) {
    Ray o = *r;
    o.o = rows_point(in->to_object, r->o);
    o.d = rows_vector(in->to_object, r->d);
    return o;
}

// instance_ray for instance i: the triangle the ray leaves is that instance's only (~leaves,
// stages/ray.h), and none of the others'.
LUZ_INLINE Ray instance_ray_of(const SceneData* s, int i, const Ray* r) {
    Ray o = instance_ray(&s->instances[i], r);
    o.leaves = r->leaves_instance == i ? ~r->leaves : -1;
    return o;
}

// Up to four instances of one top-level leaf (payload as a cone leaf's: first, count).
LUZ_INLINE bool instance_leaf_closest(const SceneData* s, const Ray* r, int payload, bool mask_active, real* tmax,
                                      Hit* hit) {
    const int count = (payload & 3) + 1;
    const int first = payload >> 4;
    bool found = false;
    for (int i = first; i < first + count; ++i) {
        LUZ_GLOBAL const LuzInstance* in = &s->instances[i];
        const Ray o = instance_ray_of(s, i, r);
        if (!ray_is_finite(&o)) continue;
        TraversalRay tr = traversal_setup(&o);
        if (subtree_closest(s, &o, &tr, in->root, mask_active, tmax, hit)) {
            hit->instance = i;
            found = true;
        }
    }
    return found;
}

LUZ_INLINE bool instance_leaf_any(const SceneData* s, const Ray* r, int payload, bool mask_active, real tmax,
                                  Hit* hit) {
    const int count = (payload & 3) + 1;
    const int first = payload >> 4;
    for (int i = first; i < first + count; ++i) {
        LUZ_GLOBAL const LuzInstance* in = &s->instances[i];
        const Ray o = instance_ray_of(s, i, r);
        if (!ray_is_finite(&o)) continue;
        TraversalRay tr = traversal_setup(&o);
        if (subtree_any(s, &o, &tr, in->root, mask_active, tmax, hit)) {
            hit->instance = i;
            return true;
        }
    }
    return false;
}

// The top-level walk: every child box the ray meets waits on the stack with its near distance;
// entries beyond the nearest hit found since are skipped. `tr`: the world ray's set-up.
LUZ_INLINE bool instances_closest(const SceneData* s, const Ray* r, const TraversalRay* tr, bool mask_active,
                                  real* tmax, Hit* hit) {
    int stack_id[LUZ_BVH_STACK];
    real stack_t[LUZ_BVH_STACK];
    int sp = 0;
    int cur = s->g.instance_root;
    bool found = false;
    for (;;) {
        if (cur >= 0) {
            real4 tn;
            int mask = node_intersect(&s->nodes[cur], tr, r->tmin, *tmax, &tn);
            LUZ_GLOBAL const int* child = s->nodes[cur].child;
            const real d[4] = {tn.x, tn.y, tn.z, tn.w};
            while (mask != 0) {
                const int i = lowest_bit(mask);
                mask &= mask - 1;
                stack_id[sp] = child[i];
                stack_t[sp] = d[i];
                ++sp;
            }
        } else if (instance_leaf_closest(s, r, ~cur, mask_active, tmax, hit)) {
            found = true;
        }
        for (;;) {
            if (sp == 0) return found;
            --sp;
            if (stack_t[sp] <= *tmax) break;
        }
        cur = stack_id[sp];
    }
}

LUZ_INLINE bool instances_any(const SceneData* s, const Ray* r, const TraversalRay* tr, bool mask_active, real tmax,
                              Hit* hit) {
    int stack_id[LUZ_BVH_STACK];
    int sp = 0;
    int cur = s->g.instance_root;
    for (;;) {
        if (cur >= 0) {
            real4 tn;
            int mask = node_intersect(&s->nodes[cur], tr, r->tmin, tmax, &tn);
            LUZ_GLOBAL const int* child = s->nodes[cur].child;
            while (mask != 0) {
                stack_id[sp++] = child[lowest_bit(mask)];
                mask &= mask - 1;
            }
        } else if (instance_leaf_any(s, r, ~cur, mask_active, tmax, hit)) {
            return true;
        }
        if (sp == 0) return false;
        cur = stack_id[--sp];
    }
}
