// BVH traversal: closest hit (ordered, nearer children first, popped entries beyond the
// current hit culled) and any hit (early exit, for shadow rays). Planes are tested outside the
// hierarchy. Leaves hold one primitive kind each (host/bvh/bvh4.h).
#pragma once

#include "geom/cone.h"
#include "geom/plane.h"
#include "geom/sphere4.h"
#include "geom/triangle4.h"
#include "shade/sampling.h"
#include "stages/features.h"
#include "stages/ray.h"
#include "stages/scene_data.h"

// Box distances of the four children: [tnear, tfar] per lane; a lane is hit when tnear <= tfar.
// The far distance is enlarged by 2γ(3) (Ize, "Robust BVH Ray Traversal", JCGT 2013) so that
// rounding never loses a box the ray touches.
#define LUZ_BOX_ROBUST (1.0f + 2.0f * 3.0f * 5.96046448e-8f / (1.0f - 3.0f * 5.96046448e-8f))

typedef struct TraversalRay {
    real4 ox, oy, oz;            // origin, splat
    real4 idx, idy, idz;         // 1/direction, splat (zero components replaced by a tiny value)
    int near_x, near_y, near_z;  // which real4 of a node holds the planes the ray meets first
    int far_x, far_y, far_z;     // and last
    real dd, inv_dd;             // dot(d, d) and its inverse, for the sphere test
    int parallel;                // bit k: direction component k is zero (node_intersect)
#if LUZ_HAS_TRIANGLES
    TriangleRay4 tri;  // set up on the first triangle leaf only (tri_ready): most rays of a
    bool tri_ready;    // scene of spheres and a floor polygon never reach one
#endif
} TraversalRay;

// The triangle test's per-ray set-up, made at the ray's first triangle leaf (the members exist
// only in kernels with triangles: without, nothing calls the second function).
#if LUZ_HAS_TRIANGLES
LUZ_INLINE void triangle_setup_clear(TraversalRay* t) { t->tri_ready = false; }
LUZ_INLINE const TriangleRay4* triangle_setup_once(TraversalRay* t, const Ray* r) {
    if (!t->tri_ready) {
        t->tri = triangle4_ray_setup(r->o, r->d);
        t->tri_ready = true;
    }
    return &t->tri;
}
#else
LUZ_INLINE void triangle_setup_clear(TraversalRay* t) { (void)t; }
LUZ_INLINE const TriangleRay4* triangle_setup_once(TraversalRay* t, const Ray* r) {
    (void)t, (void)r;
    return 0;
}
#endif

LUZ_INLINE real safe_inverse(real d) {
    // A direction component of 0 would give inf and then 0·inf = NaN in the slab test.
    const real tiny = 1e-30f;
    return 1.0f / (fabs(d) > tiny ? d : copysign(tiny, d));
}

LUZ_INLINE TraversalRay traversal_setup(const Ray* r) {
    TraversalRay t;
    const real ix = safe_inverse(r->d.x), iy = safe_inverse(r->d.y), iz = safe_inverse(r->d.z);
    t.ox = make_real4_s(r->o.x);
    t.oy = make_real4_s(r->o.y);
    t.oz = make_real4_s(r->o.z);
    t.idx = make_real4_s(ix);
    t.idy = make_real4_s(iy);
    t.idz = make_real4_s(iz);
    // LuzBvhNode as float4s: 0..2 lo_x, lo_y, lo_z; 3..5 hi_x, hi_y, hi_z.
    t.near_x = ix < 0.0f ? 3 : 0;
    t.near_y = iy < 0.0f ? 4 : 1;
    t.near_z = iz < 0.0f ? 5 : 2;
    t.dd = dot3(r->d, r->d);
    t.inv_dd = 1.0f / t.dd;
    t.far_x = 3 - t.near_x;
    t.far_y = 5 - t.near_y;
    t.far_z = 7 - t.near_z;
    t.parallel = (r->d.x == 0.0f ? 1 : 0) | (r->d.y == 0.0f ? 2 : 0) | (r->d.z == 0.0f ? 4 : 0);
    triangle_setup_clear(&t);
    return t;
}

// The hit children as a 4-bit mask, and their near distances. Each axis' near and far planes are
// chosen by the direction's sign once per ray (an index, no per-lane min/max or branch), which
// also makes an empty slot (lo = +inf, hi = -inf) come out as tnear = +inf > tfar = -inf.
// A ray with a zero direction component lies in one plane of that axis: the slab holds it for
// every t when lo <= o <= hi (both faces included), for none otherwise. The 1/tiny inverse
// alone would give a face through the origin the distance 0, and so lose every box whose far
// face the ray runs along (the boxes of the triangles on one side of an edge the ray follows,
// which then never take part in the tie rule of leaf_intersect).
LUZ_INLINE void parallel_slab(real4 lo, real4 hi, real4 o, LUZ_PRIVATE real4* tn, LUZ_PRIVATE real4* tf) {
    const real4 inf = make_real4_s(INFINITY);
    *tn = select(inf, -inf, lo <= o);
    *tf = select(-inf, inf, o <= hi);
}

LUZ_INLINE int node_intersect(LUZ_GLOBAL const LuzBvhNode* n, const TraversalRay* t, real tmin, real tmax,
                              real4* tnear_out) {
    LUZ_GLOBAL const float4* planes = (LUZ_GLOBAL const float4*)n;
    const real4 nx = R4(planes[t->near_x]), fx = R4(planes[t->far_x]);
    const real4 ny = R4(planes[t->near_y]), fy = R4(planes[t->far_y]);
    const real4 nz = R4(planes[t->near_z]), fz = R4(planes[t->far_z]);
    // No operand can be NaN here (finite origin and inverse direction, ±inf planes give ±inf),
    // so min/max, which map to single instructions, are safe.
    real4 tnx = (nx - t->ox) * t->idx, tfx = (fx - t->ox) * t->idx;
    real4 tny = (ny - t->oy) * t->idy, tfy = (fy - t->oy) * t->idy;
    real4 tnz = (nz - t->oz) * t->idz, tfz = (fz - t->oz) * t->idz;
    if (t->parallel != 0) {  // rare, and the same for the whole ray: a predictable branch
        if (t->parallel & 1) parallel_slab(R4(planes[0]), R4(planes[3]), t->ox, &tnx, &tfx);
        if (t->parallel & 2) parallel_slab(R4(planes[1]), R4(planes[4]), t->oy, &tny, &tfy);
        if (t->parallel & 4) parallel_slab(R4(planes[2]), R4(planes[5]), t->oz, &tnz, &tfz);
    }
    const real4 tnear = max(max(tnx, tny), max(tnz, make_real4_s(tmin)));
    const real4 tfar = min(min(tfx, tfy), min(tfz, make_real4_s(tmax))) * LUZ_BOX_ROBUST;
    *tnear_out = tnear;
    const real_mask4 hit = tnear <= tfar;
    return (hit.x & 1) | (hit.y & 2) | (hit.z & 4) | (hit.w & 8);
}

// Index of the lowest set bit (OpenCL 1.2 has clz but not ctz).
LUZ_INLINE int lowest_bit(int mask) { return 31 - clz(mask & -mask); }

LUZ_INLINE int primitive_material(const SceneData* s, int kind, int index) {
    if (LUZ_HAS_SPHERES && kind == LUZ_KIND_SPHERE) return s->sphere_material[index];
    if (LUZ_HAS_TRIANGLES && kind == LUZ_KIND_TRIANGLE) return s->triangle_shading[index].material;
    if (LUZ_HAS_CONES && kind == LUZ_KIND_CONE) return s->cone_material[index];
    if (LUZ_HAS_PLANES && kind == LUZ_KIND_PLANE) return s->planes[index].material;
    return 0;
}

// Screen-door transparency: the primitive is absent from this pixel's rays.
LUZ_INLINE bool masked_out(const SceneData* s, int kind, int index, int px, int py) {
    if (!LUZ_HAS_MASK) return false;
    LUZ_GLOBAL const LuzMaterial* m = &s->materials[primitive_material(s, kind, index)];
    return m->mask && mask_drops(px, py, m->kd.w);
}

// Exact ties in t between two surfaces (a ray through an edge two faces share, or exactly
// through the line where two meshes meet) go to the smaller (kind, scene index), as in the
// reference (reference/intersect.cpp), whatever order the traversal meets them in, for the ties
// a triangle decides: triangle against triangle (by LuzTriangleShading::source) and a triangle
// against a cone or a plane (the triangle wins). Spheres and cones are in BVH order, without
// their scene index, and are tested with t < tmax: a sphere–triangle tie keeps whichever was
// found first, and a sphere or cone tied with a plane loses to the plane (tested first), where
// the reference would choose the sphere or cone.
LUZ_INLINE bool smaller_triangle(const SceneData* s, int slot, int other_slot) {
    return LUZ_HAS_TRIANGLES && s->triangle_shading[slot].source < s->triangle_shading[other_slot].source;
}

// Whether the triangle in `slot`, at exactly the t of the current hit, takes its place. With no
// hit yet, t equals the ray's own tmax, which is outside the open interval (tmin, tmax).
LUZ_INLINE bool triangle_wins_tie(const SceneData* s, int slot, const Hit* hit) {
    if (hit->prim == LUZ_NO_HIT) return false;
    const int kind = hit->prim & 3;
    if (kind == LUZ_KIND_TRIANGLE) return smaller_triangle(s, slot, hit->prim >> 2);
    return kind == LUZ_KIND_CONE || kind == LUZ_KIND_PLANE;  // the kinds after triangles
}

// The nearest of the lanes in `bits` (their t in t4), skipping screen-door surfaces where they
// are dropped; ties go to the lower lane, as a scalar loop over the leaf would, except between
// triangles, where they go to the smaller scene index (above). -1 if none.
LUZ_INLINE int nearest_lane(const SceneData* s, int kind, int slot0, int bits, real4 t4, bool mask_active,
                            const Ray* r) {
    const real t[4] = {t4.x, t4.y, t4.z, t4.w};
    int best = -1;
    for (int l = 0; l < 4; ++l) {
        if (!(bits & (1 << l))) continue;
        if (best >= 0 && !(t[l] < t[best]) &&
            !(kind == LUZ_KIND_TRIANGLE && t[l] == t[best] && smaller_triangle(s, slot0 + l, slot0 + best)))
            continue;
        if (mask_active && masked_out(s, kind, slot0 + l, r->px, r->py)) continue;
        best = l;
    }
    return best;
}

// The nearest of a leaf's `count` spheres from slot 4·first; updates *tmax and *hit with it.
LUZ_INLINE bool leaf_spheres(const SceneData* s, const Ray* r, const TraversalRay* tr, int first, int count,
                             bool mask_active, real* tmax, Hit* hit) {
    LUZ_GLOBAL const LuzSphere4* b = &s->spheres[first];
    real4 t4;
    const int bits = sphere4_intersect(R4(b->x), R4(b->y), R4(b->z), R4(b->r), r->o, r->d, tr->dd, tr->inv_dd, r->tmin,
                                       *tmax, count, &t4);
    if (bits == 0) return false;
    const int lane = nearest_lane(s, LUZ_KIND_SPHERE, 4 * first, bits, t4, mask_active, r);
    if (lane < 0) return false;
    const real t[4] = {t4.x, t4.y, t4.z, t4.w};
    *tmax = t[lane];
    hit->t = t[lane];
    hit->u = 0.0f;
    hit->v = 0.0f;
    hit->prim = (4 * first + lane) * 4 + LUZ_KIND_SPHERE;
    return true;
}

// The nearest of a leaf's `count` triangles from slot 4·first but the one the ray leaves;
// updates *tmax and *hit with it (a tie in t by the tie rule above).
LUZ_INLINE bool leaf_triangles(const SceneData* s, const Ray* r, TraversalRay* tr, int first, int count,
                               bool mask_active, real* tmax, Hit* hit) {
    const TriangleRay4* tri = triangle_setup_once(tr, r);
    LUZ_GLOBAL const LuzTriangle4* b = &s->triangles[first];
    const real4 p0[3] = {R4(b->p0[0]), R4(b->p0[1]), R4(b->p0[2])};
    const real4 p1[3] = {R4(b->p1[0]), R4(b->p1[1]), R4(b->p1[2])};
    const real4 p2[3] = {R4(b->p2[0]), R4(b->p2[1]), R4(b->p2[2])};
    real4 t4, b14, b24;
    int bits = triangle4_intersect(tri, p0, p1, p2, r->tmin, *tmax, count, &t4, &b14, &b24);
    if (bits == 0) return false;
    bits &= ~leaving_bit(r, 4 * first);  // not the triangle the ray leaves (Ray::leaves): integers, hit leaves only
    const int lane = nearest_lane(s, LUZ_KIND_TRIANGLE, 4 * first, bits, t4, mask_active, r);
    if (lane < 0) return false;
    const real t[4] = {t4.x, t4.y, t4.z, t4.w}, u[4] = {b14.x, b14.y, b14.z, b14.w},
               v[4] = {b24.x, b24.y, b24.z, b24.w};
    // triangle4_intersect includes t == tmax: a tie with the current hit (or the ray's end).
    if (t[lane] == *tmax && !triangle_wins_tie(s, 4 * first + lane, hit)) return false;
    *tmax = t[lane];
    hit->t = t[lane];
    hit->u = u[lane];
    hit->v = v[lane];
    hit->prim = (4 * first + lane) * 4 + LUZ_KIND_TRIANGLE;
    return true;
}

// The cones `first` to first + count − 1, in order; updates *tmax and *hit with each nearer hit.
LUZ_INLINE bool leaf_cones(const SceneData* s, const Ray* r, int first, int count, bool mask_active, real* tmax,
                           Hit* hit) {
    bool any = false;
    for (int i = first; i < first + count; ++i) {
        real t, frac;
        if (cone_intersect(R4(s->cones[i].base), R4(s->cones[i].apex), r->o, r->d, r->tmin, *tmax, &t, &frac)) {
            if (mask_active && masked_out(s, LUZ_KIND_CONE, i, r->px, r->py)) continue;
            *tmax = t;
            hit->t = t;
            hit->u = 0.0f;
            hit->v = frac;
            hit->prim = i * 4 + LUZ_KIND_CONE;
            any = true;
        }
    }
    return any;
}

// Intersects the primitives of one leaf; updates *tmax and *hit with a nearer hit.
// Returns true when anything was hit (any-hit callers stop there).
LUZ_INLINE bool leaf_intersect(const SceneData* s, const Ray* r, TraversalRay* tr, int payload, bool mask_active,
                               real* tmax, Hit* hit) {
    const int kind = (payload >> 2) & 3;
    const int count = (payload & 3) + 1;
    const int first = payload >> 4;
    if (LUZ_HAS_SPHERES && kind == LUZ_KIND_SPHERE) return leaf_spheres(s, r, tr, first, count, mask_active, tmax, hit);
    if (LUZ_HAS_TRIANGLES && kind == LUZ_KIND_TRIANGLE)
        return leaf_triangles(s, r, tr, first, count, mask_active, tmax, hit);
    if (LUZ_HAS_CONES && kind == LUZ_KIND_CONE) return leaf_cones(s, r, first, count, mask_active, tmax, hit);
    return false;
}

LUZ_INLINE bool planes_intersect(const SceneData* s, const Ray* r, bool mask_active, real* tmax, Hit* hit) {
    bool any = false;
    if (!LUZ_HAS_PLANES) return false;
    for (int i = 0; i < s->g.plane_count; ++i) {
        real t;
        if (plane_intersect(R4(s->planes[i].normal), r->o, r->d, r->tmin, *tmax, &t)) {
            if (mask_active && masked_out(s, LUZ_KIND_PLANE, i, r->px, r->py)) continue;
            *tmax = t;
            hit->t = t;
            hit->u = 0.0f;
            hit->v = 0.0f;
            hit->prim = i * 4 + LUZ_KIND_PLANE;
            any = true;
        }
    }
    return any;
}

#ifdef LUZ_BRUTE_FORCE
// Every leaf of every node, no box test: what the BVH saves, measured (KernelConfig::brute_force).
LUZ_INLINE bool intersect_every_leaf(const SceneData* s, const Ray* r, bool mask_active, bool any, Hit* hit) {
    hit->prim = LUZ_NO_HIT;
    if (!ray_is_finite(r)) return false;
    real tmax = r->tmax;
    bool found = planes_intersect(s, r, mask_active, &tmax, hit);
    if (found && any) return true;
    TraversalRay tr = traversal_setup(r);
    for (int n = 0; n < s->g.node_count; ++n)
        for (int l = 0; l < 4; ++l) {
            const int c = s->nodes[n].child[l];
            if (c < 0 && leaf_intersect(s, r, &tr, ~c, mask_active, &tmax, hit)) {
                found = true;
                if (any) return true;
            }
        }
    return found;
}
#define intersect_closest(s, r, mask_active, hit) intersect_every_leaf(s, r, mask_active, false, hit)
#define intersect_any(s, r, mask_active, hit) intersect_every_leaf(s, r, mask_active, true, hit)
#else

// The closest hit in the subtree under node `start` (an inner node or a leaf, ~leaf payload),
// for a ray whose nearest hit so far is at *tmax (updated with *hit). The whole-scene query
// below starts it at the root; the packet traversal (stages/packet.h) hands a lane over to it
// where too few lanes of a packet remain to share the node tests.
// Ordered traversal: of the children a node's box test hits, the nearest is visited next and the
// others wait on the stack with their distances (popped ones beyond the hit found since are
// skipped); with one hit child nothing is pushed, with two a single compare orders them.
// Left whole (70 lines): split into a function that returns the next node to visit, or into one
// that pushes three or four children sorted, it cost 0.66 % and 0.38 % more kernel instructions
// on balls_s4 (cachegrind, /work/notes/vgk.sh at 384²).
LUZ_INLINE bool subtree_closest(const SceneData* s, const Ray* r, TraversalRay* tr, int start, bool mask_active,
                                real* tmax_io, Hit* hit) {
    real tmax = *tmax_io;
    bool found = false;
    int stack_id[LUZ_BVH_STACK];
    real stack_t[LUZ_BVH_STACK];
    int sp = 0;
    int cur = start;
    for (;;) {
        if (cur >= 0) {
            real4 tn;
            int mask = node_intersect(&s->nodes[cur], tr, r->tmin, tmax, &tn);
            if (mask != 0) {
                LUZ_GLOBAL const int* child = s->nodes[cur].child;
                const real d[4] = {tn.x, tn.y, tn.z, tn.w};
                const int i0 = lowest_bit(mask);
                mask &= mask - 1;
                if (mask == 0) {
                    cur = child[i0];
                    continue;
                }
                const int i1 = lowest_bit(mask);
                mask &= mask - 1;
                if (mask == 0) {
                    const bool first_nearer = d[i0] <= d[i1];
                    const int near = first_nearer ? i0 : i1, far = first_nearer ? i1 : i0;
                    stack_id[sp] = child[far];
                    stack_t[sp] = d[far];
                    ++sp;
                    cur = child[near];
                    continue;
                }
                // Three or four: push them sorted far to near, then take the nearest.
                const int base = sp;
                int lane = i0;
                for (;;) {
                    int j = sp++;
                    while (j > base && stack_t[j - 1] < d[lane]) {
                        stack_id[j] = stack_id[j - 1];
                        stack_t[j] = stack_t[j - 1];
                        --j;
                    }
                    stack_id[j] = child[lane];
                    stack_t[j] = d[lane];
                    if (lane == i0)
                        lane = i1;
                    else if (mask != 0) {
                        lane = lowest_bit(mask);
                        mask &= mask - 1;
                    } else
                        break;
                }
                cur = stack_id[--sp];
                continue;
            }
        } else if (leaf_intersect(s, r, tr, ~cur, mask_active, &tmax, hit)) {
            found = true;
        }
        // Pop the next entry that may still be nearer than the hit found.
        for (;;) {
            if (sp == 0) {
                *tmax_io = tmax;
                return found;
            }
            --sp;
            if (stack_t[sp] <= tmax) break;
        }
        cur = stack_id[sp];
    }
}

// Whether anything in the subtree under `start` blocks the ray before tmax.
LUZ_INLINE bool subtree_any(const SceneData* s, const Ray* r, TraversalRay* tr, int start, bool mask_active, real tmax,
                            Hit* hit) {
    int stack_id[LUZ_BVH_STACK];
    int sp = 0;
    int cur = start;
    for (;;) {
        if (cur >= 0) {
            real4 tn;
            int mask = node_intersect(&s->nodes[cur], tr, r->tmin, tmax, &tn);
            if (mask != 0) {
                LUZ_GLOBAL const int* child = s->nodes[cur].child;
                cur = child[lowest_bit(mask)];
                mask &= mask - 1;
                while (mask != 0) {
                    stack_id[sp++] = child[lowest_bit(mask)];
                    mask &= mask - 1;
                }
                continue;
            }
        } else if (leaf_intersect(s, r, tr, ~cur, mask_active, &tmax, hit)) {
            return true;
        }
        if (sp == 0) return false;
        cur = stack_id[--sp];
    }
}

#if LUZ_HAS_INSTANCES
#include "stages/instances.h"
#else
// Without instances the top level is empty; the calls below are folded away unreached.
LUZ_INLINE bool instances_closest(const SceneData* s, const Ray* r, const TraversalRay* tr, bool mask_active,
                                  real* tmax, Hit* hit) {
    return (void)s, (void)r, (void)tr, (void)mask_active, (void)tmax, (void)hit, false;
}
LUZ_INLINE bool instances_any(const SceneData* s, const Ray* r, const TraversalRay* tr, bool mask_active, real tmax,
                              Hit* hit) {
    return (void)s, (void)r, (void)tr, (void)mask_active, (void)tmax, (void)hit, false;
}
#endif

// Closest hit in (tmin, tmax). `mask_active`: screen-door surfaces are skipped where dropped.
LUZ_INLINE bool intersect_closest(const SceneData* s, const Ray* r, bool mask_active, Hit* hit) {
    hit->prim = LUZ_NO_HIT;
    set_hit_instance(hit, -1);
    if (!ray_is_finite(r)) return false;
    real tmax = r->tmax;
    bool found = planes_intersect(s, r, mask_active, &tmax, hit);
    const bool instances = LUZ_HAS_INSTANCES && s->g.instance_root >= 0;
    if (!instances && s->g.root < 0) return found;
    // The world's own geometry first, then the instances (a nearer hit there replaces it).
    TraversalRay tr = traversal_setup(r);
    if (s->g.root >= 0) found = subtree_closest(s, r, &tr, s->g.root, mask_active, &tmax, hit) || found;
    if (instances) found = instances_closest(s, r, &tr, mask_active, &tmax, hit) || found;
    return found;
}

// Any hit in (tmin, tmax); *hit receives the primitive that was found (for transparent shadows).
LUZ_INLINE bool intersect_any(const SceneData* s, const Ray* r, bool mask_active, Hit* hit) {
    hit->prim = LUZ_NO_HIT;
    set_hit_instance(hit, -1);
    if (!ray_is_finite(r)) return false;
    real tmax = r->tmax;
    if (planes_intersect(s, r, mask_active, &tmax, hit)) return true;
    const bool instances = LUZ_HAS_INSTANCES && s->g.instance_root >= 0;
    if (!instances && s->g.root < 0) return false;
    TraversalRay tr = traversal_setup(r);
    if (s->g.root >= 0 && subtree_any(s, r, &tr, s->g.root, mask_active, tmax, hit)) return true;
    return instances && instances_any(s, r, &tr, mask_active, tmax, hit);
}
#endif  // LUZ_BRUTE_FORCE
