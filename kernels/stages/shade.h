// Local shading of a surface point (docs/model.md): ambient, then for every light sample point a
// shadow ray and the diffuse and specular terms,
//   local = Ka·Ia + Σ f(d)·Il·T·[Kd·<N,L> + Ks·spec]
// where T is what the occluders on the shadow ray let through (0 or 1 for opaque scenes).
// Gouraud surfaces evaluate this at their three vertices and interpolate.
#pragma once

#include "geom/offset.h"
#include "geom/terminator.h"
#include "shade/lighting.h"
#include "shade/sampling.h"
#include "shade/texture.h"
#include "stages/surface.h"
#include "stages/traverse.h"

// Shadow rays stop this fraction short of the light, so that geometry the light sits on does
// not shadow it.
#define LUZ_SHADOW_END (1.0f - 1e-4f)
// A shadow ray crosses at most this many transparent surfaces (a bound against pathological
// stacks of coincident surfaces; the reference uses the same).
#define LUZ_SHADOW_MAX_HOPS 64

#ifdef LUZ_LIGHT_COUNT
#define LUZ_LIGHTS(s) LUZ_LIGHT_COUNT
#else
#define LUZ_LIGHTS(s) ((s)->g.light_count)
#endif

// Light let through along the segment from `origin` towards `dir` (unit) up to tmax, for a ray
// leaving the surface `from` (Ray::leaves).
LUZ_INLINE real3 shadow_transmission(const SceneData* s, const Surface* from, real3 origin, real3 dir, real tmax,
                                     int px, int py, uint* shadow_rays) {
    Ray r;
    r.o = origin;
    r.d = dir;
    r.tmin = 0.0f;
    r.tmax = tmax;
    r.px = px;
    r.py = py;
    ray_leaves(&r, from);
    // A dropped screen-door surface is absent from the pixel's rays, shadow rays included, also
    // under the scene's opaque_shadows (which makes every occluder opaque, folded by the host into
    // LuzMaterial::shadow_trans; a dropped surface is none).
    const bool mask_active = LUZ_HAS_MASK;
    Hit h;
    if (LUZ_HAS_TRANSPARENT_SHADOWS) {
        // Transparent occluders: walk the segment from occluder to occluder, multiplying what each
        // surface lets through; each segment is one shadow ray.
        real3 through = make_real3_s(1.0f);
        for (int hop = 0; hop < LUZ_SHADOW_MAX_HOPS; ++hop) {
            ++*shadow_rays;
            if (!intersect_closest(s, &r, mask_active, &h)) return through;
            const Surface sf = surface_at(s, &r, &h);
            through *= R3(f4_xyz(s->materials[sf.material].shadow_trans));
            if (!(max3(through) > 0.0f)) return make_real3_s(0.0f);
            // Continue behind the surface: past it along the ray, offset to its far side.
            const real3 next = spawn_origin(sf.p, sf.ng, sf.err, r.d);
            const real advanced = dot3(next - r.o, r.d);
            r.o = next;
            ray_leaves(&r, &sf);
            r.tmax -= advanced;
            if (!(r.tmax > 0.0f)) return through;
        }
        return through;
    }
    ++*shadow_rays;
    return intersect_any(s, &r, mask_active, &h) ? make_real3_s(0.0f) : make_real3_s(1.0f);
}

// Light li (illuminate and, per packet, stages/packet_trace.h take their lights from here).
LUZ_INLINE LUZ_GLOBAL const LuzLight* scene_light(const SceneData* s, int li) { return &s->lights[li]; }

// The position of sample i of an area light (scene.h: the Hammersley set).
LUZ_INLINE real3 light_sample_point(LUZ_GLOBAL const LuzLight* l, int i) {
    const real2 st = hammersley(i, l->samples);
    if (LUZ_HAS_RECTANGLE_LIGHTS && l->kind == LUZ_LIGHT_RECTANGLE)
        return R3(f4_xyz(l->position)) + R3(f4_xyz(l->edge_u)) * st.x + R3(f4_xyz(l->edge_v)) * st.y;
    const real z = 1.0f - 2.0f * st.x;
    const real rr = sqrt(fmax((real)0, 1 - z * z));
    const real phi = 2.0f * LUZ_PI * st.y;
    return R3(f4_xyz(l->position)) + make_real3(rr * cos(phi), rr * sin(phi), z) * l->position.w;
}

// The unit direction from p to sample si of light l and its distance (INFINITY for a
// directional light); false when the light lies on p and lights nothing. Shared by illuminate
// and the packet shading (stages/packet_trace.h), which must give each lane the same bits.
LUZ_INLINE bool light_direction(LUZ_GLOBAL const LuzLight* l, int si, real3 p, LUZ_PRIVATE real3* to_light,
                                LUZ_PRIVATE real* dist) {
    if (LUZ_HAS_DIRECTIONAL_LIGHTS && l->kind == LUZ_LIGHT_DIRECTIONAL) {
        *to_light = R3(f4_xyz(l->edge_u));
        *dist = INFINITY;
        return true;
    }
    const real3 lp =
        LUZ_HAS_AREA_LIGHTS && l->kind != LUZ_LIGHT_POINT ? light_sample_point(l, si) : R3(f4_xyz(l->position));
    const real3 d = lp - p;
    *dist = length3(d);
    if (!(*dist > 0.0f)) return false;  // a light on the surface lights nothing
    if (isinf(*dist) && is_finite3(d)) {
        // |d|² overflows float though d does not (a light 2e19 away: validation admits every
        // float, docs/error-bounds.md): the length of d scaled by its largest coordinate, scaled
        // back. Only such lights take this branch, so every other scene's numbers are unchanged.
        const real m = max3(fabs(d));
        const real3 unit = d * (1.0f / m);
        const real l = length3(unit);
        *dist = l * m;
        *to_light = unit * (1.0f / l);
        return true;
    }
    *to_light = d * (1.0f / *dist);
    return true;
}

// What light l adds through `through` (the shadow ray's transmission): diffuse and specular
// terms, distance attenuation, the light's intensity. Shared like light_direction.
// light_contribution_with takes the highlight `specular` (specular_term's value) already known:
// the packet kernel computes its lanes' highlights sixteen at once (stages/packet_trace.h).
LUZ_INLINE real3 light_contribution_with(LUZ_GLOBAL const LuzMaterial* m, LUZ_GLOBAL const LuzLight* l, real3 tex,
                                         real ndotl, real dist, real3 through, real specular) {
    real3 term = R3(f4_xyz(m->kd)) * tex * ndotl;
    if (LUZ_HAS_PHONG || LUZ_HAS_BLINN) term += R3(f4_xyz(m->ks)) * specular;
    real f = 1.0f;
    if (LUZ_HAS_ATTENUATION && l->kind != LUZ_LIGHT_DIRECTIONAL) f = attenuation_factor(R4(l->attenuation), dist);
    return R3(f4_xyz(l->intensity)) * through * term * f;
}
// Whether m's highlight shows: with Ks = 0 (SPD balls' floor, whose exponent 1e5 makes its power
// the dearest) it adds Ks·s = +0 for any highlight s, which is finite and in [0, 1], so s need
// not be computed and the colour keeps its bits.
LUZ_INLINE bool has_highlight(LUZ_GLOBAL const LuzMaterial* m) {
    return m->ks.x != 0.0f || m->ks.y != 0.0f || m->ks.z != 0.0f;
}
LUZ_INLINE real3 light_contribution(LUZ_GLOBAL const LuzMaterial* m, LUZ_GLOBAL const LuzLight* l, real3 tex, real3 n,
                                    real3 to_light, real3 v, real ndotl, real dist, real3 through) {
    const real specular = (LUZ_HAS_PHONG || LUZ_HAS_BLINN) && has_highlight(m)
                              ? specular_term(m->specular, m->ka.w, n, to_light, v)
                              : 0.0f;
    return light_contribution_with(m, l, tex, ndotl, dist, through, specular);
}

// The lift towards the smooth surface of the shadow rays of surface point sf (geom/terminator.h):
// p' − p on a Phong-shaded triangle with vertex normals, zero elsewhere. Only the kernels of
// scenes with such meshes (LUZ_HAS_SMOOTH_NORMALS, host/scene/features.cpp) keep it; elsewhere
// the constant folds it away: flat meshes have no vertex normals to lift by, and Gouraud ones
// light their vertices, where the lift is zero.
LUZ_INLINE real3 shadow_lift(const SceneData* s, const Surface* sf) {
    if (LUZ_HAS_SMOOTH_NORMALS && sf->kind == LUZ_KIND_TRIANGLE &&
        s->materials[sf->material].shading == LUZ_SHADE_PHONG) {
        LUZ_GLOBAL const LuzTriangleShading* sh = &s->triangle_shading[sf->index];
        if (sh->normal[0] >= 0) {
            real3 p0, p1, p2;
            triangle_at(s, sf->index, &p0, &p1, &p2);
            real3 n0 = R3(f4_xyz(s->normals[sh->normal[0]])), n1 = R3(f4_xyz(s->normals[sh->normal[1]])),
                  n2 = R3(f4_xyz(s->normals[sh->normal[2]]));
            // An instance's triangle in world space, as surface_at has its point and normals.
            LUZ_GLOBAL const LuzInstance* inst = surface_instance(sf) >= 0 ? &s->instances[surface_instance(sf)] : 0;
            if (inst) {
                instance_triangle_to_world(inst, &p0, &p1, &p2);
                instance_normals_to_world(inst, &n0, &n1, &n2);
            }
            const real side = sf->entering ? 1.0f : -1.0f;  // the normals on the viewer's side, as ns
            return terminator_lift(sf->p, p0, p1, p2, n0 * side, n1 * side, n2 * side, 1.0f - sf->b1 - sf->b2, sf->b1,
                                   sf->b2);
        }
    }
    return make_real3_s(0.0f);
}

// The shadow ray of point p (geometric normal ng facing the viewer, error bound err) towards
// sample si of light l, which lies along to_light at dist from p with <N,L> = ndotl: its origin
// *o, unit direction *d and end *tmax. It starts at front or back, p offset to the side of ng its
// light is on (with interpolated normals a lit point can have its light behind the geometric
// surface), towards the light. Near the terminator of a smooth mesh (`smooth`: p's surface, 0
// where there is none to lift) it starts instead from p moved by its share of shadow_lift,
// offset above the facet (geom/terminator.h), and is aimed from there at the light: the lift is
// a visible distance (up to a few percent of a coarse mesh's size), so the direction from p would
// pass beside a point light by as much. The lift is computed only for the rays near the
// terminator that take a share of it (Cycles does the same), and taken only where it points
// above the facet: one that does not (vertex normals bent across the face) would start the ray
// inside the mesh. illuminate and, per lane, stages/packet_trace.h share it, so both trace each
// shadow ray on the same bits.
LUZ_INLINE void shadow_ray(const SceneData* s, const Surface* smooth, LUZ_GLOBAL const LuzLight* l, int si, real3 p,
                           real3 ng, real3 err, real3 front, real3 back, real ndotl, real3 to_light, real dist,
                           LUZ_PRIVATE real3* o, LUZ_PRIVATE real3* d, LUZ_PRIVATE real* tmax) {
    const real ngdotl = dot3(to_light, ng);
    *o = ngdotl >= 0.0f ? front : back;
    *d = to_light;
    *tmax = dist * LUZ_SHADOW_END;
    if (LUZ_HAS_SMOOTH_NORMALS && smooth) {
        const real a = terminator_amount(ndotl, ngdotl);
        if (a > 0.0f) {
            const real3 lift = shadow_lift(s, smooth);
            if (dot3(lift, ng) > 0.0f) {
                const real3 q = p + lift * a;
                const real3 from = surface_offset(q, ng, terminator_error(q, err));
                real3 towards;
                real far;
                if (light_direction(l, si, from, &towards, &far)) {  // false only for a light on the origin
                    *o = from;
                    *d = towards;
                    *tmax = far * LUZ_SHADOW_END;
                }
            }
        }
    }
}

// The seed's lighting model at point p with unit normal n (facing the viewer), unit view
// direction v, geometric normal ng (facing the viewer) and the point's error bound err (both for
// the shadow rays' offset, geom/offset.h), the surface the shadow rays leave (`from`: Ray::leaves),
// the surface whose shadow rays may be lifted near the terminator (shadow_ray; 0 for none) and
// the texture colour.
LUZ_INLINE real3 illuminate(const SceneData* s, const Surface* from, LUZ_GLOBAL const LuzMaterial* m, real3 p, real3 n,
                            real3 ng, real3 err, const Surface* smooth, real3 v, real3 tex, int px, int py,
                            uint* shadow_rays) {
    real3 colour = R3(f4_xyz(m->ka)) * tex * R3(f4_xyz(s->g.ambient));
    // Shadow rays start on the side of ng their light is on (shadow_origin).
    const real3 front = surface_offset(p, ng, err), back = surface_offset(p, -ng, err);
    for (int li = 0; li < LUZ_LIGHTS(s); ++li) {
        LUZ_GLOBAL const LuzLight* l = scene_light(s, li);
        for (int si = 0; si < l->samples; ++si) {
            real3 to_light;
            real dist;
            if (!light_direction(l, si, p, &to_light, &dist)) continue;
            const real ndotl = dot3(n, to_light);
            if (!(ndotl > 0.0f)) continue;  // facing away: no shadow ray (the SPD rule)
            real3 origin, dir;
            real tmax;
            shadow_ray(s, smooth, l, si, p, ng, err, front, back, ndotl, to_light, dist, &origin, &dir, &tmax);
            const real3 through = shadow_transmission(s, from, origin, dir, tmax, px, py, shadow_rays);
            if (!(max3(through) > 0.0f)) continue;
            colour += light_contribution(m, l, tex, n, to_light, v, ndotl, dist, through);
        }
    }
    return colour;
}

LUZ_INLINE real3 texture_colour(const SceneData* s, LUZ_GLOBAL const LuzMaterial* m, real2 uv) {
    if (LUZ_HAS_TEXTURES && m->texture >= 0) return texture_lookup(&s->textures[m->texture], s->texels, uv.x, uv.y);
    return make_real3_s(1.0f);
}

// Local shading of a hit seen from `eye` (the ray's origin).
LUZ_INLINE real3 shade_local(const SceneData* s, const Surface* sf, const Ray* r, uint* shadow_rays) {
    LUZ_GLOBAL const LuzMaterial* m = &s->materials[sf->material];
    if (LUZ_HAS_GOURAUD && sf->kind == LUZ_KIND_TRIANGLE && m->shading == LUZ_SHADE_GOURAUD) {
        LUZ_GLOBAL const LuzTriangleShading* sh = &s->triangle_shading[sf->index];
        if (sh->normal[0] >= 0) {
            real3 p[3];
            triangle_at(s, sf->index, &p[0], &p[1], &p[2]);
            const real b[3] = {1.0f - sf->b1 - sf->b2, sf->b1, sf->b2};
            const real2 corner_uv[3] = {make_real2(0.0f, 0.0f), make_real2(1.0f, 0.0f), make_real2(0.0f, 1.0f)};
            const real side = sf->entering ? 1.0f : -1.0f;
            real3 colour = make_real3_s(0.0f);
            for (int k = 0; k < 3; ++k) {
                const real3 nk = R3(f4_xyz(s->normals[sh->normal[k]])) * side;
                const real3 vk = safe_normalize3(r->o - p[k]);
                const real2 uvk = sh->uv[0] >= 0 ? R2(s->uvs[sh->uv[k]]) : corner_uv[k];
                colour += b[k] * illuminate(s, sf, m, p[k], nk, sf->ng, sf->err, 0, vk, texture_colour(s, m, uvk),
                                            r->px, r->py, shadow_rays);
            }
            return colour;
        }
    }
    return illuminate(s, sf, m, sf->p, sf->ns, sf->ng, sf->err, sf, -r->d, texture_colour(s, m, sf->uv), r->px, r->py,
                      shadow_rays);
}
