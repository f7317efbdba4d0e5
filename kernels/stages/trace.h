// The seed's ray tracer for one eye ray, without recursion: an explicit private stack of rays
// with their accumulated RGB weights. Each popped ray is intersected and shaded; its mirror and
// transmitted children are pushed while the depth limit allows (eye ray = depth 1) and their
// weight is worth it. The colour is Σ weight·w_local·local over the tree — the recursion
// I = w_local·local + w_mirror·I_mirror + w_trans·I_trans unrolled.
#pragma once

#include "shade/directions.h"
#include "stages/shade.h"

typedef struct StackRay {
    real3 o, d, weight;
    int depth;
} StackRay;

typedef struct RayCounters {
    uint eye, eye_hit, shadow, reflected, refracted;
} RayCounters;

LUZ_INLINE bool worth_tracing(const SceneData* s, real3 weight) {
    const real w = max3(weight);
#if LUZ_HAS_CUTOFF
    return w > 0.0f && w >= s->g.cutoff;
#else
    (void)s;
    return w > 0.0f;
#endif
}

LUZ_INLINE real3 trace_eye_ray(const SceneData* s, const Ray* eye, RayCounters* counts) {
    ++counts->eye;
    StackRay stack[LUZ_RAY_STACK];
    int sp = 0;
    stack[sp].o = eye->o;
    stack[sp].d = eye->d;
    stack[sp].weight = make_real3_s(1.0f);
    stack[sp].depth = 1;
    ++sp;
    real3 colour = make_real3_s(0.0f);
    while (sp > 0) {
        --sp;
        Ray r;
        r.o = stack[sp].o;
        r.d = stack[sp].d;
        r.tmin = 0.0f;
        r.tmax = INFINITY;
        r.px = eye->px;
        r.py = eye->py;
        const real3 weight = stack[sp].weight;
        const int depth = stack[sp].depth;

        Hit h;
        if (!intersect_closest(s, &r, LUZ_HAS_MASK, &h)) {
            colour += weight * R3(s->g.background.xyz);
            continue;
        }
        if (depth == 1) ++counts->eye_hit;
        const Surface sf = surface_at(s, &r, &h);
        __global const LuzMaterial* m = &s->materials[sf.material];
        colour += weight * R3(m->w_local.xyz) * shade_local(s, &sf, &r, &counts->shadow);

#if LUZ_HAS_SECONDARY_RAYS
        if (depth >= s->g.max_depth) continue;
        real3 mirror_weight = R3(m->w_mirror.xyz);
#if LUZ_HAS_REFRACTION || LUZ_HAS_STRAIGHT_TRANSMISSION
        if (m->transmission != LUZ_TRANS_NONE) {
            real3 dir = r.d;
            bool transmitted = true;
#if LUZ_HAS_REFRACTION
            if (m->transmission == LUZ_TRANS_REFRACT) {
                // ks.w holds ior/ior_outside; η = ηi/ηr.
                const real eta = sf.entering ? 1.0f / m->ks.w : m->ks.w;
                transmitted = refract_direction(r.d, sf.ns, eta, &dir);
                dir = safe_normalize3(dir);  // unit again (rounding), as V = −D assumes
                if (!transmitted) mirror_weight += R3(m->w_trans.xyz);  // total internal reflection
            }
#endif
            const real3 w = weight * R3(m->w_trans.xyz);
            if (transmitted && worth_tracing(s, w) && sp < LUZ_RAY_STACK) {
                stack[sp].o = spawn_origin(sf.p, sf.ng, sf.mag, dir);
                stack[sp].d = dir;
                stack[sp].weight = w;
                stack[sp].depth = depth + 1;
                ++sp;
                ++counts->refracted;
            }
        }
#endif
#if LUZ_HAS_REFLECTION
        {
            const real3 w = weight * mirror_weight;
            if (worth_tracing(s, w) && sp < LUZ_RAY_STACK) {  // the host sizes the stack: never false
                const real3 dir = safe_normalize3(reflect_direction(r.d, sf.ns));
                stack[sp].o = spawn_origin(sf.p, sf.ng, sf.mag, dir);
                stack[sp].d = dir;
                stack[sp].weight = w;
                stack[sp].depth = depth + 1;
                ++sp;
                ++counts->reflected;
            }
        }
#else
        (void)mirror_weight;
#endif
#endif
    }
    return colour;
}
