// The seed's ray tracer for the 16 eye rays of a 4×4 block of samples, stepping together: each
// lane keeps its own explicit ray stack (trace_eye_ray's, in the same order), and at each step
// the rays the lanes pop are intersected as one packet; the shadow rays of a light sample are
// traced as one packet too. A lane's colour and counts are made of exactly the operations
// trace_eye_ray would do for it, in the same order, so the image is the per-pixel kernel's bit
// for bit (tests/crosscheck). Screen-door masks and brute force keep the single-ray queries
// (LUZ_PACKET_TRAVERSAL off), the lanes still stepping together.
#pragma once

#include "stages/instance_lanes.h"
#include "stages/packet.h"
#include "stages/trace.h"

#if !LUZ_HAS_MASK && !defined(LUZ_BRUTE_FORCE)
#define LUZ_PACKET_TRAVERSAL 1
#else
#define LUZ_PACKET_TRAVERSAL 0
#endif
// Fewer lanes than this trace alone from the root (a packet's set-up is not repaid).
#define LUZ_PACKET_MIN_LANES 3

#ifndef LUZ_REAL_IS_DOUBLE
// camera_ray for the 16 samples of a 4×4 block at sub-pixel offset (ox, oy): lane l is pixel
// (bx + l % 4, by + l / 4). The same operations per lane in the same order, sixteen wide (IEEE
// division and square root round correctly in every lane, vector or scalar, and FP contraction
// is off), so each ray is camera_ray's bit for bit; the scalar code's four divisions and square
// root per ray cost 7 % of a render of SPD tetra.
LUZ_INLINE void camera_packet(const LuzGlobals* g, int bx, int by, real ox, real oy, Ray* eyes) {
    const lanef col = make_float16(0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3, 0, 1, 2, 3);
    const lanef row = make_float16(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3);
    const lanef sx = ((lanef)((real)bx) + col) + (lanef)(ox);  // (real)x + offset
    const lanef sy = ((lanef)((real)by) + row) + (lanef)(oy);
    const lanef x = (lanef)(2.0f) * sx / (lanef)((real)g->width) - (lanef)(1.0f);
    const lanef y = (lanef)(1.0f) - (lanef)(2.0f) * sy / (lanef)((real)g->height);
    const real3 f = f4_xyz(g->forward), rt = f4_xyz(g->right), up = f4_xyz(g->up);
    lanef dx = ((lanef)(f.x) + (lanef)(rt.x) * x) + (lanef)(up.x) * y;
    lanef dy = ((lanef)(f.y) + (lanef)(rt.y) * x) + (lanef)(up.y) * y;
    lanef dz = ((lanef)(f.z) + (lanef)(rt.z) * x) + (lanef)(up.z) * y;
    const lanef l2 = (dx * dx + dy * dy) + dz * dz;  // safe_normalize3
    const lanei positive = l2 > (lanef)(0.0f);
    const lanef inv = (lanef)(1.0f) / sqrt(l2);
    dx = select(dx, dx * inv, positive);
    dy = select(dy, dy * inv, positive);
    dz = select(dz, dz * inv, positive);
    const real3 eye = f4_xyz(g->eye);
    for (int l = 0; l < LUZ_LANES; ++l) {
        eyes[l].o = eye;
        eyes[l].d = make_real3(LUZ_LANE_OF(dx, l), LUZ_LANE_OF(dy, l), LUZ_LANE_OF(dz, l));
        eyes[l].tmin = 0.0f;
        eyes[l].tmax = INFINITY;
        eyes[l].px = bx + (l & 3);
        eyes[l].py = by + (l >> 2);
        ray_leaves_nothing(&eyes[l]);
    }
}
#endif

#if LUZ_PACKET_TRAVERSAL
// The lanes of `lanes` that are finite rays, each with its planes' hit (hits[l], tmax[l]: the
// walks below take it from there).
LUZ_INLINE int lanes_past_planes(const SceneData* s, const Ray* rays, int lanes, real* tmax, Hit* hits) {
    int traced = 0;
    for (int l = 0; l < LUZ_LANES; ++l) {
        hits[l].prim = LUZ_NO_HIT;
        set_hit_instance(&hits[l], -1);
        if (!(lanes & (1 << l)) || !ray_is_finite(&rays[l])) continue;
        tmax[l] = rays[l].tmax;
        planes_intersect(s, &rays[l], false, &tmax[l], &hits[l]);
        traced |= 1 << l;
    }
    return traced;
}

// The world's BVH for the lanes of `traced`: as a packet, or, when too few lanes to repay its
// set-up, lane by lane from the root.
LUZ_INLINE void world_closest(const SceneData* s, const Ray* rays, int traced, real* tmax, Hit* hits) {
    if (popcount(traced) >= LUZ_PACKET_MIN_LANES) {
        packet_closest(s, rays, traced, tmax, hits);
        return;
    }
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(traced & (1 << l))) continue;
        TraversalRay tr = traversal_setup(&rays[l]);
        subtree_closest(s, &rays[l], &tr, s->g.root, false, &tmax[l], &hits[l]);
    }
}

// intersect_closest for the lanes of `lanes`: hits[l] for each (LUZ_NO_HIT on a miss). The
// planes, the world's geometry, then the instances lane by lane (instance_lanes.h).
LUZ_INLINE void closest_hits(const SceneData* s, const Ray* rays, int lanes, Hit* hits) {
    real tmax[LUZ_LANES];
    const int traced = lanes_past_planes(s, rays, lanes, tmax, hits);
    if (s->g.root >= 0 && traced != 0) world_closest(s, rays, traced, tmax, hits);
    if (LUZ_HAS_INSTANCES) instance_lanes_closest(s, rays, traced, tmax, hits);
}

// The lanes of `traced` that the world's BVH blocks, as bits: as a packet, or lane by lane.
LUZ_INLINE int world_any(const SceneData* s, const Ray* rays, int traced, const real* tmax) {
    if (popcount(traced) >= LUZ_PACKET_MIN_LANES) return packet_any(s, rays, traced, tmax);
    int blocked = 0;
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(traced & (1 << l))) continue;
        TraversalRay tr = traversal_setup(&rays[l]);
        Hit h;
        h.prim = LUZ_NO_HIT;
        if (subtree_any(s, &rays[l], &tr, s->g.root, false, tmax[l], &h)) blocked |= 1 << l;
    }
    return blocked;
}

// intersect_any for the lanes of `lanes`: the blocked ones as bits. The planes, the world's
// geometry, then, for the lanes still unblocked, the instances (instance_lanes.h).
LUZ_INLINE int occluded_lanes(const SceneData* s, const Ray* rays, int lanes) {
    int blocked = 0;
    real tmax[LUZ_LANES];
    int traced = 0;
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(lanes & (1 << l)) || !ray_is_finite(&rays[l])) continue;
        tmax[l] = rays[l].tmax;
        Hit h;
        h.prim = LUZ_NO_HIT;
        if (planes_intersect(s, &rays[l], false, &tmax[l], &h))
            blocked |= 1 << l;
        else
            traced |= 1 << l;
    }
    int world = 0;
    if (s->g.root >= 0 && traced != 0) world = world_any(s, rays, traced, tmax);
    if (LUZ_HAS_INSTANCES) world |= instance_lanes_any(s, rays, traced & ~world, tmax);
    return blocked | world;
}
#else
// The single-ray queries lane by lane: screen-door masks (each pixel's pattern) and brute force.
LUZ_INLINE void closest_hits(const SceneData* s, const Ray* rays, int lanes, Hit* hits) {
    for (int l = 0; l < LUZ_LANES; ++l) {
        hits[l].prim = LUZ_NO_HIT;
        if (lanes & (1 << l)) intersect_closest(s, &rays[l], LUZ_HAS_MASK, &hits[l]);
    }
}

LUZ_INLINE int occluded_lanes(const SceneData* s, const Ray* rays, int lanes) {
    int blocked = 0;
    for (int l = 0; l < LUZ_LANES; ++l) {
        Hit h;
        if ((lanes & (1 << l)) && intersect_any(s, &rays[l], LUZ_HAS_MASK, &h)) blocked |= 1 << l;
    }
    return blocked;
}
#endif

// Each lane's surface point offset to both sides of its geometric normal, sides[l][0] along ng
// and [1] against it: where its shadow rays and its children start (shadow_ray, child_origin).
// Lane by lane through geom/offset.h's one rule: a sixteen-wide copy of it (bit for bit in host
// tests) saved ~0.4 % of teapot's instructions, but a rule in two places escapes the mutation
// check (Mutations/BrokenKernels no_offset patches offset.h alone), so it was taken out.
LUZ_INLINE void surface_sides_lanes(const Surface* sf, int lanes, real3 (*sides)[2]) {
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(lanes & (1 << l))) continue;
        sides[l][0] = surface_offset(sf[l].p, sf[l].ng, sf[l].err);
        sides[l][1] = surface_offset(sf[l].p, -sf[l].ng, sf[l].err);
    }
}

// specular_term of each lane of `lanes` towards its to_light[l], into spec[l]: the cosines lane
// by lane, the powers (most of the highlight's cost: a division and two series on one lane's
// latency) sixteen at once by unit_power_lanes, which gives each lane unit_power's bits.
LUZ_INLINE void highlight_lanes(const SceneData* s, const Surface* sf, const Ray* r, int lanes, const real3* to_light,
                                real* spec) {
    real c[LUZ_LANES], ns[LUZ_LANES];
    int powers = 0;
    for (int l = 0; l < LUZ_LANES; ++l) {
        c[l] = ns[l] = 1.0f;  // the lanes without a power: 1^1, no denormal or NaN in the vector
        if (!(lanes & (1 << l))) continue;
        LUZ_GLOBAL const LuzMaterial* m = &s->materials[sf[l].material];
        real cosine;
        if (!has_highlight(m) || !specular_cosine(m->specular, sf[l].ns, to_light[l], -r[l].d, &cosine)) {
            spec[l] = 0.0f;
            continue;
        }
        if (!specular_needs_power(cosine, m->ka.w, &spec[l])) continue;
        c[l] = fmin(cosine, (real)1);
        ns[l] = m->ka.w;
        powers |= 1 << l;
    }
    if (powers == 0) return;
    if ((powers & (powers - 1)) == 0) {  // one lane: its scalar power, the same bits
        const int l = 31 - clz(powers);
        spec[l] = unit_power(c[l], ns[l]);
        return;
    }
    const lanef p = unit_power_lanes(vload16(0, c), vload16(0, ns));
    for (int l = 0; l < LUZ_LANES; ++l)
        if (powers & (1 << l)) spec[l] = LUZ_LANE_OF(p, l);
}

// illuminate() for the lanes of `lanes` (Phong-shaded surfaces, opaque shadows): the same terms
// in the same order per lane, with each light sample's shadow rays traced as one packet.
LUZ_INLINE void illuminate_packet(const SceneData* s, const Surface* sf, const Ray* r, int lanes, real3 (*sides)[2],
                                  real3* out, RayCounters* counts) {
    real3 tex[LUZ_LANES];
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(lanes & (1 << l))) continue;
        LUZ_GLOBAL const LuzMaterial* m = &s->materials[sf[l].material];
        tex[l] = texture_colour(s, m, sf[l].uv);
        out[l] = R3(f4_xyz(m->ka)) * tex[l] * R3(f4_xyz(s->g.ambient));
    }
    for (int li = 0; li < LUZ_LIGHTS(s); ++li) {
        LUZ_GLOBAL const LuzLight* light = scene_light(s, li);
        for (int si = 0; si < light->samples; ++si) {
            Ray shadow[LUZ_LANES];
            real3 to_light[LUZ_LANES];
            real dist[LUZ_LANES], ndotl[LUZ_LANES];
            int wanted = 0;
            for (int l = 0; l < LUZ_LANES; ++l) {
                if (!(lanes & (1 << l))) continue;
                if (!light_direction(light, si, sf[l].p, &to_light[l], &dist[l])) continue;
                ndotl[l] = dot3(sf[l].ns, to_light[l]);
                if (!(ndotl[l] > 0.0f)) continue;
                shadow_ray(s, &sf[l], light, si, sf[l].p, sf[l].ng, sf[l].err, sides[l][0], sides[l][1], ndotl[l],
                           to_light[l], dist[l], &shadow[l].o, &shadow[l].d, &shadow[l].tmax);
                shadow[l].tmin = 0.0f;
                shadow[l].px = r[l].px;
                shadow[l].py = r[l].py;
                ray_leaves(&shadow[l], &sf[l]);
                wanted |= 1 << l;
                ++counts[l].shadow;
            }
            if (wanted == 0) continue;
            const int lit = wanted & ~occluded_lanes(s, shadow, wanted);
            if (lit == 0) continue;
            real spec[LUZ_LANES];
            if (LUZ_HAS_PHONG || LUZ_HAS_BLINN) highlight_lanes(s, sf, r, lit, to_light, spec);
            for (int l = 0; l < LUZ_LANES; ++l) {
                if (!(lit & (1 << l))) continue;
                LUZ_GLOBAL const LuzMaterial* m = &s->materials[sf[l].material];
                out[l] += light_contribution_with(m, light, tex[l], ndotl[l], dist[l], make_real3_s(1.0f),
                                                  (LUZ_HAS_PHONG || LUZ_HAS_BLINN) ? spec[l] : 0.0f);
            }
        }
    }
}

// shade_local for the lanes of `lanes`: Gouraud surfaces and transparent shadows lane by lane,
// the rest with packets of shadow rays.
LUZ_INLINE void shade_local_lanes(const SceneData* s, const Surface* sf, const Ray* r, int lanes, real3 (*sides)[2],
                                  real3* out, RayCounters* counts) {
    if (LUZ_HAS_TRANSPARENT_SHADOWS) {  // the shadow rays' colour is each lane's own walk
        for (int l = 0; l < LUZ_LANES; ++l)
            if (lanes & (1 << l)) out[l] = shade_local(s, &sf[l], &r[l], &counts[l].shadow);
        return;
    }
    int together = lanes;
    for (int l = 0; LUZ_HAS_GOURAUD && l < LUZ_LANES; ++l) {
        if (!(lanes & (1 << l))) continue;
        LUZ_GLOBAL const LuzMaterial* m = &s->materials[sf[l].material];
        if (sf[l].kind == LUZ_KIND_TRIANGLE && m->shading == LUZ_SHADE_GOURAUD) {
            out[l] = shade_local(s, &sf[l], &r[l], &counts[l].shadow);
            together &= ~(1 << l);
        }
    }
    if (together != 0) illuminate_packet(s, sf, r, together, sides, out, counts);
}

// Each lane of `lanes` starts its ray stack with its eye ray (counted), its colour black.
LUZ_INLINE void eye_stacks(const Ray* eyes, int lanes, StackRay (*stack)[LUZ_RAY_STACK], int* sp, real3* colour,
                           RayCounters* counts) {
    for (int l = 0; l < LUZ_LANES; ++l) {
        sp[l] = 0;
        colour[l] = make_real3_s(0.0f);
        if (!(lanes & (1 << l))) continue;
        ++counts[l].eye;
        stack[l][0].o = eyes[l].o;
        stack[l][0].d = eyes[l].d;
        stack[l][0].weight = make_real3_s(1.0f);
        stack[l][0].depth = 1;
        stack[l][0].leaves = stack[l][0].leaves_instance = -1;
        sp[l] = 1;
    }
}

// Benchmarking (LUZ_PRIMARY_ONLY): each lane's eye ray only, its colour what it hits.
LUZ_INLINE void primary_packet(const SceneData* s, const Ray* eyes, int lanes, real3* colour, RayCounters* counts) {
    Hit eye_hits[LUZ_LANES];
    closest_hits(s, eyes, lanes, eye_hits);
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(lanes & (1 << l))) continue;
        if (eye_hits[l].prim != LUZ_NO_HIT) ++counts[l].eye_hit;
        colour[l] = primary_colour(s, &eye_hits[l]);
    }
}

// Each lane of `live` pops the next ray of its stack, with its weight and depth.
LUZ_INLINE void pop_lanes(const Ray* eyes, int live, StackRay (*stack)[LUZ_RAY_STACK], int* sp, Ray* r, real3* weight,
                          int* depth) {
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(live & (1 << l))) continue;
        --sp[l];
        r[l] = stack_ray(&stack[l][sp[l]], &eyes[l]);
        weight[l] = stack[l][sp[l]].weight;
        depth[l] = stack[l][sp[l]].depth;
    }
}

// The lanes of `live` whose ray hit something, with their surfaces in sf; the others take the
// background, weighted.
LUZ_INLINE int surfaces_hit(const SceneData* s, const Ray* r, const Hit* h, int live, const real3* weight,
                            const int* depth, Surface* sf, real3* colour, RayCounters* counts) {
    int hit = 0;
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(live & (1 << l))) continue;
        if (h[l].prim == LUZ_NO_HIT) {
            colour[l] += weight[l] * R3(f4_xyz(s->g.background));
            continue;
        }
        if (depth[l] == 1) ++counts[l].eye_hit;
        sf[l] = surface_at(s, &r[l], &h[l]);
        hit |= 1 << l;
    }
    return hit;
}

// trace_eye_ray for the lanes of `lanes`: colour[l] for each, its rays counted in counts[l].
LUZ_INLINE void trace_eye_packet(const SceneData* s, const Ray* eyes, int lanes, real3* colour, RayCounters* counts) {
    StackRay stack[LUZ_LANES][LUZ_RAY_STACK];
    int sp[LUZ_LANES];
    eye_stacks(eyes, lanes, stack, sp, colour, counts);
    if (LUZ_PRIMARY_ONLY) {
        primary_packet(s, eyes, lanes, colour, counts);
        return;
    }
    int live = lanes;
    while (live != 0) {
        Ray r[LUZ_LANES];
        real3 weight[LUZ_LANES];
        int depth[LUZ_LANES];
        pop_lanes(eyes, live, stack, sp, r, weight, depth);
        Hit h[LUZ_LANES];
        closest_hits(s, r, live, h);
        Surface sf[LUZ_LANES];
        const int hit = surfaces_hit(s, r, h, live, weight, depth, sf, colour, counts);
        real3 local_colour[LUZ_LANES], sides[LUZ_LANES][2];
        if (hit != 0) {
            surface_sides_lanes(sf, hit, sides);
            shade_local_lanes(s, sf, r, hit, sides, local_colour, counts);
        }
        live = 0;
        for (int l = 0; l < LUZ_LANES; ++l) {
            if (hit & (1 << l)) {
                LUZ_GLOBAL const LuzMaterial* m = &s->materials[sf[l].material];
                colour[l] += weight[l] * R3(f4_xyz(m->w_local)) * local_colour[l];
                spawn_children_from(s, &r[l], &sf[l], m, weight[l], depth[l], stack[l], &sp[l], &counts[l], sides[l]);
            }
            if (sp[l] > 0) live |= 1 << l;
        }
    }
}
