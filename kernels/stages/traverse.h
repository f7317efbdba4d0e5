// BVH traversal: closest hit (ordered, nearer children first, popped entries beyond the
// current hit culled) and any hit (early exit, for shadow rays). Planes are tested outside the
// hierarchy. Leaves hold one primitive kind each (host/bvh/bvh4.h).
#pragma once

#include "geom/cone.h"
#include "geom/plane.h"
#include "geom/sphere.h"
#include "geom/triangle.h"
#include "shade/sampling.h"
#include "stages/features.h"
#include "stages/ray.h"
#include "stages/scene_data.h"

// Box distances of the four children: [tnear, tfar] per lane; a lane is hit when tnear <= tfar.
// The far distance is enlarged by 2γ(3) (Ize, "Robust BVH Ray Traversal", JCGT 2013) so that
// rounding never loses a box the ray touches.
#define LUZ_BOX_ROBUST (1.0f + 2.0f * 3.0f * 5.96046448e-8f / (1.0f - 3.0f * 5.96046448e-8f))

typedef struct TraversalRay {
    float4 ox, oy, oz;     // origin, splat
    float4 idx, idy, idz;  // 1/direction, splat (zero components replaced by a tiny value)
    bool neg_x, neg_y, neg_z;  // the direction's signs: which box plane the ray meets first
#if LUZ_HAS_TRIANGLES
    TriangleRay tri;
#endif
} TraversalRay;

LUZ_INLINE float safe_inverse(float d) {
    // A direction component of 0 would give inf and then 0·inf = NaN in the slab test.
    const float tiny = 1e-30f;
    return 1.0f / (fabs(d) > tiny ? d : copysign(tiny, d));
}

LUZ_INLINE TraversalRay traversal_setup(const Ray* r) {
    TraversalRay t;
    t.ox = (float4)(r->o.x);
    t.oy = (float4)(r->o.y);
    t.oz = (float4)(r->o.z);
    t.idx = (float4)(safe_inverse(r->d.x));
    t.idy = (float4)(safe_inverse(r->d.y));
    t.idz = (float4)(safe_inverse(r->d.z));
    t.neg_x = t.idx.x < 0.0f;
    t.neg_y = t.idy.x < 0.0f;
    t.neg_z = t.idz.x < 0.0f;
#if LUZ_HAS_TRIANGLES
    t.tri = triangle_ray_setup(r->d);
#endif
    return t;
}

// int4 of -1 (hit) / 0 per child, and the near distances. The near and far planes of each axis
// are chosen by the direction's sign, once for all four boxes (no per-lane min/max), which also
// makes an empty slot (lo = +inf, hi = -inf) come out as tnear = +inf > tfar = -inf: a miss.
LUZ_INLINE int4 node_intersect(__global const LuzBvhNode* n, const TraversalRay* t, float tmin, float tmax,
                               float4* tnear_out) {
    const float4 nx = t->neg_x ? n->hi_x : n->lo_x, fx = t->neg_x ? n->lo_x : n->hi_x;
    const float4 ny = t->neg_y ? n->hi_y : n->lo_y, fy = t->neg_y ? n->lo_y : n->hi_y;
    const float4 nz = t->neg_z ? n->hi_z : n->lo_z, fz = t->neg_z ? n->lo_z : n->hi_z;
    // No operand can be NaN here (finite origin and inverse direction, ±inf planes give ±inf),
    // so min/max, which map to single instructions, are safe.
    const float4 tnear = max(max((nx - t->ox) * t->idx, (ny - t->oy) * t->idy), max((nz - t->oz) * t->idz, (float4)(tmin)));
    const float4 tfar = min(min((fx - t->ox) * t->idx, (fy - t->oy) * t->idy), min((fz - t->oz) * t->idz, (float4)(tmax))) * LUZ_BOX_ROBUST;
    *tnear_out = tnear;
    return tnear <= tfar;
}

LUZ_INLINE int primitive_material(const SceneData* s, int kind, int index) {
    switch (kind) {
#if LUZ_HAS_SPHERES
    case LUZ_KIND_SPHERE: return s->sphere_material[index];
#endif
#if LUZ_HAS_TRIANGLES
    case LUZ_KIND_TRIANGLE: return s->triangle_shading[index].material;
#endif
#if LUZ_HAS_CONES
    case LUZ_KIND_CONE: return s->cone_material[index];
#endif
#if LUZ_HAS_PLANES
    case LUZ_KIND_PLANE: return s->planes[index].material;
#endif
    default: return 0;
    }
}

// Screen-door transparency: the primitive is absent from this pixel's rays.
LUZ_INLINE bool masked_out(const SceneData* s, int kind, int index, int px, int py) {
#if LUZ_HAS_MASK
    __global const LuzMaterial* m = &s->materials[primitive_material(s, kind, index)];
    return m->mask && mask_drops(px, py, m->kd.w);
#else
    (void)s; (void)kind; (void)index; (void)px; (void)py;
    return false;
#endif
}

// Intersects the primitives of one leaf; updates *tmax and *hit with a nearer hit.
// Returns true when anything was hit (any-hit callers stop there).
LUZ_INLINE bool leaf_intersect(const SceneData* s, const Ray* r, const TraversalRay* tr, int payload, bool mask_active,
                               float* tmax, LuzHit* hit) {
    const int kind = (payload >> 2) & 3;
    const int count = (payload & 3) + 1;
    const int first = payload >> 4;
    bool any = false;
    (void)tr;
    (void)mask_active;
#if LUZ_HAS_SPHERES
    if (kind == LUZ_KIND_SPHERE) {
        for (int i = first; i < first + count; ++i) {
            float t;
            if (sphere_intersect(s->spheres[i], r->o, r->d, r->tmin, *tmax, &t)) {
                if (mask_active && masked_out(s, LUZ_KIND_SPHERE, i, r->px, r->py)) continue;
                *tmax = t;
                hit->t = t;
                hit->u = 0.0f;
                hit->v = 0.0f;
                hit->prim = i * 4 + LUZ_KIND_SPHERE;
                any = true;
            }
        }
    }
#endif
#if LUZ_HAS_TRIANGLES
    if (kind == LUZ_KIND_TRIANGLE) {
        for (int i = first; i < first + count; ++i) {
            __global const LuzTriangle* tri = &s->triangles[i];
            float t, b1, b2;
            if (triangle_intersect(&tr->tri, r->o, tri->p0.xyz, tri->p1.xyz, tri->p2.xyz, r->tmin, *tmax, &t, &b1, &b2)) {
                if (mask_active && masked_out(s, LUZ_KIND_TRIANGLE, i, r->px, r->py)) continue;
                *tmax = t;
                hit->t = t;
                hit->u = b1;
                hit->v = b2;
                hit->prim = i * 4 + LUZ_KIND_TRIANGLE;
                any = true;
            }
        }
    }
#endif
#if LUZ_HAS_CONES
    if (kind == LUZ_KIND_CONE) {
        for (int i = first; i < first + count; ++i) {
            float t, frac;
            if (cone_intersect(s->cones[i].base, s->cones[i].apex, r->o, r->d, r->tmin, *tmax, &t, &frac)) {
                if (mask_active && masked_out(s, LUZ_KIND_CONE, i, r->px, r->py)) continue;
                *tmax = t;
                hit->t = t;
                hit->u = 0.0f;
                hit->v = frac;
                hit->prim = i * 4 + LUZ_KIND_CONE;
                any = true;
            }
        }
    }
#endif
    return any;
}

LUZ_INLINE bool planes_intersect(const SceneData* s, const Ray* r, bool mask_active, float* tmax, LuzHit* hit) {
    bool any = false;
#if LUZ_HAS_PLANES
    for (int i = 0; i < s->g.plane_count; ++i) {
        float t;
        if (plane_intersect(s->planes[i].normal, r->o, r->d, r->tmin, *tmax, &t)) {
            if (mask_active && masked_out(s, LUZ_KIND_PLANE, i, r->px, r->py)) continue;
            *tmax = t;
            hit->t = t;
            hit->u = 0.0f;
            hit->v = 0.0f;
            hit->prim = i * 4 + LUZ_KIND_PLANE;
            any = true;
        }
    }
#else
    (void)s; (void)r; (void)mask_active; (void)tmax; (void)hit;
#endif
    return any;
}

// Closest hit in (tmin, tmax). `mask_active`: screen-door surfaces are skipped where dropped.
LUZ_INLINE bool intersect_closest(const SceneData* s, const Ray* r, bool mask_active, LuzHit* hit) {
    hit->prim = LUZ_NO_HIT;
    if (!ray_is_finite(r)) return false;
    float tmax = r->tmax;
    bool found = planes_intersect(s, r, mask_active, &tmax, hit);
    if (s->g.root < 0) return found;

    const TraversalRay tr = traversal_setup(r);
    int stack_id[LUZ_BVH_STACK];
    float stack_t[LUZ_BVH_STACK];
    int sp = 0;
    int node = s->g.root;
    for (;;) {
        float4 tn;
        const int4 m = node_intersect(&s->nodes[node], &tr, r->tmin, tmax, &tn);
        // Gather the hit children and sort them far to near (at most four: insertion sort).
        int ids[4];
        float ds[4];
        int k = 0;
        const float tnl[4] = {tn.x, tn.y, tn.z, tn.w};
        const int ml[4] = {m.x, m.y, m.z, m.w};
        for (int lane = 0; lane < 4; ++lane) {
            if (!ml[lane]) continue;
            const int id = s->nodes[node].child[lane];
            const float d = tnl[lane];
            int j = k++;
            while (j > 0 && ds[j - 1] < d) {
                ids[j] = ids[j - 1];
                ds[j] = ds[j - 1];
                --j;
            }
            ids[j] = id;
            ds[j] = d;
        }
        for (int j = 0; j < k; ++j) {
            stack_id[sp] = ids[j];
            stack_t[sp] = ds[j];
            ++sp;
        }
        // Pop until an inner node is found; leaves are intersected on the way.
        node = -1;
        while (sp > 0) {
            --sp;
            if (stack_t[sp] > tmax) continue;  // farther than the hit found since it was pushed
            const int id = stack_id[sp];
            if (id >= 0) {
                node = id;
                break;
            }
            if (leaf_intersect(s, r, &tr, ~id, mask_active, &tmax, hit)) found = true;
        }
        if (node < 0) break;
    }
    return found;
}

// Any hit in (tmin, tmax); *hit receives the primitive that was found (for transparent shadows).
LUZ_INLINE bool intersect_any(const SceneData* s, const Ray* r, bool mask_active, LuzHit* hit) {
    hit->prim = LUZ_NO_HIT;
    if (!ray_is_finite(r)) return false;
    float tmax = r->tmax;
    if (planes_intersect(s, r, mask_active, &tmax, hit)) return true;
    if (s->g.root < 0) return false;

    const TraversalRay tr = traversal_setup(r);
    int stack_id[LUZ_BVH_STACK];
    int sp = 0;
    stack_id[sp++] = s->g.root;
    while (sp > 0) {
        const int id = stack_id[--sp];
        if (id < 0) {
            if (leaf_intersect(s, r, &tr, ~id, mask_active, &tmax, hit)) return true;
            continue;
        }
        float4 tn;
        const int4 m = node_intersect(&s->nodes[id], &tr, r->tmin, tmax, &tn);
        __global const int* child = s->nodes[id].child;
        if (m.x) stack_id[sp++] = child[0];
        if (m.y) stack_id[sp++] = child[1];
        if (m.z) stack_id[sp++] = child[2];
        if (m.w) stack_id[sp++] = child[3];
    }
    return false;
}
