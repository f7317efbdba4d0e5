// The seed's ray tracer for the 16 eye rays of a 4×4 block of samples, stepping together: each
// lane keeps its own explicit ray stack (trace_eye_ray's, in the same order), and at each step
// the rays the lanes pop are intersected as one packet; the shadow rays of a light sample are
// traced as one packet too. A lane's colour and counts are made of exactly the operations
// trace_eye_ray would do for it, in the same order, so the image is the per-pixel kernel's bit
// for bit (tests/crosscheck). Screen-door masks and brute force keep the single-ray queries
// (LUZ_PACKET_TRAVERSAL off), the lanes still stepping together.
#pragma once

#include "stages/packet.h"
#include "stages/trace.h"

#if !LUZ_HAS_MASK && !defined(LUZ_BRUTE_FORCE)
#define LUZ_PACKET_TRAVERSAL 1
#else
#define LUZ_PACKET_TRAVERSAL 0
#endif
// Fewer lanes than this trace alone from the root (a packet's set-up is not repaid).
#define LUZ_PACKET_MIN_LANES 3

// intersect_closest for the lanes of `lanes`: hits[l] for each (LUZ_NO_HIT on a miss).
LUZ_INLINE void closest_hits(const SceneData* s, const Ray* rays, int lanes, Hit* hits) {
#if LUZ_PACKET_TRAVERSAL
    real tmax[LUZ_LANES];
    int traced = 0;
    for (int l = 0; l < LUZ_LANES; ++l) {
        hits[l].prim = LUZ_NO_HIT;
        if (!(lanes & (1 << l)) || !ray_is_finite(&rays[l])) continue;
        tmax[l] = rays[l].tmax;
        planes_intersect(s, &rays[l], false, &tmax[l], &hits[l]);
        traced |= 1 << l;
    }
    if (s->g.root < 0 || traced == 0) return;
    if (popcount(traced) >= LUZ_PACKET_MIN_LANES) {
        packet_closest(s, rays, traced, tmax, hits);
        return;
    }
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(traced & (1 << l))) continue;
        TraversalRay tr = traversal_setup(&rays[l]);
        subtree_closest(s, &rays[l], &tr, s->g.root, false, &tmax[l], &hits[l]);
    }
#else
    for (int l = 0; l < LUZ_LANES; ++l) {
        hits[l].prim = LUZ_NO_HIT;
        if (lanes & (1 << l)) intersect_closest(s, &rays[l], LUZ_HAS_MASK, &hits[l]);
    }
#endif
}

// intersect_any for the lanes of `lanes`: the blocked ones as bits.
LUZ_INLINE int occluded_lanes(const SceneData* s, const Ray* rays, int lanes) {
    int blocked = 0;
#if LUZ_PACKET_TRAVERSAL
    real tmax[LUZ_LANES];
    int traced = 0;
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(lanes & (1 << l)) || !ray_is_finite(&rays[l])) continue;
        tmax[l] = rays[l].tmax;
        Hit h;
        h.prim = LUZ_NO_HIT;
        if (planes_intersect(s, &rays[l], false, &tmax[l], &h)) blocked |= 1 << l;
        else traced |= 1 << l;
    }
    if (s->g.root < 0 || traced == 0) return blocked;
    if (popcount(traced) >= LUZ_PACKET_MIN_LANES) return blocked | packet_any(s, rays, traced, tmax);
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(traced & (1 << l))) continue;
        TraversalRay tr = traversal_setup(&rays[l]);
        Hit h;
        h.prim = LUZ_NO_HIT;
        if (subtree_any(s, &rays[l], &tr, s->g.root, false, tmax[l], &h)) blocked |= 1 << l;
    }
#else
    for (int l = 0; l < LUZ_LANES; ++l) {
        Hit h;
        if ((lanes & (1 << l)) && intersect_any(s, &rays[l], LUZ_HAS_MASK, &h)) blocked |= 1 << l;
    }
#endif
    return blocked;
}

#if !LUZ_HAS_TRANSPARENT_SHADOWS
// illuminate() for the lanes of `lanes` (Phong-shaded surfaces, opaque shadows): the same terms
// in the same order per lane, with each light sample's shadow rays traced as one packet.
LUZ_INLINE void illuminate_packet(const SceneData* s, const Surface* sf, const Ray* r, int lanes, real3* out,
                                  RayCounters* counts) {
    real3 front[LUZ_LANES], back[LUZ_LANES], tex[LUZ_LANES];
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(lanes & (1 << l))) continue;
        __global const LuzMaterial* m = &s->materials[sf[l].material];
        tex[l] = texture_colour(s, m, sf[l].uv);
        out[l] = R3(m->ka.xyz) * tex[l] * R3(s->g.ambient.xyz);
        front[l] = surface_offset(sf[l].p, sf[l].ng, sf[l].err);
        back[l] = surface_offset(sf[l].p, -sf[l].ng, sf[l].err);
    }
    for (int li = 0; li < LUZ_LIGHTS(s); ++li) {
        __global const LuzLight* light = scene_light(s, li);
        for (int si = 0; si < light->samples; ++si) {
            Ray shadow[LUZ_LANES];
            real3 to_light[LUZ_LANES];
            real dist[LUZ_LANES], ndotl[LUZ_LANES];
            int wanted = 0;
            for (int l = 0; l < LUZ_LANES; ++l) {
                if (!(lanes & (1 << l))) continue;
                const real3 p = sf[l].p;
#if LUZ_HAS_DIRECTIONAL_LIGHTS
                if (light->kind == LUZ_LIGHT_DIRECTIONAL) {
                    to_light[l] = R3(light->edge_u.xyz);
                    dist[l] = INFINITY;
                } else
#endif
                {
#if LUZ_HAS_AREA_LIGHTS
                    const real3 lp = light->kind == LUZ_LIGHT_POINT ? R3(light->position.xyz) : light_sample_point(light, si);
#else
                    const real3 lp = R3(light->position.xyz);
#endif
                    to_light[l] = lp - p;
                    dist[l] = length3(to_light[l]);
                    if (!(dist[l] > 0.0f)) continue;
                    to_light[l] = to_light[l] * (1.0f / dist[l]);
                }
                ndotl[l] = dot3(sf[l].ns, to_light[l]);
                if (!(ndotl[l] > 0.0f)) continue;
                shadow[l].o = dot3(to_light[l], sf[l].ng) >= 0.0f ? front[l] : back[l];
                shadow[l].d = to_light[l];
                shadow[l].tmin = 0.0f;
                shadow[l].tmax = dist[l] * LUZ_SHADOW_END;
                shadow[l].px = r[l].px;
                shadow[l].py = r[l].py;
                wanted |= 1 << l;
                ++counts[l].shadow;
            }
            if (wanted == 0) continue;
            const int lit = wanted & ~occluded_lanes(s, shadow, wanted);
            for (int l = 0; l < LUZ_LANES; ++l) {
                if (!(lit & (1 << l))) continue;
                __global const LuzMaterial* m = &s->materials[sf[l].material];
                const real3 through = make_real3_s(1.0f);
                real3 term = R3(m->kd.xyz) * tex[l] * ndotl[l];
#if LUZ_HAS_PHONG || LUZ_HAS_BLINN
                term += R3(m->ks.xyz) * specular_term(m->specular, m->ka.w, sf[l].ns, to_light[l], -r[l].d);
#endif
                real f = 1.0f;
#if LUZ_HAS_ATTENUATION
                if (light->kind != LUZ_LIGHT_DIRECTIONAL) f = attenuation_factor(R4(light->attenuation), dist[l]);
#endif
                out[l] += R3(light->intensity.xyz) * through * term * f;
            }
        }
    }
}
#endif

// shade_local for the lanes of `lanes`: Gouraud surfaces and transparent shadows lane by lane,
// the rest with packets of shadow rays.
LUZ_INLINE void shade_local_lanes(const SceneData* s, const Surface* sf, const Ray* r, int lanes, real3* out,
                                  RayCounters* counts) {
#if LUZ_HAS_TRANSPARENT_SHADOWS
    for (int l = 0; l < LUZ_LANES; ++l)
        if (lanes & (1 << l)) out[l] = shade_local(s, &sf[l], &r[l], &counts[l].shadow);
#else
    int together = lanes;
#if LUZ_HAS_GOURAUD
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(lanes & (1 << l))) continue;
        __global const LuzMaterial* m = &s->materials[sf[l].material];
        if (sf[l].kind == LUZ_KIND_TRIANGLE && m->shading == LUZ_SHADE_GOURAUD) {
            out[l] = shade_local(s, &sf[l], &r[l], &counts[l].shadow);
            together &= ~(1 << l);
        }
    }
#endif
    if (together != 0) illuminate_packet(s, sf, r, together, out, counts);
#endif
}

// trace_eye_ray for the lanes of `lanes`: colour[l] for each, its rays counted in counts[l].
LUZ_INLINE void trace_eye_packet(const SceneData* s, const Ray* eyes, int lanes, real3* colour, RayCounters* counts) {
    StackRay stack[LUZ_LANES][LUZ_RAY_STACK];
    int sp[LUZ_LANES];
    for (int l = 0; l < LUZ_LANES; ++l) {
        sp[l] = 0;
        colour[l] = make_real3_s(0.0f);
        if (!(lanes & (1 << l))) continue;
        ++counts[l].eye;
        stack[l][0].o = eyes[l].o;
        stack[l][0].d = eyes[l].d;
        stack[l][0].weight = make_real3_s(1.0f);
        stack[l][0].depth = 1;
        sp[l] = 1;
    }
#if LUZ_PRIMARY_ONLY
    Hit eye_hits[LUZ_LANES];
    closest_hits(s, eyes, lanes, eye_hits);
    for (int l = 0; l < LUZ_LANES; ++l) {
        if (!(lanes & (1 << l))) continue;
        if (eye_hits[l].prim != LUZ_NO_HIT) ++counts[l].eye_hit;
        colour[l] = primary_colour(s, &eye_hits[l]);
    }
    return;
#endif
    int live = lanes;
    while (live != 0) {
        Ray r[LUZ_LANES];
        real3 weight[LUZ_LANES];
        int depth[LUZ_LANES];
        for (int l = 0; l < LUZ_LANES; ++l) {
            if (!(live & (1 << l))) continue;
            --sp[l];
            r[l] = stack_ray(&stack[l][sp[l]], &eyes[l]);
            weight[l] = stack[l][sp[l]].weight;
            depth[l] = stack[l][sp[l]].depth;
        }
        Hit h[LUZ_LANES];
        closest_hits(s, r, live, h);
        Surface sf[LUZ_LANES];
        int hit = 0;
        for (int l = 0; l < LUZ_LANES; ++l) {
            if (!(live & (1 << l))) continue;
            if (h[l].prim == LUZ_NO_HIT) {
                colour[l] += weight[l] * R3(s->g.background.xyz);
                continue;
            }
            if (depth[l] == 1) ++counts[l].eye_hit;
            sf[l] = surface_at(s, &r[l], &h[l]);
            hit |= 1 << l;
        }
        real3 local_colour[LUZ_LANES];
        if (hit != 0) shade_local_lanes(s, sf, r, hit, local_colour, counts);
        live = 0;
        for (int l = 0; l < LUZ_LANES; ++l) {
            if (hit & (1 << l)) {
                __global const LuzMaterial* m = &s->materials[sf[l].material];
                colour[l] += weight[l] * R3(m->w_local.xyz) * local_colour[l];
                spawn_children(s, &r[l], &sf[l], m, weight[l], depth[l], stack[l], &sp[l], &counts[l]);
            }
            if (sp[l] > 0) live |= 1 << l;
        }
    }
}
